"""Checkpoints: everything the loop needs to continue bit for bit (particles, rates when they are
fresh, schedules, step counter, and what each component hands over), written atomically to
RUN_DIR/checkpoint.h5.

Layout: attrs (t, step, ..., schedules and extra as JSON); datasets x, v, rho, p, m, wall_acc, acc,
drho in the solver's slots and fluid_id (the build's index of each fluid slot); a group per
component with state: its arrays as datasets, the rest as JSON in attr `state`.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import h5py
import numpy as np

from ..errors import CaseError

NAME = "checkpoint.h5"
# the particle arrays, in the solver's slots (fluid_id: which build particle each fluid slot holds)
STATE = ("x", "v", "rho", "p", "m", "wall_acc", "acc", "drho", "fluid_id")


def write_checkpoint(run_dir: Path, sim, schedules: dict[str, object], extra: dict,
                     components: dict[str, dict]) -> None:
    """components: per component name, its state_for_checkpoint()."""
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
        for key in STATE:
            f[key] = getattr(sys, key)
        for name, state in components.items():
            if not state:
                continue
            g = f.create_group(name)
            for key, value in state.items():
                if isinstance(value, np.ndarray):
                    g[key] = value
            g.attrs["state"] = json.dumps({k: v for k, v in state.items() if not isinstance(v, np.ndarray)})
    os.replace(tmp, run_dir / NAME)


def read_checkpoint(run_dir: Path, sim, schedules: dict[str, object]) -> tuple[dict, dict[str, dict]]:
    """Restore the state into a freshly built simulation; returns the `extra` dict and, per
    component name, the state it handed over (for its restore)."""
    path = Path(run_dir) / NAME
    sys = sim.system
    with h5py.File(path, "r") as f:
        for key in STATE:
            arr = getattr(sys, key)
            if key in ("m", "fluid_id") and key not in f:
                continue  # written before the solver reordered its slots: the build's order and masses
            if arr.shape != f[key].shape:
                raise CaseError(f"{path}: the checkpoint does not fit this case ({key} has shape {f[key].shape}, "
                                f"the scene {arr.shape}); resume only with overrides of time.t_end")
            arr[...] = f[key][...]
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
        components = {}
        for name, g in f.items():
            if isinstance(g, h5py.Group):
                components[name] = {**json.loads(g.attrs.get("state", "{}")), **{k: ds[...] for k, ds in g.items()}}
        return json.loads(f.attrs["extra"]), components
