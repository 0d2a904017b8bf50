#!/usr/bin/env python
"""Regenerate the regression reference of a small body-free run (tests/data/dam_break_reference.npz).

    python scripts/make_reference.py
Only do this after a deliberate change of the numerics; the regression test compares bit for bit
on one thread, so that changes that should not touch body-free scenes (bodies, wavemakers,
outputs) are seen not to.
"""

from pathlib import Path

import numba
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OVERRIDES = ["numerics.dx=0.01", "time.t_end=0.05", "time.output_every=0.05"]


def run_reference():
    from sph_floating.build import build_scene
    from sph_floating.case.loading import load_case
    from sph_floating.simulation import Simulation

    numba.set_num_threads(1)
    sim = Simulation(build_scene(load_case(ROOT / "cases" / "dam_break.yaml", OVERRIDES)))
    sim.run()
    sys = sim.system
    return {"x": sys.x.copy(), "v": sys.v.copy(), "rho": sys.rho.copy(), "t": np.array(sim.t), "steps": np.array(sim.step)}


if __name__ == "__main__":
    out = ROOT / "tests" / "data" / "dam_break_reference.npz"
    np.savez_compressed(out, **run_reference())
    print(f"wrote {out}")
