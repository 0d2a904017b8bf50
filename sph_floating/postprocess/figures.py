"""Figures of runs: one per topic, stacked panels sharing the time axis, runs overlaid.

Uses matplotlib's object API (Figure + Agg canvas), so no display and no pyplot state.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ..validation.references import moving_average
from .compare import BODY_QUANTITIES, CompareData
from .overlays import Marker, Overlay, PressureProfile, References, run_references
from .rundata import Run

FILTERED = ("az", "alpha")  # the noisy loads (acoustic pressure noise) that --filter smooths


@dataclass(frozen=True)
class Panel:
    quantity: str   # compare-file name of the quantity
    field: str      # dataset under /bodies/<name>/ or /gauges/<name>/ or /series/
    component: int | None
    label: str      # axis label with unit
    scale: float = 1.0  # stored SI -> plotted unit


BODY_TOPICS = {
    "acceleration": ("vertical and angular acceleration", [
        Panel("az", "acceleration", 1, "vertical acceleration $a_z$ [m/s$^2$]"),
        Panel("alpha", "angular_acceleration", None, r"angular acceleration $\ddot\theta$ [rad/s$^2$]")]),
    "motion": ("position, vertical velocity and angle of the centre of gravity", [
        Panel("x", "position", 0, "x [m]"),
        Panel("z", "position", 1, "z [m]"),
        Panel("w", "velocity", 1, "vertical velocity w [m/s]"),
        Panel("angle", "angle", None, r"angle $\theta$ [deg]", 180.0 / math.pi)]),
    "loads": ("fluid force and moment (per metre of span, about the centre of gravity)", [
        Panel("fx", "force", 0, "$F_x$ [N/m]"),
        Panel("fz", "force", 1, "$F_z$ [N/m]"),
        Panel("moment", "moment", None, "moment $M$ [N m/m]")]),
}
PLOTTED_BODY = {p.quantity for _, panels in BODY_TOPICS.values() for p in panels}

DIAGNOSTICS = [
    Panel("", "kinetic_energy", None, "kinetic energy [J/m]"),
    Panel("", "max_mach", None, "max Mach number [-]"),
    Panel("", "max_density_deviation", None, r"max $|\rho/\rho_0 - 1|$ [-]"),
    Panel("", "dt", None, "time step dt [s]"),
]


def cutoff_text(window: float) -> str:
    return f"low-pass: centred moving average over {window * 1e3:.3g} ms (cut-off ≈ {0.44 / window:.3g} Hz)"


def _values(data: dict[str, np.ndarray], panel: Panel) -> np.ndarray | None:
    if panel.field not in data:
        return None
    v = data[panel.field]
    return (v[:, panel.component] if panel.component is not None else v) * panel.scale


def _new_figure(n: int, title: str) -> tuple[Figure, list]:
    fig = Figure(figsize=(8.0, 1.2 + 2.4 * n), layout="constrained")
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    fig.suptitle(title, fontsize=11)
    axes[-1].set_xlabel("time t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig, list(axes)


def _plot_runs(ax, runs_data: list[tuple[str, dict]], panel: Panel, window: float | None, time_key: str = "time"):
    for k, (label, data) in enumerate(runs_data):
        v = _values(data, panel)
        if v is None or len(v) == 0:
            continue
        t = data[time_key]
        color = f"C{k % 10}"
        if window and panel.quantity in FILTERED and len(t) > 2:
            ax.plot(t, v, color=color, lw=0.5, alpha=0.3)
            tf, vf = moving_average(t, v, window)
            inner = (tf >= tf[0] + 0.5 * window) & (tf <= tf[-1] - 0.5 * window)  # the zero-padded ends are not data
            ax.plot(tf[inner], vf[inner], color=color, lw=1.4, label=f"{label}, filtered")
        else:
            ax.plot(t, v, color=color, lw=1.2, label=label)


def _plot_compare(ax, compares: list[CompareData], quantity: str, target: str, scale: float):
    styles = ["-", "--", ":", "-."]
    for k, cmp in enumerate(compares):
        for col in cmp.find(quantity, target):
            label = f"{cmp.label} (reference)"
            if len(col.time) <= 60:  # sparse points (experiment): markers
                ax.plot(col.time, col.values * scale, "o", ms=4, mfc="none", color="k", label=label)
            else:
                ax.plot(col.time, col.values * scale, styles[k % 4], color="k", lw=1.0, label=label)


def _plot_overlays(ax, overlays: list[Overlay], scale: float = 1.0):
    """References from the case (black: runs take the colours)."""
    for o in overlays:
        if o.time is None:
            ax.axhline(o.values * scale, color="k", lw=o.lw, ls=o.style, label=o.label)
        else:
            ax.plot(o.time, o.values * scale, color="k", lw=o.lw, ls=o.style, label=o.label)


def _mark(ax, markers: list[Marker], first: bool):
    """Vertical lines at events of the references; labelled on the first panel only."""
    for k, m in enumerate(markers):
        ax.axvline(m.time, color="0.45", lw=0.8, ls=(0, (1, 2 + 2 * k)), label=m.label if first else "_")


def _finish(fig: Figure, axes: list) -> Figure:
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best")
    return fig


def body_figures(runs: list[Run], compares: list[CompareData], window: float | None,
                 refs: References | None = None) -> dict[str, Figure]:
    refs = refs or References()
    names = list(dict.fromkeys(n for r in runs for n in r.bodies))
    figs = {}
    for name in names:
        runs_data = [(r.label, r.bodies[name]) for r in runs if name in r.bodies]
        for topic, (title, panels) in BODY_TOPICS.items():
            use_filter = window if topic == "acceleration" else None
            if use_filter:
                title += "\n" + cutoff_text(use_filter)
            fig, axes = _new_figure(len(panels), f"body '{name}': {title}")
            overlaid = False
            for ax, panel in zip(axes, panels):
                _plot_runs(ax, runs_data, panel, use_filter)
                _plot_compare(ax, compares, panel.quantity, name, panel.scale)
                overlays = refs.body(name, panel.quantity)
                _plot_overlays(ax, overlays, panel.scale)
                if overlays:
                    _mark(ax, refs.body_markers.get(name, []), not overlaid)
                    overlaid = True
                ax.set_ylabel(panel.label)
            figs[f"{name}_{topic}"] = _finish(fig, axes)
    return figs


def _panels_figure(runs_data: list[tuple[str, dict]], panels: list[Panel], title: str) -> tuple[Figure, list]:
    """One axis per panel, every run's curve on each."""
    fig, axes = _new_figure(len(panels), title)
    for ax, panel in zip(axes, panels):
        _plot_runs(ax, runs_data, panel, None)
        ax.set_ylabel(panel.label)
    return fig, axes


