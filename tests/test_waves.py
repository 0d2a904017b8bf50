"""Wavemaker, gauges and regular waves against linear theory."""

import json
import math

import h5py
import numpy as np
import pytest

from sph_floating.case.loading import load_case, validate_case
from sph_floating.components.waves import Piston, wave_target
from sph_floating.run import execute
from sph_floating.validation.waves import harmonic, run_wave_report

from .conftest import CASES


def test_paddle_motion_is_the_ramped_sine_and_its_derivatives():
    c = load_case(CASES / "regular_waves.yaml")
    target = wave_target(c.wavemaker, 0.3, 9.81)
    piston = Piston(c.wavemaker, target, 0, 0, np.zeros((0, 2)))
    assert piston.motion(-1.0) == (0.0, 0.0, 0.0)
    t = np.linspace(0.01, 3.0, 400)
    x = np.array([piston.motion(s)[0] for s in t])
    v = np.array([piston.motion(s)[1] for s in t])
    a = np.array([piston.motion(s)[2] for s in t])
    # central differences (interior points); the ramp's end is a kink of the acceleration
    inner = slice(1, -1)
    smooth = np.abs(t - target.period)[inner] > 2 * (t[1] - t[0])
    assert np.allclose(np.gradient(x, t)[inner], v[inner], atol=2e-3 * target.amplitude * target.omega)
    assert np.allclose(np.gradient(v, t)[inner][smooth], a[inner][smooth], atol=2e-3 * target.amplitude * target.omega**2)
    late = t > target.period  # after the one-period ramp: A sin(omega t)
    assert np.allclose(x[late], target.amplitude * np.sin(target.omega * t[late]), atol=1e-12)


def test_gauges_read_still_water_level_and_hydrostatic_pressure(tmp_path):
    data = {"name": "g", "tank": {"length": 1.0, "height": 0.5},
            "fluid": {"blocks": [{"x": [0.0, 1.0], "z": [0.0, 0.3]}]}, "numerics": {"dx": 0.01},
            "time": {"t_end": 0.02, "output_every": 0.01}, "output": {"vtu": False},
            "gauges": {"every": 0.005, "probes": {"e": {"x": 0.5}, "p": {"kind": "pressure", "x": 0.5, "z": 0.1}}}}
    execute(validate_case(data), tmp_path / "run", quiet=True, progress=False)
    with h5py.File(tmp_path / "run" / "run.h5") as f:
        eta = f["gauges/e/eta"][:]
        p = f["gauges/p/p"][:]
    assert np.abs(eta).max() < 0.25 * 0.01  # a quarter spacing: the sampling step
    assert p == pytest.approx(1000 * 9.81 * 0.2, rel=0.03)
    assert (tmp_path / "run" / "gauges.csv").read_text().startswith("time [s],e [m],p [Pa]")


def test_fluid_inside_the_beach_is_found_at_its_depth():
    """A fluid particle moved 0.4 dx below the beach's slope is found inside, at that depth below
    the sloping surface, and flagged; the build leaves the beach clear of fluid."""
    import logging

    from sph_floating.build import build_scene
    from sph_floating.diagnostics import Diagnostics
    from sph_floating.simulation import Simulation

    data = {"name": "b", "tank": {"length": 1.0, "height": 0.5},
            "fluid": {"blocks": [{"x": [0.0, 1.0], "z": [0.0, 0.2]}]}, "numerics": {"dx": 0.02},
            "beach": {"x_start": 0.5, "slope": 0.25}, "time": {"t_end": 0.02, "output_every": 0.01}}
    scene = build_scene(validate_case(data))
    sim = Simulation(scene)
    diagnostics = Diagnostics(scene, logging.getLogger("test"))
    diagnostics._fluid_in_beach(sim, "at t = 0")
    assert diagnostics.fluid_in_beach == {"checks_with_fluid_inside": 0, "max_depth_over_dx": 0.0}
    normal = np.array([-0.25, 1.0]) / math.hypot(0.25, 1.0)  # out of the slope z = 0.25 (x - 0.5)
    sim.system.x[0] = np.array([0.8, 0.075]) - 0.4 * scene.dx * normal
    diagnostics._fluid_in_beach(sim, "at t = 0")
    assert diagnostics.fluid_in_beach["checks_with_fluid_inside"] == 1
    assert diagnostics.fluid_in_beach["max_depth_over_dx"] == pytest.approx(0.4, abs=1e-9)
    assert diagnostics.flagged[0] and "0.40 dx below its surface" in diagnostics.warnings[0]


