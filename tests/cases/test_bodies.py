"""Floating rigid bodies in motion: free flight, buoyancy, wedge entry (prescribed and free fall).

Tolerances: draft within one particle spacing and the settled angle within 3 deg (issue 3);
the constant-speed wedge's force coefficient between von Karman's and Wagner's; the free-fall
wedge against the added-mass model with Zhao & Faltinsen's coefficient (each test says why).
"""

import math

import h5py
import numba
import numpy as np

from sph_floating.case.loading import validate_case
from sph_floating.run import execute
from sph_floating.studies import regression
from sph_floating.studies.constant_speed_wedge import SPEED, constant_speed_case, entry_coefficients
from sph_floating.studies.free_fall_wedge import symmetric_drop
from sph_floating.validation.references import (
    von_karman_force_coefficient,
    wagner_force_coefficient,
)

from ..conftest import ROOT, small_tank


def case(**kw):
    return validate_case(small_tank(**kw))


def body_series(run_dir, name):
    with h5py.File(run_dir / "run.h5") as f:
        return {k: f[f"bodies/{name}/{k}"][:] for k in f[f"bodies/{name}"]}


def test_free_flight_is_ballistic_to_round_off(tmp_path):
    """A body in air (no fluid within reach) follows x0 + u t, z0 + w t - g t^2 / 2, theta0 + omega t.
    SSP-RK3 integrates polynomials of degree <= 3 exactly, so only round-off remains."""
    c = case(tank={"length": 4.0, "height": 3.0},
             fluid={"blocks": [{"x": [0.0, 0.5], "z": [0.0, 0.3]}]},
             bodies={"b": {"shape": {"kind": "box", "width": 0.2, "height": 0.1}, "density": 700.0,
                           "position": [2.5, 2.0], "velocity": [0.7, 1.5], "omega": 3.0, "angle_deg": 10.0}},
             time={"t_end": 0.4, "output_every": 0.2})
    summary = execute(c, tmp_path / "run", quiet=True, progress=False)
    assert summary["status"] == "completed"
    s = body_series(tmp_path / "run", "b")
    t = s["time"]
    g = 9.81
    assert np.allclose(s["position"][:, 0], 2.5 + 0.7 * t, rtol=0, atol=1e-12)
    assert np.allclose(s["position"][:, 1], 2.0 + 1.5 * t - 0.5 * g * t**2, rtol=0, atol=1e-12)
    assert np.allclose(s["angle"], math.radians(10.0) + 3.0 * t, rtol=0, atol=1e-12)
    assert np.allclose(s["acceleration"][:, 1], -g, atol=1e-12) and np.all(s["force"] == 0.0)


def test_flat_box_settles_to_archimedes_draft(tmp_path):
    """Box 0.4 x 0.2 m, density 500, released with its bottom on the surface; in a closed tank the
    level rises by the displaced area over the tank length: z_cg = h0 + A_sub / L - d + H / 2."""
    dx = 0.02
    c = case(bodies={"box": {"shape": {"kind": "box", "width": 0.4, "height": 0.2}, "density": 500.0,
                             "position": [1.0, 0.4]}},
             time={"t_end": 5.0, "output_every": 1.0})
    execute(c, tmp_path / "run", quiet=True, progress=False)
    s = body_series(tmp_path / "run", "box")
    draft = 500.0 * 0.4 * 0.2 / (1000.0 * 0.4)
    expected = 0.3 + 0.4 * draft / 2.0 - draft + 0.1
    late = s["time"] > 3.0
    assert abs(s["position"][late, 1].mean() - expected) < dx
    assert np.abs(s["angle"]).max() < math.radians(3.0)


def test_square_box_turns_to_45_degrees(tmp_path):
    """The seed's box: a square of density ratio 0.5 is stable with a diagonal vertical (45 deg)."""
    c = case(tank={"length": 2.0, "height": 0.8},
             fluid={"sound_speed": 15.0, "blocks": [{"x": [0.0, 2.0], "z": [0.0, 0.4]}]},
             bodies={"box": {"shape": {"kind": "box", "width": 0.3, "height": 0.3}, "density": 500.0,
                             "position": [1.0, 0.4], "angle_deg": 30.0}},
             time={"t_end": 10.0, "output_every": 2.0})
    execute(c, tmp_path / "run", quiet=True, progress=False)
    s = body_series(tmp_path / "run", "box")
    late = s["time"] > 6.0
    assert abs(math.degrees(s["angle"][late].mean()) - 45.0) < 3.0


