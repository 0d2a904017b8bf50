"""Gravity-wave dispersion of the scheme, without a wavemaker: a linear standing wave
(eta = a cos(k x) sin(omega t), k = 2 pi / L, the second sloshing mode of a closed tank of length
L) started from its flat-surface, full-speed phase; its period against linear theory
omega^2 = g k tanh(k h). The period is fitted over four periods to the mode's own amplitude, the
projection of the particle velocities on the mode's velocity field: the other sloshing modes that
the start-up excites are orthogonal to it, so they do not shift the fit as they shift the zero
crossings of a single gauge (by up to 3 % here).

    python scripts/standing_wave.py [--dx 0.02 0.01] [--h-over-dx 2.0] [--sound-speed 12]
        [--alpha 0.005] [--delta 0.1] [--diffusion-form renormalised] [--kernel wendland_c2]
        [--set numerics.FIELD=VALUE ...] [--out runs/standing]

The tank (L = 1.373 m, h = 0.3 m) gives kh = 1.37, the regular-wave case's. Default numerics: the
preset wendland_delta's (Wendland C2, h = 2 dx, alpha = 0.005, renormalised delta-SPH 0.1; the
regular-wave case's until 2026-12-18) with the case's c0 = 12 m/s; the default scheme
wendland_hydrostatic is `--h-over-dx 1.5 --alpha 0.02 --diffusion-form hydrostatic`. Numerics fields
the options do not name take the default scheme's values; `--set` changes any of them (e.g.
`--set numerics.dissipation_reconstruction=linear`).
"""

from __future__ import annotations

import argparse
import math

import h5py
import numpy as np

from sph_floating.build import build_scene
from sph_floating.case.loading import apply_overrides, parse_overrides, validate_case
from sph_floating.run import execute

LENGTH, DEPTH, AMPLITUDE, G = 1.373, 0.3, 0.01, 9.81


def mode_velocity(x: np.ndarray, k: float) -> np.ndarray:
    """The standing wave's velocity field at full speed, per unit amplitude times omega / sinh(kh)."""
    return np.stack([np.cosh(k * x[..., 1]) * np.sin(k * x[..., 0]),
                     -np.sinh(k * x[..., 1]) * np.cos(k * x[..., 0])], axis=-1)


def fitted_period(t: np.ndarray, q: np.ndarray, guess: float) -> tuple[float, float]:
    """Period of q(t) ~ (a + b t) cos(omega t) + (c + d t) sin(omega t) + e (least squares in
    a..e for each omega on a fine grid around the guess), and the fitted amplitude's decay per
    period, 1 - (|(a + b t1, c + d t1)| / |(a, c)|)^(T / t1) over the record t0..t1 (t0 = 0)."""
    def fit(omega):
        basis = np.stack([np.cos(omega * t), np.sin(omega * t), t * np.cos(omega * t), t * np.sin(omega * t),
                          np.ones_like(t)], axis=1)
        coef, *_ = np.linalg.lstsq(basis, q, rcond=None)
        return float(np.sum((basis @ coef - q) ** 2)), coef
    omegas = 2 * math.pi / guess * np.linspace(0.85, 1.15, 601)
    best = omegas[int(np.argmin([fit(w)[0] for w in omegas]))]
    fine = np.linspace(best * 0.9995, best * 1.0005, 201)
    omega = fine[int(np.argmin([fit(w)[0] for w in fine]))]
    a, c, b, d, _ = fit(omega)[1]
    period, t1 = 2 * math.pi / omega, float(t[-1])
    decay = 1 - (math.hypot(a + b * t1, c + d * t1) / math.hypot(a, c)) ** (period / t1)
    return period, decay