def diagnostics_figure(runs: list[Run]) -> Figure | None:
    runs_data = [(r.label, r.series) for r in runs if r.series.get("time") is not None and len(r.series["time"])]
    if not runs_data:
        return None
    fig, axes = _panels_figure(runs_data, DIAGNOSTICS, "global diagnostics of the fluid")
    axes[-1].set_yscale("log")  # dt spans decades when a body slams
    return _finish(fig, axes)


def gauge_figure(runs: list[Run], compares: list[CompareData], refs: References | None = None) -> Figure | None:
    refs = refs or References()
    names = list(dict.fromkeys(n for r in runs for n in r.gauges))
    if not names:
        return None
    fig, axes = _new_figure(len(names), "wave gauges (elevation above the still level) and pressure probes")
    for ax, name in zip(axes, names):
        data = [(r.label, r.gauges[name]) for r in runs if name in r.gauges]
        # an elevation gauge records eta, a pressure probe p
        quantity = "eta" if any("eta" in d for _, d in data) else "p"
        panel = Panel(quantity, quantity, None, f"gauge '{name}': " + ("η [m]" if quantity == "eta" else "p [Pa]"))
        _plot_runs(ax, data, panel, None)
        _plot_compare(ax, compares, quantity, name, 1.0)
        _plot_overlays(ax, refs.gauges.get(name, []))
        _mark(ax, refs.gauge_markers.get(name, []), True)
        ax.set_ylabel(panel.label)
    return _finish(fig, axes)


WAVEMAKER_PANELS = [Panel("displacement", "displacement", None, "paddle displacement X [m]"),
                    Panel("correction", "correction", None, r"absorption correction $\xi$ [m]"),
                    Panel("sensor_eta", "sensor_eta", None, r"elevation at the sensor $\eta_m$ [m]")]


