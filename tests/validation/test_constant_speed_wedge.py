"""The constant-speed wedge's force coefficient against Zhao & Faltinsen's similarity solution (slow)."""

import pytest

from sph_floating.studies.constant_speed_wedge import constant_speed_entry


@pytest.mark.slow
def test_constant_speed_wedge_force_coefficient_within_five_percent():
    """sph_floating/studies/constant_speed_wedge.py at dx = 5 mm in the 3 m x 1.8 m tank, on the
    default scheme and its automatic c0 (about 3 minutes on 2 cores): C of F = C rho V^3 t within
    issue 12's 5 % of 14.1, fitted to the impulse I = C rho V^3 t^2 / 2 where the Wagner
    half-width spans 10-40 dx (to the chine). The impulse, as the free-fall wedge's speed, is the
    load integrated once; the fit of the force itself moves by 3 points when the keel starts
    0.016 dx lower (13.44 and 13.82), so it is printed by scripts/wedge_constant_speed.py but not
    held here. Measured on the default with wall_dissipation: mirrored (2026-12-22): impulse fit
    13.90 (-1.4 %), force fit 13.44 (-4.7 %); before the walls damped the approach (keel 0.016 dx
    lower): 13.88 / 13.32. In the CI test's 1 m tank the walls confine the flow: 14.79 / 14.88."""
    r = constant_speed_entry(0.005)
    assert abs(r["error_impulse"]) <= 0.05, r
