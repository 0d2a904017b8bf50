"""What `sphfloat validate` prints: the scene as it will run."""

from __future__ import annotations

import math

from .build import build_scene
from .case.models import Case


def estimated_dt(scene) -> tuple[float, str]:
    num = scene.case.numerics
    lim = {
        "cfl": num.cfl * scene.h / (scene.c0 + scene.speed_estimate),
        "force": num.force_cfl * math.sqrt(scene.h / max(scene.gravity, 1e-12)),
        "viscous": scene.h / (num.viscosity_alpha * scene.c0) if num.viscosity_alpha > 0 else math.inf,
    }
    if scene.case.time.dt_max:
        lim["dt_max"] = scene.case.time.dt_max
    key = min(lim, key=lim.get)
    return lim[key], key


# bytes per particle: x, v, rho, p, m, wall acc, RK copies and cell list (float64 / int64)
BYTES_PER_PARTICLE = 8 * (2 + 2 + 1 + 1 + 1 + 2 + 5 + 2 + 1 + 3)


def validate_report(case: Case) -> str:
    scene = build_scene(case)
    dt, limiter = estimated_dt(scene)
    steps = (case.time.t_end - case.time.start) / dt
    lines = [f"case '{case.name}': valid", "particles:"]
    for g in scene.groups:
        lines.append(f"  {g.name:<12} {g.size:>9d}")
    lines.append(f"  {'total':<12} {scene.n_particles:>9d}")
    lines += [
        f"dx = {scene.dx:g} m, h = {scene.h:.4g} m, wall layers = {_layers(case)}",
        scheme_line(case),
        f"sound speed c0 = {scene.c0:.4g} m/s ({'auto: ' if case.fluid.sound_speed == 'auto' else ''}"
        f"expected flow speed {scene.speed_estimate:.3g} m/s, Mach {scene.speed_estimate / scene.c0:.3f})",
        f"estimated dt = {dt:.3e} s (set by the {limiter} limit), about {steps:.3g} steps to t_end",
        f"memory estimate: {scene.n_particles * BYTES_PER_PARTICLE / 2**20:.1f} MiB for particle data",
        "active components: " + ", ".join(scene.components),
    ]
    if scene.wavemaker is not None:
        w = scene.wavemaker.target
        lines.append(f"wavemaker: stroke amplitude A = {w.amplitude:.4g} m, omega = {w.omega:.4g} rad/s "
                     f"(T = {w.period:.4g} s); linear (Biesel) wave: H = {w.height:.4g} m, wavelength "
                     f"{w.wavelength:.4g} m, kh = {w.k * w.depth:.3g}, steepness H/L = {w.steepness:.3g} "
                     f"({w.steepness / w.breaking_steepness:.0%} of the breaking limit {w.breaking_steepness:.3g})")
        if w.steepness > w.breaking_steepness:
            lines.append("warning: the target wave is steeper than Miche's breaking limit")
        lines.extend(scene.wavemaker.describe())
    for body in scene.bodies:
        pr = body.props
        q, _ = body.initial_state()
        draft = body.hydrostatic_draft(scene.rho0)
        lines.append(f"body '{body.name}': mass {pr.mass:.5g} kg/m, inertia {pr.inertia:.5g} kg m2/m, "
                     f"centre of gravity ({q[0]:.4g}, {q[1]:.4g}) m, {body.n_particles} particles, "
                     f"{len(body.surf_mid)} surface elements"
                     + (f", Archimedes draft {draft:.4g} m" if draft is not None else ""))
    for w in scene.warnings:
        lines.append(f"warning: {w}")
    return "\n".join(lines)


def scheme_line(case: Case) -> str:
    """The resolved numerics, with the fields that differ from the named preset marked '*'."""
    from .case.schemes import SCHEMES

    num = case.numerics
    preset = SCHEMES[num.scheme]
    values = num.model_dump(mode="json", exclude={"dx", "scheme", "wall_layers"})
    parts = []
    for key, value in values.items():
        if value is False:
            shown = "off"
        elif isinstance(value, dict):
            shown = ", ".join(f"{k} {v}" for k, v in value.items())
        else:
            shown = value
        mark = "" if value == preset.get(key) else "*"
        parts.append(f"{key} = {shown}{mark}" if not isinstance(value, dict) else f"{key} = ({shown}){mark}")
    return f"scheme '{num.scheme}': " + "; ".join(parts) + ("  (* differs from the preset)" if "*" in "".join(parts) else "")


def _layers(case: Case) -> int:
    from .build import wall_layer_count

    return wall_layer_count(case)
