"""Cubic-spline kernel (Monaghan 1992), 2D, support 2h.

W(q) = sigma / h^2 * { 1 - 3/2 q^2 + 3/4 q^3   0 <= q < 1
                     { 1/4 (2 - q)^3           1 <= q < 2,   q = r / h, sigma = 10 / (7 pi)
(the paper's C (2/3 - q^2 + q^3/2) with C = 15 / (7 pi h^2)), so that the integral of W is 1.
"""

import math

from numba import njit

SIGMA_2D = 10.0 / (7.0 * math.pi)


@njit(inline="always", cache=True)
def kernel_w(r, h):
    q = r / h
    if q < 1.0:
        return SIGMA_2D / (h * h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
    if q < 2.0:
        t = 2.0 - q
        return SIGMA_2D / (h * h) * 0.25 * t * t * t
    return 0.0


@njit(inline="always", cache=True)
def kernel_dwdr(r, h):
    """dW/dr (<= 0); the gradient is dW/dr * r_vec / r."""
    q = r / h
    if q < 1.0:
        return SIGMA_2D / (h * h * h) * (-3.0 * q + 2.25 * q * q)
    if q < 2.0:
        t = 2.0 - q
        return -SIGMA_2D / (h * h * h) * 0.75 * t * t
    return 0.0
