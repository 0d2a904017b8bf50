"""A run directory read into numpy arrays: finished, interrupted, killed, or still running (its
run.h5 can be read between the run's writes, see sph_floating.io.record)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np
import yaml

from ..errors import UsageError

# a read that meets a write in progress is tried again, waiting 0.1 s, 0.2 s, ...
READ_TRIES = 5
RETRY_WAIT_S = 0.1


@dataclass
class Run:
    path: Path
    summary: dict
    dx: float | None
    series: dict[str, np.ndarray]
    bodies: dict[str, dict[str, np.ndarray]]
    gauges: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    snapshot_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    wavemaker: dict[str, np.ndarray] = field(default_factory=dict)  # an absorbing paddle's record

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


def _mid_write(exc: Exception) -> bool:
    """Whether exc is what a read meets in a file that a running run is writing: an OSError, or
    h5py's KeyError for an object listed but not yet readable ("len not positive after adjustment
    for EOA"); not the KeyError of an object that does not exist."""
    return isinstance(exc, OSError) or (isinstance(exc, KeyError) and "doesn't exist" not in str(exc))


def _tried(path: Path, action):
    """action(), tried again while it fails as a read meeting a running run's write would."""
    for attempt in range(READ_TRIES):
        try:
            return action()
        except (OSError, KeyError) as exc:  # a running run in the middle of a write, or a damaged file
            if not _mid_write(exc):
                raise
            error = exc
            if attempt + 1 < READ_TRIES:
                time.sleep(RETRY_WAIT_S * (attempt + 1))
    raise UsageError(f"{path}: cannot be read ({error})") from None


def _open(path: Path) -> h5py.File:
    # no file lock: a run writes without one, and a reader must not hold it up
    return h5py.File(path, "r", locking=False)


def open_record(run_dir: Path) -> h5py.File:
    """run.h5 opened for reading, also while its run is still writing it."""
    path = h5_path(run_dir)
    return _tried(path, lambda: _open(path))


def read_record(run_dir: Path, read):
    """read(f) on run.h5, the whole read tried again if it meets a write of a running run."""
    path = h5_path(run_dir)

    def once():
        with _open(path) as f:
            return read(f)

    return _tried(path, once)


def _rows(g: h5py.Group) -> dict[str, np.ndarray]:
    """A group's series, as many rows as its `time` has: a running run writes `time` last."""
    n = g["time"].shape[0] if "time" in g else None
    return {k: g[k][:n] for k in g if isinstance(g[k], h5py.Dataset)}


def _groups(f: h5py.File, root: str) -> dict[str, dict[str, np.ndarray]]:
    if root not in f:
        return {}
    return {name: _rows(g) for name, g in f[root].items() if isinstance(g, h5py.Group)}


def _case_dx(f: h5py.File) -> float | None:
    """numerics.dx of the recorded case: a run still going has no summary yet."""
    try:
        return float(yaml.safe_load(f["case"][()])["numerics"]["dx"])
    except (KeyError, TypeError, ValueError, yaml.YAMLError):
        return None


def load_run(run_dir: Path) -> Run:
    """A run directory read into arrays: finished, interrupted, killed or still running."""
    run_dir = Path(run_dir)

    def read(f):
        return (_rows(f["series"]) if "series" in f else {}, _groups(f, "bodies"), _groups(f, "gauges"),
                f["snapshots/time"][:] if "snapshots/time" in f else np.zeros(0),
                float(f.attrs["stats_dx"]) if "stats_dx" in f.attrs else _case_dx(f),
                _rows(f["wavemaker"]) if "wavemaker" in f else {})

    series, bodies, gauges, times, dx, wavemaker = read_record(run_dir, read)
    summary_path = run_dir / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    dx = summary.get("dx", dx)
    return Run(run_dir, summary, dx, series, bodies, gauges, times, wavemaker)
