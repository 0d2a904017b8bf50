"""The solver stores the fluid in cell order every few steps (solver.FluidSystem.reorder_fluid): the
physics does not see it beyond round-off, and everything written names the build's particles."""

import h5py
import numpy as np

from sph_floating import simulation
from sph_floating.build import build_scene
from sph_floating.case.loading import load_case

from ..conftest import CASES, run_case

DAM_BREAK = ["numerics.dx=0.02", "time.t_end=0.3"]


def _state_after(steps: int, reorder_every: int, monkeypatch) -> tuple[simulation.Simulation, dict]:
    monkeypatch.setattr(simulation, "REORDER_EVERY", reorder_every)
    sim = simulation.Simulation(build_scene(load_case(CASES / "dam_break.yaml", DAM_BREAK)))
    for _ in range(steps):
        sim.advance()
    sys = sim.system
    return sim, {key: sys.in_build_order(getattr(sys, key)) for key in ("x", "v", "rho", "m")}


def test_reordering_changes_the_flow_by_round_off_only(monkeypatch):
    """120 steps of a dam break collapsing (about 0.1 s), reordered every 20 steps or never: the same
    particles at the same places to round-off (summation order only; a wrong permutation of any
    array would move particles by dx)."""
    sim, reordered = _state_after(120, 20, monkeypatch)
    order = sim.system.fluid_id
    assert sorted(order) == list(range(sim.system.nf)) and not np.array_equal(order, np.arange(sim.system.nf))
    _, plain = _state_after(120, 10**9, monkeypatch)
    assert np.array_equal(reordered["m"], plain["m"])
    for key, atol in (("x", 1e-9), ("v", 1e-7), ("rho", 1e-5)):
        assert np.allclose(reordered[key], plain[key], rtol=0.0, atol=atol), (key, np.abs(reordered[key] - plain[key]).max())
    assert np.abs(plain["v"]).max() > 0.5  # the column is collapsing, not at rest


def test_snapshots_follow_each_particle_across_reorderings(tmp_path):
    """In run.h5 particle k is the same particle in every snapshot: between snapshots 0.01 s apart
    none moves further than the fastest speed allows, though the solver reordered its slots between."""
    summary, run_dir = run_case(CASES / "dam_break.yaml", tmp_path, DAM_BREAK + ["time.output_every=0.01", "output.vtu=false"])
    assert summary["steps"] > 3 * simulation.REORDER_EVERY
    with h5py.File(run_dir / "run.h5") as f:
        x, v = f["particles/fluid/x"][:], f["particles/fluid/v"][:]
        t = f["snapshots/time"][:]
    for k in range(len(t) - 1):
        vmax = np.sqrt((v[k : k + 2] ** 2).sum(-1)).max()
        step = np.sqrt(((x[k + 1] - x[k]) ** 2).sum(-1)).max()
        assert step <= 1.5 * vmax * (t[k + 1] - t[k]) + 1e-12, (t[k], step, vmax)