def wavemaker_figure(runs: list[Run]) -> Figure | None:
    """An absorbing paddle's displacement, its correction and what its sensor measured."""
    data = [(r.label, r.wavemaker) for r in runs if r.wavemaker]
    if not data:
        return None
    return _finish(*_panels_figure(data, WAVEMAKER_PANELS, "absorbing paddle (run.h5 /wavemaker)"))


def pressure_profile_figure(profile: PressureProfile, run: Run) -> Figure:
    """Each fluid particle's pressure against its height at the last snapshot, with the exact profile."""
    t = run.snapshot_times[-1] if len(run.snapshot_times) else math.nan
    fig = Figure(figsize=(6.0, 5.0), layout="constrained")
    ax = fig.subplots()
    fig.suptitle(f"fluid pressure against height at t = {t:.4g} s", fontsize=11)
    ax.plot(profile.p, profile.z, ".", ms=1.5, color="C0", label=run.label)
    z = np.array([min(0.0, float(profile.z.min())), profile.depth])
    ax.plot(profile.exact(z), z, color="k", lw=2.0, label=profile.label)
    ax.set_xlabel("pressure p [Pa]")
    ax.set_ylabel("height z [m]")
    ax.grid(True, alpha=0.3)
    return _finish(fig, [ax])


def cavity_figures(runs: list[Run], out_dir: Path) -> tuple[dict[str, Figure], list[Path]]:
    """Water mass inside each pierced box over time: a figure per body, a CSV per run and body."""
    from .cavity import water_inside

    curves: dict[str, list] = {}
    csvs = []
    for r in runs:
        for name, (t, mass) in water_inside(r.path).items():
            curves.setdefault(name, []).append((r.label, t, mass))
            csv = out_dir / (f"{name}_water_inside.csv" if len(runs) == 1 else f"{r.path.name}_{name}_water_inside.csv")
            np.savetxt(csv, np.column_stack([t, mass]), delimiter=",", fmt="%.9g",
                       header="time [s],water inside [kg/m]", comments="")
            csvs.append(csv)
    figs = {}
    for name, items in curves.items():
        fig, (ax,) = _new_figure(1, f"body '{name}': water inside the cavity (fluid particles in the inner rectangle)")
        for label, t, mass in items:
            ax.plot(t, mass, lw=1.0, label=label)
        ax.set_ylabel("water inside [kg/m]")
        figs[f"{name}_water_inside"] = _finish(fig, [ax])
    return figs, csvs


def warn_unplotted(compares: list[CompareData], runs: list[Run]) -> None:
    bodies = {n for r in runs for n in r.bodies}
    gauges = {n for r in runs for n in r.gauges}
    for cmp in compares:
        for col in cmp.columns:
            known = bodies if col.quantity in BODY_QUANTITIES else gauges
            if col.quantity in BODY_QUANTITIES and col.quantity not in PLOTTED_BODY:
                why = "is not plotted (plotted: " + ", ".join(sorted(PLOTTED_BODY)) + ")"
            elif col.target is not None and col.target not in known:
                why = f"names '{col.target}', which is not in the runs"
            elif not known:
                why = "has nothing to compare with in the runs"
            else:
                continue
            print(f"warning: --compare {cmp.label}: column {col.quantity}"
                  f"{':' + col.target if col.target else ''} {why}", file=sys.stderr)


def save(fig: Figure, out_dir: Path, name: str, pdf: bool) -> list[Path]:
    paths = [out_dir / f"{name}.png"]
    fig.savefig(paths[0], dpi=120)
    if pdf:
        paths.append(out_dir / f"{name}.pdf")
        fig.savefig(paths[1])
    return paths


def postprocess(runs: list[Run], out_dir: Path, compares: list[CompareData], window: float | None,
                pdf: bool) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    warn_unplotted(compares, runs)
    refs = run_references(runs[0])  # the first run's case: overlaid runs usually differ in dx only
    figs = body_figures(runs, compares, window, refs)
    cavity, csvs = cavity_figures(runs, out_dir)
    figs.update(cavity)
    for name, fig in (("gauges", gauge_figure(runs, compares, refs)), ("wavemaker", wavemaker_figure(runs)),
                      ("diagnostics", diagnostics_figure(runs))):
        if fig is not None:
            figs[name] = fig
    if refs.pressure_profile is not None:
        figs["pressure_profile"] = pressure_profile_figure(refs.pressure_profile, runs[0])
    return [p for name, fig in figs.items() for p in save(fig, out_dir, name, pdf)] + csvs
