"""A finished (or interrupted) run directory read into numpy arrays."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from ..errors import UsageError


@dataclass
class Run:
    path: Path
    summary: dict
    dx: float | None
    series: dict[str, np.ndarray]
    bodies: dict[str, dict[str, np.ndarray]]
    gauges: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    snapshot_times: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def label(self) -> str:
        return f"{self.path.name} (dx = {self.dx:g} m)" if self.dx else self.path.name


def h5_path(run_dir: Path) -> Path:
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UsageError(f"{run_dir}: not a directory (give a run directory written by `sphfloat run`)")
    path = run_dir / "run.h5"
    if not path.is_file():
        raise UsageError(f"{run_dir}: no run.h5 in it (give a run directory written by `sphfloat run`)")
    return path


def open_record(run_dir: Path) -> h5py.File:
    path = h5_path(run_dir)
    try:
        return h5py.File(path, "r")
    except OSError as exc:  # a run still writing it holds it open, or the file is damaged
        raise UsageError(f"{path}: cannot be read ({exc}); is the run still going?") from None


def _groups(f: h5py.File, root: str) -> dict[str, dict[str, np.ndarray]]:
    if root not in f:
        return {}
    return {name: {k: g[k][:] for k in g} for name, g in f[root].items() if isinstance(g, h5py.Group)}


def load_run(run_dir: Path) -> Run:
    run_dir = Path(run_dir)
    with open_record(run_dir) as f:
        series = {k: f["series"][k][:] for k in f["series"]} if "series" in f else {}
        bodies = _groups(f, "bodies")
        gauges = _groups(f, "gauges")
        times = f["snapshots/time"][:] if "snapshots/time" in f else np.zeros(0)
        dx = float(f.attrs["stats_dx"]) if "stats_dx" in f.attrs else None
    summary_path = run_dir / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    dx = summary.get("dx", dx)
    return Run(run_dir, summary, dx, series, bodies, gauges, times)