def _regular_wave_run(tmp_path, overrides=()):
    c = load_case(CASES / "regular_waves.yaml", list(overrides))
    summary = execute(c, tmp_path / "run", quiet=True, progress=False)
    assert summary["status"] == "completed"
    return tmp_path / "run"


def test_regular_waves_coarse_guard(tmp_path):
    """cases/regular_waves.yaml at dx = 0.02 (H/dx = 2) to t = 5 s (about a minute on 2 cores).

    A guard, not the validation (that is the slow test below): at this resolution the measured
    errors are H +0.5 % to +4.6 % at g1-g4 and L +1.9 % (README, "Waves"); bounds of twice that
    catch a broken paddle, transfer function, gauge or kernel (the cubic spline's over-damping,
    -3 % to -8 % here, stays inside them), and the first harmonic at the paddle's frequency must
    carry nearly all the signal."""
    run = _regular_wave_run(tmp_path, ["numerics.dx=0.02", "time.t_end=5.0"])
    report, target, _ = run_wave_report(run, (3.0, 5.0))
    assert np.all(np.abs(report["height_error"]) < 0.1), report["height_error"]
    assert abs(report["wavelength_error"]) < 0.05, report["wavelength_error"]
    summary = json.loads((run / "summary.json").read_text())
    assert "fluid_in_beach" in summary  # the beach is checked (the waves break on it after 6 s)
    with h5py.File(run / "run.h5") as f:
        t, eta = f["gauges/g1/time"][:], f["gauges/g1/eta"][:]
    window = (t >= 3.0) & (t <= 5.0)
    first = abs(harmonic(t, eta, target.omega, (3.0, 5.0)))
    residual = eta[window] - eta[window].mean()
    assert 0.5 * first**2 > 0.9 * np.mean(residual**2)  # a regular wave at the paddle's period


@pytest.mark.slow
def test_regular_waves_against_linear_theory(tmp_path):
    """cases/regular_waves.yaml at its default resolution (dx = 0.01, to t = 9 s, about 11 minutes
    on 2 cores): first-harmonic height at g1-g4 within 5 % of Biesel's and of linear theory for
    the paddle's own ramped motion (the two agree where the start-up transient has passed; at g4
    the transient still adds 3 % over 3-5 s), wavelength within 3 % of linear dispersion over
    3-5 s (whole periods of incident waves, before the beach's reflection), and the run reaches
    its end with the waves breaking on the beach. Measured (README, "Waves"): H -1.7 % to +1.6 %,
    L +1.6 %."""
    run = _regular_wave_run(tmp_path)
    report, _, _ = run_wave_report(run, (3.0, 5.0), (7.0, 9.0))
    assert np.all(np.abs(report["height_error"]) < 0.05), report["height_error"]
    assert np.all(np.abs(report["height_error_linear"]) < 0.05), report["height_error_linear"]
    assert abs(report["wavelength_error"]) < 0.03, report["wavelength_error"]


def test_box_in_waves_turns_to_45_degrees_then_rides_the_waves(tmp_path):
    """cases/box_in_waves.yaml at dx = 0.03 (10 particles across the box; the paddle moved right
    to make room for its layers), about a minute on 2 cores. A square of half the water's density
    is stable with a diagonal vertical (45 deg from its launch attitude): the mean attitude over the
    roll period before the wave front reaches the box lies within 3 deg of 45 deg and the roll has
    decayed to less than half its first swing; under the waves the run goes on without
    instability."""
    c = load_case(CASES / "box_in_waves.yaml", ["numerics.dx=0.03", "wavemaker.x=0.15",
                                                  "fluid.blocks.0.x=[0.15, 7.0]", "time.t_end=7.5"])
    summary = execute(c, tmp_path / "run", quiet=True, progress=False)
    assert summary["status"] == "completed"
    target = wave_target(c.wavemaker, 0.5, 9.81)
    box = c.bodies["box"]
    # the linear front leaves the paddle at the middle of the ramp, reaches the box's corner
    t_front = c.wavemaker.t_delay + 0.5 * target.period + (box.position[0] - 0.15 * math.sqrt(2) - 0.15) / target.group_speed
    with h5py.File(tmp_path / "run" / "run.h5") as f:
        t, angle = f["bodies/box/time"][:], np.degrees(f["bodies/box/angle"][:])
    before = (t > t_front - 1.1) & (t <= t_front)  # one roll period (1.1 s)
    assert abs(angle[before].mean() - 45.0) < 3.0, angle[before].mean()
    first_swing = angle[t < 2.0].max() - 45.0
    assert np.abs(angle[before] - 45.0).max() < 0.5 * first_swing
