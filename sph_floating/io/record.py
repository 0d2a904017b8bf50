"""run.h5, the native record: written incrementally, readable while the run goes on and after it
was killed.

The writer holds the file open only while it writes (a snapshot, a batch of series rows, the
final status) and takes no HDF5 file lock, so any reader, `h5py.File(run.h5)` included, can open
it between writes. Between writes the file on disk is complete and consistent, which is also what
keeps a killed run readable. Within one write the rows' `time` is written last, after a flush: a
reader that sees a time sees its row (snapshot particles, series columns) in full, so readers
count rows by `time` (sph_floating.postprocess.rundata). SWMR was the alternative; it leaves a
killed run's file marked "open for write", unreadable without swmr=True or h5clear.

Layout (format_version 1):
  /            attrs creator, version, format_version, case_sha256, created_utc, numpy, numba,
               threads, completed, status
  /case        resolved case YAML (string)
  /snapshots/time, /snapshots/step         (n_out,)
  /particles/<group>/x, v  (n_out, n, 2);  rho, p  (n_out, n)
  /series/<name>           (n_series,)  global diagnostics
  /bodies/<name>/<field>   (n_steps, ...)  time, position, angle, velocity, omega, acceleration,
                           angular_acceleration, force, moment (components.bodies)
  /gauges/<name>/time, eta | p
"""

from __future__ import annotations

import contextlib
import datetime
import hashlib
import platform
from pathlib import Path

import h5py
import numba
import numpy as np

from .. import __version__

FORMAT_VERSION = 1


def _append(ds: h5py.Dataset, values) -> None:
    values = np.asarray(values)
    n = ds.shape[0]
    ds.resize(n + values.shape[0], axis=0)
    ds[n:] = values


class RunRecord:
    def __init__(self, path, case_yaml: str, groups: list[tuple[str, int]]):
        self.path = Path(path)
        self._file: h5py.File | None = None
        with self._writing("w") as f:
            a = f.attrs
            a["creator"] = f"sph_floating {__version__}"
            a["version"] = __version__
            a["format_version"] = FORMAT_VERSION
            a["case_sha256"] = hashlib.sha256(case_yaml.encode()).hexdigest()
            a["created_utc"] = datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds")
            a["numpy"] = np.__version__
            a["numba"] = numba.__version__
            a["python"] = platform.python_version()
            a["threads"] = numba.get_num_threads()
            a["completed"] = False
            a["status"] = "running"
            f["case"] = case_yaml
            snap = f.create_group("snapshots")
            snap.create_dataset("time", (0,), "f8", maxshape=(None,))
            snap.create_dataset("step", (0,), "i8", maxshape=(None,))
            pg = f.create_group("particles")
            for name, n in groups:
                g = pg.create_group(name)
                for field, tail in (("x", (n, 2)), ("v", (n, 2)), ("rho", (n,)), ("p", (n,))):
                    g.create_dataset(field, (0, *tail), "f8", maxshape=(None, *tail), chunks=(1, *tail))
            f.create_group("series")

    def _open(self, mode: str = "a") -> h5py.File:
        if self._file is None:
            # no file lock: a reader's lock must never stop the run (readers take none either)
            self._file = h5py.File(self.path, mode, locking=False)
        return self._file

    def _release(self) -> None:
        if self._file is not None:
            f, self._file = self._file, None
            f.close()

    @contextlib.contextmanager
    def _writing(self, mode: str = "a"):
        """The open file for one write; closed after it, so that readers see a consistent file."""
        f = self._open(mode)
        try:
            yield f
        except BaseException:
            with contextlib.suppress(Exception):  # the write's own error is the one to report
                self._release()
            raise
        self._release()

    @property
    def f(self) -> h5py.File:
        """The open file, for reads and one-off writes at the end of a run (diagnostic state, CSV
        copies); held open until the next snapshot, flush or close."""
        return self._open()

    @classmethod
    def reopen(cls, path, t_resume: float) -> RunRecord:
        """Open an existing record to continue it, dropping whatever was written after t_resume."""
        self = cls.__new__(cls)
        self.path = Path(path)
        self._file = None
        with self._writing() as f:
            f.attrs["completed"] = False
            f.attrs["status"] = "running"
            tol = 1e-12 * max(1.0, abs(t_resume))
            times = f["snapshots/time"][:]
            n_snap = int(np.count_nonzero(times <= t_resume + tol))
            for ds in f["snapshots"].values():
                ds.resize(n_snap, axis=0)
            for group in f["particles"].values():
                for ds in group.values():
                    ds.resize(n_snap, axis=0)

            def cut(group):
                if "time" in group:
                    n = int(np.count_nonzero(group["time"][:] <= t_resume + tol))
                    for ds in group.values():
                        if isinstance(ds, h5py.Dataset):
                            ds.resize(n, axis=0)
                for sub in group.values():
                    if isinstance(sub, h5py.Group):
                        cut(sub)

            # every time series: the run's, the bodies', the gauges', a component's (/wavemaker)
            for name, group in f.items():
                if name not in ("snapshots", "particles") and isinstance(group, h5py.Group):
                    cut(group)
        return self

    def set_case(self, case_yaml: str) -> None:
        """Replace /case (a resumed run records the case it continues with)."""
        with self._writing() as f:
            f["case"][()] = case_yaml

    def snapshot_times(self) -> np.ndarray:
        with self._writing() as f:
            return f["snapshots/time"][:]

    def snapshot(self, t: float, step: int, fields: dict[str, dict[str, np.ndarray]]) -> None:
        with self._writing() as f:
            for name, data in fields.items():
                g = f["particles"][name]
                for field, arr in data.items():
                    _append(g[field], arr[None])
            f.flush()  # the particles on disk before the time that makes the snapshot count
            _append(f["snapshots/step"], [step])
            _append(f["snapshots/time"], [t])

    def append_series(self, group: str, columns: dict[str, np.ndarray]) -> None:
        """Rows of the series in `group`; its `time` column, if any, lands last (see the module notes)."""
        with self._writing() as f:
            g = f.require_group(group)
            keys = sorted(columns, key=lambda k: k == "time")
            for key in keys:
                values = np.asarray(columns[key], float)
                if key not in g:
                    g.create_dataset(key, (0, *values.shape[1:]), "f8", maxshape=(None, *values.shape[1:]))
                if key == "time" and len(keys) > 1:
                    f.flush()
                _append(g[key], values)

    def flush(self) -> None:
        """Write out what was written through `f` and close the file until the next write."""
        self._release()

    def close(self, status: str, stats: dict) -> None:
        with self._writing() as f:
            f.attrs["completed"] = status == "completed"
            f.attrs["status"] = status
            for k, v in stats.items():
                if isinstance(v, (int, float, str, bool)):
                    f.attrs[f"stats_{k}"] = v
