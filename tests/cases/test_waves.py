"""Gauges on still water, regular waves at coarse resolution, the box in waves."""

import json
import math

import h5py
import numpy as np
import pytest

from sph_floating.case.loading import load_case, validate_case
from sph_floating.components.waves import wave_target
from sph_floating.run import execute
from sph_floating.validation.waves import harmonic, run_wave_report

from ..conftest import CASES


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


def _regular_wave_run(tmp_path, overrides=()):
    c = load_case(CASES / "regular_waves.yaml", list(overrides))
    summary = execute(c, tmp_path / "run", quiet=True, progress=False)
    assert summary["status"] == "completed"
    return tmp_path / "run"


def test_regular_waves_coarse_guard(tmp_path):
    """cases/regular_waves.yaml at dx = 0.02 (H/dx = 2) to t = 5 s (about a minute on 2 cores).

    A guard, not the validation (that is the slow test): at this resolution the measured errors
    are H -1.9 % to -0.0 % at g1-g4 and L +3.2 % on the default (wendland_hydrostatic; +0.5 % to
    +4.6 % and +1.9 % on wendland_delta, for which the bounds were set at twice those: docs/validation.md,
    "Regular waves against Biésel"); they catch a broken paddle, transfer function or gauge, not the cubic spline's over-damping
    (-3 % to -8 % here with the renormalised delta-SPH), and the first harmonic at the paddle's
    frequency must carry nearly all the signal."""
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
    # when it leaves its unstable upright start depends on what kicks it (pressure noise), so the
    # first swing is found, not timed: from the first crossing of 45 deg to the next
    over = int(np.argmax(angle > 45.0))
    back = over + int(np.argmax(angle[over:] < 45.0))
    first_swing = angle[over:back].max() - 45.0
    assert np.abs(angle[before] - 45.0).max() < 0.5 * first_swing
