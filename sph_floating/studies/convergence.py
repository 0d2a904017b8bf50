"""`sphfloat convergence CASE --dx A B C`: the case at several resolutions, its declared error
metric (`reference:`, sph_floating.validation.metrics) at each, and error against wall time."""

from __future__ import annotations

import csv
import datetime
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

from ..case.loading import load_case
from ..errors import UsageError
from ..validation import metrics

COLUMNS = ("dx", "particles", "steps", "wall_time_s", "status", "value", "error", "observed_order")


@dataclass
class Study:
    case: str
    metric: str
    unit: str
    rows: list[dict]
    notes: list[str] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)


def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def run_study(case_path: str, dxs: list[float], overrides: list[str], out_dir: Path | None = None) -> Study:
    from ..run import execute

    if len(dxs) < 2 or len(set(dxs)) != len(dxs) or min(dxs) <= 0:
        raise UsageError(f"--dx: give at least two different positive spacings, got {dxs}")
    dxs = sorted(dxs, reverse=True)  # coarse (fast) first: a bad case fails early and cheaply
    # every resolution is validated before anything runs
    cases = [load_case(case_path, [*overrides, f"numerics.dx={dx!r}", "output.vtu=false"]) for dx in dxs]
    for c in cases:
        metrics.check(c)
    ref = cases[0].reference
    if out_dir is None:
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        out_dir = Path("runs") / f"convergence-{cases[0].name}-{stamp}"
    out_dir = Path(out_dir)
    rows, notes, unit = [], [], "relative"
    for i, (dx, case) in enumerate(zip(dxs, cases), start=1):
        _log(f"[{i}/{len(dxs)}] dx = {dx:g} m ...")
        run_dir = out_dir / f"dx-{dx:g}"
        summary = execute(case, run_dir, quiet=True, progress=False)
        row = {"dx": dx, "particles": summary["particles"], "steps": summary["steps"],
               "wall_time_s": summary["wall_time_s"], "status": summary["status"], "value": math.nan,
               "error": math.nan, "observed_order": math.nan}
        if summary["status"] == "completed":
            res = metrics.evaluate(case, run_dir)
            unit = res.unit
            row["error"] = res.error
            row["value"] = res.value if res.value is not None else math.nan
            if res.note:
                notes.append(f"dx = {dx:g} m: {res.note}")
        else:
            notes.append(f"dx = {dx:g} m: {summary['status']}: {summary['exit_reason']}")
        _log(f"      {summary['status']}, {summary['steps']} steps, {summary['wall_time_s']:.1f} s, "
             f"error {row['error']:.4g}" + ("" if math.isnan(row["value"]) else f", value {row['value']:.6g}"))
        rows.append(row)
    if ref.metric == "richardson":
        notes.insert(0, _richardson(rows, ref.quantity))
    orders = metrics.observed_orders(np.array([r["dx"] for r in rows]), np.array([r["error"] for r in rows]))
    for r, p in zip(rows, orders):
        r["observed_order"] = p
    study = Study(cases[0].name, ref.metric, unit, rows, notes)
    out_dir.mkdir(parents=True, exist_ok=True)
    study.files = [write_csv(study, out_dir / "convergence.csv"), write_markdown(study, out_dir / "convergence.md"),
                   write_plot(study, out_dir / "convergence.png")]
    return study


def _richardson(rows: list[dict], quantity: str) -> str:
    ok = [r for r in rows if math.isfinite(r["value"])]
    if len(ok) < 2:
        return f"richardson: fewer than two completed runs of {quantity}; no error"
    q_ext, p, errors = metrics.richardson([r["dx"] for r in ok], [r["value"] for r in ok])
    for r, e in zip(ok, errors):
        r["error"] = float(e)
    if math.isfinite(p) and p > 0:
        return (f"richardson: {quantity} extrapolated from the three finest runs to {q_ext:.6g}, "
                f"observed order p = {p:.2f}; errors relative to that")
    if len(ok) < 3:
        why = f"only {len(ok)} runs completed"
    elif math.isnan(p):
        why = "it oscillates over the three finest runs (no observed order)"
    else:
        why = f"the differences grow with refinement over the three finest runs (observed order p = {p:.2f})"
    return f"richardson: {quantity}: {why}; errors relative to the finest run, {q_ext:.6g}"


