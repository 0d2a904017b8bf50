"""Regular-wave analysis of gauge records: height, wavelength and the reflection coefficient."""

from __future__ import annotations

import numpy as np


def harmonic(t: np.ndarray, eta: np.ndarray, omega: float, window: tuple[float, float]) -> complex:
    """Least-squares fit eta = a cos(omega t) + b sin(omega t) + c over the window; returns the
    complex amplitude B = a - i b (eta = Re[B exp(i omega t)]), |B| = H / 2."""
    sel = (t >= window[0]) & (t <= window[1]) & np.isfinite(eta)
    ts, es = t[sel], eta[sel]
    basis = np.column_stack([np.cos(omega * ts), np.sin(omega * ts), np.ones_like(ts)])
    (a, b, _), *_ = np.linalg.lstsq(basis, es, rcond=None)
    return complex(a, -b)


def wavenumber_from_phases(x: np.ndarray, amplitudes: np.ndarray) -> float:
    """A wave travelling in +x has phase -k x: fit k to the unwrapped phases of the gauges
    (neighbouring gauges less than half a wavelength apart)."""
    order = np.argsort(x)
    phase = np.unwrap(np.angle(amplitudes[order]))
    slope = np.polyfit(x[order], phase, 1)[0]
    return float(-slope)


def goda_suzuki(b1: complex, b2: complex, k: float, spacing: float) -> tuple[float, float, float]:
    """Incident and reflected amplitudes from two gauges `spacing` apart (Goda & Suzuki 1976):
    eta = Re[(a_I e^{-ikx} + a_R e^{ikx}) e^{i omega t}]. Returns (|a_I|, |a_R|, K_r)."""
    s = 2j * np.sin(k * spacing)
    a_i = (b1 * np.exp(1j * k * spacing) - b2) / s
    a_r = (b2 - b1 * np.exp(-1j * k * spacing)) / s
    return abs(a_i), abs(a_r), abs(a_r) / abs(a_i)