def standing_wave_period(dx: float, h_over_dx: float, out: str, sound_speed: float = 12.0,
                         diffusion_form: str = "renormalised", alpha: float = 0.005,
                         delta: float | None = 0.1, kernel: str = "wendland_c2",
                         sets: list[str] | None = None) -> tuple[float, float, float, float]:
    """(linear period, SPH period, decay of the mode's amplitude per period, largest |eta| at the
    antinode / a) of one run."""
    k = 2 * math.pi / LENGTH
    omega = math.sqrt(G * k * math.tanh(k * DEPTH))
    period = 2 * math.pi / omega
    case = validate_case(apply_overrides({
        "name": "standing_wave", "tank": {"length": LENGTH, "height": 0.5},
        "fluid": {"sound_speed": sound_speed, "blocks": [{"x": [0.0, LENGTH], "z": [0.0, DEPTH]}]},
        "numerics": {"dx": dx, "h_over_dx": h_over_dx, "kernel": kernel, "viscosity_alpha": alpha,
                     "density_diffusion": {"delta": delta, "form": diffusion_form} if delta else False},
        "gauges": {"every": 0.005, "probes": {"antinode": {"x": 0.5 * LENGTH}}},
        "time": {"t_end": round(4 * period, 3), "output_every": 0.02}, "output": {"vtu": False}},
        parse_overrides(sets)))
    scene = build_scene(case)
    x = scene.x[: scene.n_fluid]
    # linear potential flow at the phase eta = 0, full speed (z from the bottom)
    scene.v[: scene.n_fluid] = AMPLITUDE * omega / math.sinh(k * DEPTH) * mode_velocity(x, k)
    execute(case, out, quiet=True, progress=False, scene=scene)
    with h5py.File(f"{out}/run.h5") as f:
        t = f["snapshots/time"][:]
        xs, vs = f["particles/fluid/x"][:], f["particles/fluid/v"][:]
        eta = f["gauges/antinode/eta"][:]
    # the mode's amplitude: sum_i v_i . u_mode(x_i) (equal particle masses)
    q = np.einsum("tid,tid->t", vs, mode_velocity(xs, k))
    return (period, *fitted_period(t, q, period), float(np.abs(eta - eta.mean()).max()) / AMPLITUDE)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, nargs="+", default=[0.02, 0.01])
    ap.add_argument("--h-over-dx", type=float, default=2.0)
    ap.add_argument("--sound-speed", type=float, default=12.0, help="c0 [m/s]")
    ap.add_argument("--diffusion-form", choices=["renormalised", "hydrostatic"], default="renormalised",
                    help="numerics.density_diffusion_form")
    ap.add_argument("--alpha", type=float, default=0.005, help="numerics.viscosity_alpha")
    ap.add_argument("--delta", type=float, default=0.1, help="numerics.density_diffusion (0: none)")
    ap.add_argument("--kernel", choices=["cubic_spline", "wendland_c2"], default="wendland_c2", help="numerics.kernel")
    ap.add_argument("--set", action="append", default=[], metavar="PATH=VALUE", help="any case field, e.g. numerics.cfl=0.3")
    ap.add_argument("--out", default="runs/standing")
    args = ap.parse_args()
    if args.set:
        print("with " + " ".join(args.set))
    print("| kernel | dx [m] | h/dx | c0 [m/s] | alpha | delta-SPH | linear T [s] | SPH T [s] | error | decay per period "
          "| max abs(eta) / a |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    diffusion = f"{args.diffusion_form} {args.delta:g}" if args.delta else "none"
    for dx in args.dx:
        lin, sph, decay, peak = standing_wave_period(dx, args.h_over_dx, f"{args.out}-dx{dx:g}", args.sound_speed,
                                              args.diffusion_form, args.alpha, args.delta or None, args.kernel,
                                              args.set)
        print(f"| {args.kernel} | {dx:g} | {args.h_over_dx:g} | {args.sound_speed:g} | {args.alpha:g} | {diffusion} | "
              f"{lin:.4f} | {sph:.4f} | {sph / lin - 1:+.2%} | {decay:.1%} | {peak:.3f} |")


if __name__ == "__main__":
    main()
