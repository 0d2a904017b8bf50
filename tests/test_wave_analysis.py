"""The wave-analysis tools recover known synthetic waves; linear theory is right."""

import math

import numpy as np
import pytest

from sph_floating.components.waves import biesel_height_over_stroke, wavenumber
from sph_floating.validation.waves import goda_suzuki, harmonic, wavenumber_from_phases


def test_dispersion_and_biesel_limits():
    g = 9.81
    k = wavenumber(6.0, 0.4, g)
    assert 36.0 == pytest.approx(g * k * math.tanh(k * 0.4), rel=1e-12)
    assert biesel_height_over_stroke(20.0) == pytest.approx(2.0, rel=1e-9)  # deep water: H / S -> 2
    kh = 1e-3
    assert biesel_height_over_stroke(kh) == pytest.approx(kh, rel=1e-3)  # shallow water: H / S = kh


def test_harmonic_fit_phase_and_reflection_recover_synthetic_waves():
    omega, k, a_i, a_r = 6.0, 4.0, 0.02, 0.005
    t = np.arange(0, 20, 0.01)
    xs = np.array([0.5, 0.7, 0.9, 1.1])

    def eta(x, reflected):
        return a_i * np.cos(omega * t - k * x) + (a_r * np.cos(omega * t + k * x + 0.3) if reflected else 0)

    amps = np.array([harmonic(t, eta(x, False), omega, (2, 18)) for x in xs])
    assert np.allclose(np.abs(amps), a_i, rtol=1e-9)
    assert wavenumber_from_phases(xs, amps) == pytest.approx(k, rel=1e-9)
    b1 = harmonic(t, eta(0.5, True), omega, (2, 18))
    b2 = harmonic(t, eta(0.75, True), omega, (2, 18))
    inc, ref, kr = goda_suzuki(b1, b2, k, 0.25)
    assert inc == pytest.approx(a_i, rel=1e-6) and ref == pytest.approx(a_r, rel=1e-6)
    assert kr == pytest.approx(0.25, rel=1e-6)
