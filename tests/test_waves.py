"""Wavemaker, gauges and regular waves against linear theory."""

import math

import h5py
import numpy as np
import pytest

from sph_floating.case.loading import load_case, validate_case
from sph_floating.components.waves import Piston, wave_target
from sph_floating.run import execute
from sph_floating.validation.waves import harmonic, wavenumber_from_phases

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


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured at dx = 0.01 (H/dx = 4): H is 10 % to 23 % below Biesel from g1 to "
                   "g4, L within 2.5-3 %: the waves decay along the tank (artificial viscosity alpha h c0 / 8 is ~800 x "
                   "water's at this resolution); open in issue 4")
def test_regular_waves_against_biesel(tmp_path):
    """cases/regular_waves.yaml (about 5 minutes on 2 cores): first-harmonic height at g1-g4 within
    5 % of Biesel and wavelength within 3 % of linear dispersion, over 3.0-5.8 s (after the ramp
    and the group front, before the beach's reflection returns)."""
    c = load_case(CASES / "regular_waves.yaml")
    execute(c, tmp_path / "run", quiet=True, progress=False)
    target = wave_target(c.wavemaker, 0.3, 9.81)
    xs, amps = [], []
    with h5py.File(tmp_path / "run" / "run.h5") as f:
        for name in ("g1", "g2", "g3", "g4"):
            amps.append(harmonic(f[f"gauges/{name}/time"][:], f[f"gauges/{name}/eta"][:], target.omega, (3.0, 5.8)))
            xs.append(c.gauges.probes[name].x)
    heights = 2 * np.abs(amps)
    assert np.all(np.abs(heights / target.height - 1) < 0.05), heights
    k = wavenumber_from_phases(np.array(xs), np.array(amps))
    assert abs(target.k / k - 1) < 0.03
