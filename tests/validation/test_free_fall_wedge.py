"""The symmetric free-fall wedge at the resolution where it follows the added-mass model (slow)."""

import pytest

from sph_floating.studies.free_fall_wedge import WINDOW, symmetric_drop
from sph_floating.validation.references import ZHAO_FALTINSEN_30DEG


@pytest.mark.slow
def test_free_fall_wedge_follows_the_added_mass_model(tmp_path):
    """sph_floating/studies/free_fall_wedge.py at dx = 2.5 mm (about 12 minutes on 2 cores). The load may start up to
    tau = (2h - dx) / V early (1.4 ms here at h = 1.5 dx), which shifts the speed by about tau times
    the mean deceleration, so the speed's RMS difference over the 38 ms window is held to
    tau / 38 ms (3.8 %) of the speed the model loses, and the speed lost in 20 ms to the model's at 20 ms
    - dx / (2V) (if the fluid acts as if its surface were at its top row, half a spacing below the
    nominal one, the entry comes that much later) to 20 ms + tau.
    The 3 ms peak within 0.8-1.25 x the model's. Measured on the default, wendland_hydrostatic
    (automatic c0 223 m/s, 10 x Wagner's jet; body_tension clipped; wall_dissipation mirrored,
    2026-12-22): 1.0 %, 0.633 m/s, peak 1.03x, C 14.29 (before the walls' dissipation: 1.0 %,
    0.626 m/s, 1.04x; at the 94 m/s of 10 x the spreading speed: 1.5 %, 0.640 m/s, peak 1.08x; with the load's
    suction, body_tension allowed: 1.3 %, 0.623 m/s, 1.10x); on doring_delta 1.1 %, 0.626 m/s, 1.07x; on
    the paper's doring (at c0 = 34.6 m/s, before the entry's c0): 2.3 %, 0.648 m/s, 1.13x. The
    coefficient whose model best fits the speed (the force coefficient through the speed:
    docs/schemes.md) within issue 12's 5 % of Zhao & Faltinsen's 14.1: measured 14.29 (14.51 at
    94 m/s; allowed 14.03, doring_delta 14.14, doring 14.40)."""
    dx = 0.0025
    r = symmetric_drop(tmp_path / "run", dx)
    assert 0.8 <= r["peak_ratio"] <= 1.25, r["peak_ratio"]
    assert r["speed_rms"] <= r["tau"] / WINDOW, (r["speed_rms"], r["tau"] / WINDOW)
    low, high = r["lost_model"](0.02 - 0.5 * dx / r["v_entry"]), r["lost_model"](0.02 + r["tau"])
    assert low <= r["lost_20ms"] <= high, (r["lost_20ms"], low, high)
    assert abs(r["fitted_coefficient"] / ZHAO_FALTINSEN_30DEG - 1) <= 0.05, r["fitted_coefficient"]