def _fmt(v, digits=4) -> str:
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.{digits}g}"
    return str(v)


def write_csv(study: Study, path: Path) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLUMNS)
        for r in study.rows:
            w.writerow(_fmt(r[c], 9) if isinstance(r[c], float) else r[c] for c in COLUMNS)
    return path


def markdown_table(study: Study) -> str:
    has_value = any(math.isfinite(r["value"]) for r in study.rows)
    head = ["dx [m]", "particles", "steps", "wall time [s]", f"error [{study.unit}]", "observed order"]
    if has_value:
        head.insert(4, "value")
    lines = [f"Convergence of `{study.case}`, metric `{study.metric}`", "",
             "| " + " | ".join(head) + " |", "|" + "---:|" * len(head)]
    for r in study.rows:
        cells = [_fmt(r["dx"]), str(r["particles"]), str(r["steps"]), f"{r['wall_time_s']:.1f}",
                 _fmt(r["error"]) if r["status"] == "completed" else r["status"], _fmt(r["observed_order"], 3)]
        if has_value:
            cells.insert(4, _fmt(r["value"], 6))
        lines.append("| " + " | ".join(cells) + " |")
    if study.notes:
        lines += [""] + [f"- {n}" for n in study.notes]
    return "\n".join(lines) + "\n"


def write_markdown(study: Study, path: Path) -> Path:
    path.write_text(markdown_table(study))
    return path


def write_plot(study: Study, path: Path) -> Path:
    fig = Figure(figsize=(10.0, 4.2), layout="constrained")
    ax_t, ax_dx = fig.subplots(1, 2)
    ok = [r for r in study.rows if math.isfinite(r["error"]) and r["error"] > 0]
    for ax, key, xlabel in ((ax_t, "wall_time_s", "wall time [s]"), (ax_dx, "dx", "particle spacing dx [m]")):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(f"error [{study.unit}]")
        ax.grid(True, which="both", alpha=0.3)
        if not ok:
            ax.text(0.5, 0.5, "no positive finite error to plot", transform=ax.transAxes, ha="center")
            continue
        x = np.array([max(r[key], 1e-6) for r in ok])
        y = np.array([r["error"] for r in ok])
        ax.loglog(x, y, "o-", color="C0", label=study.metric)
        for xi, yi, r in zip(x, y, ok):
            right = xi == x.max()  # keep the rightmost label inside the axes
            ax.annotate(f"dx={r['dx']:g}", (xi, yi), textcoords="offset points", xytext=(-4 if right else 4, 4),
                        ha="right" if right else "left", fontsize=7)
        ax.margins(0.1)
    if len(ok) >= 2:  # slope guides through the coarsest point
        d = np.array([r["dx"] for r in ok])
        for order, style in ((1, ":"), (2, "--")):
            ax_dx.loglog(d, ok[0]["error"] * (d / d[0]) ** order, style, color="gray", lw=0.8,
                         label=f"order {order}")
        ax_dx.legend(fontsize=8)
    ax_t.legend(fontsize=8)
    for ax in (ax_t, ax_dx):
        _log_ticks(ax)
    ax_t.set_title("error against wall time")
    ax_dx.set_title("error against resolution")
    fig.suptitle(f"convergence of {study.case} ({study.metric})", fontsize=11)
    fig.savefig(path, dpi=120)
    return path


def _log_ticks(ax) -> None:
    """Plain-number labels at 1..9, 1-2-5 or 1 x 10^n, by the span of each axis: a study spans
    about a decade, where matplotlib's default labels only 10^n or overlaps its minor labels."""
    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        if lo <= 0 or hi <= lo:
            continue
        span = math.log10(hi / lo)
        subs = tuple(range(1, 10)) if span < 1.0 else (1.0, 2.0, 5.0) if span < 2.5 else (1.0,)
        axis.set_major_locator(LogLocator(base=10, subs=subs))
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(NullFormatter())
