"""The component protocol (components/base.py): what the run asks of each component, and that
the run, the diagnostics and the checkpoints use only that."""

import logging

import numpy as np
import pytest

from sph_floating.build import build_scene
from sph_floating.case.loading import validate_case
from sph_floating.components.base import Component
from sph_floating.diagnostics import Diagnostics, SeriesRecorder
from sph_floating.io.checkpoint import read_checkpoint, write_checkpoint
from sph_floating.run import run_summary
from sph_floating.simulation import Simulation

BOX = {"shape": {"kind": "box", "width": 0.2, "height": 0.1}, "density": 500.0, "position": [0.6, 0.3]}


def tank(**sections):
    """A 1.5 m tank with 0.3 m of water at dx = 0.03; sections add components."""
    data = {"name": "c", "tank": {"length": 1.5, "height": 0.6},
            "fluid": {"sound_speed": 15.0, "blocks": [{"x": [0.2, 1.5], "z": [0.0, 0.3]}]},
            "numerics": {"dx": 0.03}, "time": {"t_end": 0.01, "output_every": 0.005}, "output": {"vtu": False}}
    data.update(sections)
    return build_scene(validate_case(data))


EVERYTHING = {"bodies": {"box": BOX}, "wavemaker": {"kind": "piston", "x": 0.2, "wave_height": 0.02, "period": 1.0},
              "beach": {"x_start": 1.0, "slope": 0.3},
              "gauges": {"every": 0.005, "probes": {"g": {"x": 0.5}}}}


class Spy(Component):
    """A component that records what the run asks of it."""

    name = "spy"

    def __init__(self, drives_flow=False):
        self.drives_flow = drives_flow
        self.seen = []

    def checks(self):
        return [self.check]

    def check(self, sim, health, at):
        self.seen.append(at)
        health.warn("spy", f"spy looked {at}")
        health.flag(np.arange(sim.system.nf) == 2)

    def summary(self):
        return {"spy_checks": len(self.seen)}


def test_defaults_are_no_ops():
    c = Component()
    assert (c.moves, c.drives_flow, list(c.state), list(c.rates)) == (False, False, [], [])
    assert c.checks() == [] and c.recorders() == [] and c.summary() == {} and c.energy_terms(9.81) == []
    assert c.state_for_checkpoint() == {}
    assert c.place(0.0, None) is None and c.after_fluid(0.0, None) is None and c.restore({}) is None


def test_only_named_components_are_built_in_order_and_only_moving_ones_reach_the_fluid_system():
    assert Simulation(tank()).components == []
    sim = Simulation(tank(**EVERYTHING))
    assert [c.name for c in sim.components] == ["bodies", "piston", "beach", "gauges"]
    assert sim.system.components == [sim.component("bodies"), sim.component("piston")]
    assert sim.bodies is sim.component("bodies").coupling and sim.component("nothing") is None
    # the bodies' ODE state is integrated with the fluid's
    assert sim.system.state[-2] is sim.bodies.q and sim.system.state[-1] is sim.bodies.qdot
    assert [r.name for c in sim.components for r in c.recorders()] == ["bodies", "gauges"]


def test_diagnostics_run_component_checks_after_the_fluid_checks():
    scene = tank()
    sim = Simulation(scene)
    sim.dt_control.last = 1e-4
    spy = Spy()
    diagnostics = Diagnostics(scene, logging.getLogger("test"), [spy])
    diagnostics(sim)
    assert spy.seen == ["at t = 0 s (step 0)"]
    assert diagnostics.warnings == ["spy looked at t = 0 s (step 0)"]
    assert np.flatnonzero(diagnostics.flagged).tolist() == [2]
    diagnostics(sim)
    assert len(spy.seen) == 2 and len(diagnostics.warnings) == 1  # a warning is logged once


def test_a_component_that_drives_the_flow_turns_the_energy_check_off():
    scene = tank()
    assert Diagnostics(scene, logging.getLogger("test"), [Spy()]).closed
    assert not Diagnostics(scene, logging.getLogger("test"), [Spy(drives_flow=True)]).closed
    assert not Diagnostics(scene, logging.getLogger("test"), Simulation(tank(**EVERYTHING)).components).closed
    free_body = Simulation(tank(bodies={"box": BOX})).components
    assert Diagnostics(scene, logging.getLogger("test"), free_body).closed


def test_body_energy_terms_are_kinetic_and_potential():
    bodies = Simulation(tank(bodies={"box": BOX})).component("bodies")
    c = bodies.coupling
    c.qdot[0] = [1.0, 2.0, 3.0]
    mass, inertia = c.bodies[0].props.mass, c.bodies[0].props.inertia
    kinetic, potential = bodies.energy_terms(9.81)
    assert kinetic == pytest.approx(0.5 * mass * 5.0 + 0.5 * inertia * 9.0)
    assert potential == pytest.approx(mass * 9.81 * 0.3)


