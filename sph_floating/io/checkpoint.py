"""Checkpoints: everything the loop needs to continue bit for bit (particles, rates when they are
fresh, bodies, schedules, step counter), written atomically to RUN_DIR/checkpoint.h5."""

from __future__ import annotations

import json
import os
from pathlib import Path

import h5py

from ..errors import CaseError

NAME = "checkpoint.h5"


def write_checkpoint(run_dir: Path, sim, schedules: dict[str, object], extra: dict) -> None:
    sys = sim.system
    tmp = run_dir / (NAME + ".tmp")
    with h5py.File(tmp, "w") as f:
        f.attrs["t"] = sim.t
        f.attrs["step"] = sim.step
        f.attrs["fresh"] = bool(sys.fresh)
        f.attrs["n_evaluations"] = sys.n_evaluations
        f.attrs["min_dt"] = sim.min_dt
        f.attrs["dt_last"] = sim.dt_control.last
        f.attrs["limiter"] = sim.dt_control.limiter
        f.attrs["limiter_steps"] = json.dumps(sim.limiter_steps)
        f.attrs["schedules"] = json.dumps({k: s.count for k, s in schedules.items()})
        f.attrs["extra"] = json.dumps(extra)
        for key in ("x", "v", "rho", "p", "wall_acc", "acc", "drho"):
            f[key] = getattr(sys, key)
        if sim.bodies is not None:
            for key in ("q", "qdot", "qddot", "force", "moment"):
                f[f"bodies/{key}"] = getattr(sim.bodies, key)
    os.replace(tmp, run_dir / NAME)


def read_checkpoint(run_dir: Path, sim, schedules: dict[str, object]) -> dict:
    """Restore the state into a freshly built simulation; returns the `extra` dict."""
    path = Path(run_dir) / NAME
    sys = sim.system
    with h5py.File(path, "r") as f:
        for key in ("x", "v", "rho", "p", "wall_acc", "acc", "drho"):
            arr = getattr(sys, key)
            if arr.shape != f[key].shape:
                raise CaseError(f"{path}: the checkpoint does not fit this case ({key} has shape {f[key].shape}, "
                                f"the scene {arr.shape}); resume only with overrides of time.t_end")
            arr[...] = f[key][...]
        if sim.bodies is not None:
            for key in ("q", "qdot", "qddot", "force", "moment"):
                getattr(sim.bodies, key)[...] = f[f"bodies/{key}"][...]
        sim.t = float(f.attrs["t"])
        sim.step = int(f.attrs["step"])
        sys.fresh = bool(f.attrs["fresh"])
        sys.n_evaluations = int(f.attrs["n_evaluations"])
        sim.min_dt = float(f.attrs["min_dt"])
        sim.dt_control.last = float(f.attrs["dt_last"])
        sim.dt_control.limiter = str(f.attrs["limiter"])
        sim.limiter_steps = json.loads(f.attrs["limiter_steps"])
        for k, count in json.loads(f.attrs["schedules"]).items():
            schedules[k].count = count
        return json.loads(f.attrs["extra"])
