"""The SSP-RK3 stepper is third order on an ODE with a known solution."""

import math

import numpy as np

from sph_floating.integrator import SSPRK3


class Oscillator:
    """y'' = -y with y(0) = 1, y'(0) = 0: y = cos t. Rates filled by evaluate(t), like the solver."""

    def __init__(self):
        self.y = np.array([1.0])
        self.u = np.array([0.0])
        self.a = np.zeros(1)
        self.forcing = np.zeros(1)
        self.state = [self.y, self.u]
        self.rates = [self.u, self.a]
        self.fresh = False

    def evaluate(self, t, within_step=False):
        self.a[:] = -self.y
        self.fresh = True


def _error(dt, t_end=2.0):
    sys = Oscillator()
    rk = SSPRK3(sys)
    t = 0.0
    for _ in range(int(round(t_end / dt))):
        t += rk.step(t, lambda: dt)
    return abs(sys.y[0] - math.cos(t_end))


def test_ssprk3_is_third_order():
    errors = [_error(dt) for dt in (0.1, 0.05, 0.025)]
    orders = [math.log2(errors[k] / errors[k + 1]) for k in range(2)]
    assert all(2.8 < o < 3.2 for o in orders), orders