def test_summary_has_the_components_entries():
    sim = Simulation(tank(beach={"x_start": 1.0, "slope": 0.3}))
    sim.components.append(Spy())
    series = SeriesRecorder(sim.scene, logging.getLogger("test"))
    diagnostics = Diagnostics(sim.scene, logging.getLogger("test"), sim.components)
    s = run_summary(sim, series, diagnostics, ("completed", "reached t_end", 0), 0.0, False, "run")
    assert s["fluid_in_bodies"] == {}  # every summary has it
    assert list(s)[-2:] == ["fluid_in_beach", "spy_checks"]
    assert s["fluid_in_beach"] == {"checks_with_fluid_inside": 0, "max_depth_over_dx": 0.0}


def test_checkpoint_writes_and_restores_what_components_hand_over(tmp_path):
    scene = tank(**EVERYTHING)
    sim = Simulation(scene)
    bodies, beach = sim.component("bodies"), sim.component("beach")
    bodies.coupling.q[0] = [0.61, 0.29, 0.05]
    bodies.coupling.force[0] = [1.5, -2.5]
    bodies.fluid_inside = {"box": {"checks_with_fluid_inside": 3, "max_depth_over_dx": 0.25}}
    bodies.accel_scale = np.array([9.81])
    beach.fluid_inside["checks_with_fluid_inside"] = 7
    schedules = {"snapshots": type("Count", (), {"count": 4})()}
    write_checkpoint(tmp_path, sim, schedules, {"series": {}},
                     {c.name: c.state_for_checkpoint() for c in sim.components})

    fresh = Simulation(build_scene(scene.case))
    extra, states = read_checkpoint(tmp_path, fresh, schedules)
    assert extra == {"series": {}} and sorted(states) == ["beach", "bodies"]  # no state, no group
    q = fresh.bodies.q
    for component in fresh.components:
        component.restore(states.get(component.name, {}))
    restored = fresh.component("bodies")
    assert fresh.bodies.q is q and fresh.system.state[-2] is q  # in place: the RK stages hold it
    assert np.array_equal(q, bodies.coupling.q) and np.array_equal(fresh.bodies.force, bodies.coupling.force)
    assert restored.fluid_inside == bodies.fluid_inside and restored.accel_scale.tolist() == [9.81]
    assert fresh.component("beach").summary()["fluid_in_beach"]["checks_with_fluid_inside"] == 7


def test_checkpoints_written_before_components_held_their_tallies_still_resume(tmp_path):
    """Those kept the body arrays under /bodies and the tallies with the diagnostics' state."""
    import h5py

    from sph_floating.io.record import RunRecord
    from sph_floating.run import _restore
    from sph_floating.schedules import TimeInterval

    scene = tank(bodies={"box": BOX}, beach={"x_start": 1.0, "slope": 0.3})
    sim = Simulation(scene)
    sim.bodies.q[0, 0] = 0.62
    log = logging.getLogger("test")
    tallies = {"fluid_in_bodies": {"box": {"checks_with_fluid_inside": 1, "max_depth_over_dx": 0.5}},
               "fluid_in_beach": {"checks_with_fluid_inside": 2, "max_depth_over_dx": 0.1}, "accel_scale": [10.0]}
    old_extra = {"series": SeriesRecorder(scene, log).state(), "diagnostics": {**Diagnostics(scene, log).state(), **tallies}}
    schedules = {"snapshots": TimeInterval(0.005, 0.0)}
    write_checkpoint(tmp_path, sim, schedules, old_extra, {})
    with h5py.File(tmp_path / "checkpoint.h5", "a") as f:
        for key in ("q", "qdot", "qddot", "force", "moment"):
            f[f"bodies/{key}"] = getattr(sim.bodies, key)
    RunRecord(tmp_path / "run.h5", "name: c", [(g.name, g.size) for g in scene.groups]).close("running", {})

    fresh = Simulation(build_scene(scene.case))
    _restore(tmp_path, fresh, schedules, SeriesRecorder(scene, log), Diagnostics(scene, log, fresh.components)).f.close()
    assert fresh.bodies.q[0, 0] == 0.62
    assert fresh.component("bodies").summary()["fluid_in_bodies"] == tallies["fluid_in_bodies"]
    assert fresh.component("bodies").accel_scale.tolist() == [10.0]
    assert fresh.component("beach").summary()["fluid_in_beach"] == tallies["fluid_in_beach"]