def test_constant_speed_wedge_force_between_von_karman_and_wagner(tmp_path):
    """Deadrise 30 deg, V = 1 m/s, no gravity (the similarity regime). Least-squares fit of
    F = C rho V^3 t over the window where the Wagner half-width c = (pi / 2) V t / tan(beta)
    spans 10 particles to the end, between von Karman's C (no pile-up) and Wagner's (flat plate).
    Not against Zhao & Faltinsen's 14.1 to a few per cent: in this tank the force rings
    acoustically (a 40 ms round trip at c0 = 30 m/s) and starts up to (2h - dx) / V = 8 ms early,
    so the same run's C moves by 25-40 % with the fit window (docs/schemes.md, "Constant-speed
    wedge"); the free-fall test below holds the loads to the similarity solution instead.
    Measured 12.54 on the default (wendland_hydrostatic, walls damping the normal approach since
    2026-12-22; 13.17 before, 11.54 with body_tension allowed), 12.62
    on doring_delta, 13.89 on doring: the smallest margin to von Karman's is 22 %."""
    c = constant_speed_case(0.005, t_end=0.045, c0=30.0, tank_scale=1.0)
    execute(c, tmp_path / "run", quiet=True, progress=False)
    s = body_series(tmp_path / "run", "wedge")
    coef = entry_coefficients(s["time"], s["force"][:, 1], 0.005)["C"]
    assert von_karman_force_coefficient(30) < coef < wagner_force_coefficient(30)
    assert np.allclose(s["velocity"], [0.0, -SPEED]) and np.all(s["acceleration"] == 0.0)


def test_body_free_run_is_unchanged_to_round_off():
    """A case without bodies gives the stored reference (scripts/make_reference.py) to round-off.
    Not bit for bit: another CPU's floating point (fused multiply-add, vector width) changes the
    last bits; measured here against the reference made elsewhere: |dx| 2e-15 m, |dv| 3e-13 m/s,
    |drho| 4e-12 kg/m3 after 219 steps. Any change to the numerics moves them by orders more."""
    threads = numba.get_num_threads()
    try:
        got = regression.run_reference(ROOT / "cases" / "dam_break.yaml")
    finally:
        numba.set_num_threads(threads)
    ref = np.load(ROOT / "tests" / "data" / "dam_break_reference.npz")
    assert int(ref["steps"]) == int(got["steps"])
    for key, atol in (("x", 1e-10), ("v", 1e-9), ("rho", 1e-7)):
        assert np.allclose(ref[key], got[key], rtol=0.0, atol=atol), (key, np.abs(ref[key] - got[key]).max())


def test_free_fall_wedge_against_the_added_mass_model_coarse(tmp_path):
    """The symmetric free-fall wedge (sph_floating/studies/free_fall_wedge.py) at dx = 5 mm, a guard: the 3 ms peak
    within 0.8-1.25 x the model's, the speed's RMS difference over 38 ms within 10 % of the speed
    the model loses (measured 1.2 %, peak 1.06x, on the default, wendland_hydrostatic, at its
    automatic c0 of 223 m/s, 10 x Wagner's jet, with walls damping the normal approach; 1.1 %, 1.17x
    before them; 1.4 %, 1.11x at the 94 m/s of 10 x the spreading
    speed; 3.2 %, 1.22x with body_tension allowed; 2.3 %, 1.17x on doring_delta;
    8.5 % on the paper's doring at c0 = 34.6 m/s, before the entry's c0). The validation
    is the slow test at 2.5 mm (tests/validation/test_free_fall_wedge.py)."""
    r = symmetric_drop(tmp_path / "run", 0.005)
    assert 0.8 <= r["peak_ratio"] <= 1.25, r["peak_ratio"]
    assert r["speed_rms"] <= 0.10, r["speed_rms"]
