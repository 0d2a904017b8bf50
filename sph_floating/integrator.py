"""Third-order strong-stability-preserving Runge-Kutta (Shu & Osher 1988) and time-step control.

Works on any system with `state` and `rates` (lists of arrays, rates[k] = d state[k] / dt,
filled by `evaluate(t, within_step)`, within_step true for the stages after a step's first) and a
`fresh` flag that says the rates belong to the current state.
"""

from __future__ import annotations

import math

import numpy as np

from .kernels.fluid import rk_stage, rk_stage_serial

PARALLEL_MIN = 20_000  # elements below which a serial loop beats a parallel launch


class SSPRK3:
    def __init__(self, system):
        self.system = system
        self.saved = [np.empty_like(a) for a in system.state]

    def step(self, t: float, choose_dt) -> float:
        sys = self.system
        if not sys.fresh:
            sys.evaluate(t)  # L(u_n), reused from the end of the previous step's output if fresh
        dt = choose_dt()
        for keep, y in zip(self.saved, sys.state):
            keep[...] = y
        self._stage(0.0, 1.0, dt)          # u1 = u_n + dt L(u_n)
        sys.evaluate(t + dt, within_step=True)
        self._stage(0.75, 0.25, dt)        # u2 = 3/4 u_n + 1/4 (u1 + dt L(u1))
        sys.evaluate(t + 0.5 * dt, within_step=True)
        self._stage(1.0 / 3.0, 2.0 / 3.0, dt)  # u_n+1 = 1/3 u_n + 2/3 (u2 + dt L(u2))
        sys.fresh = False
        return dt

    def _stage(self, a: float, b: float, dt: float) -> None:
        # positions are updated before velocities: each rate must still be the stage's input
        for y0, y, dydt in zip(self.saved, self.system.state, self.system.rates):
            stage = rk_stage if y.size >= PARALLEL_MIN else rk_stage_serial
            stage(y.reshape(-1), y0.reshape(-1), dydt.reshape(-1), a, b, dt)


class TimeStepControl:
    """dt = min(cfl h / (c0 + |v|max), force_cfl sqrt(h / |a|max), h / (alpha c0), dt_max);
    records which limit binds."""

    def __init__(self, system, numerics, dt_max: float | None):
        self.system = system
        s = system.scene
        self.h, self.c0 = s.h, s.c0
        self.cfl, self.force_cfl = numerics.cfl, numerics.force_cfl
        alpha = numerics.viscosity_alpha
        self.dt_viscous = self.h / (alpha * self.c0) if alpha > 0 else math.inf
        self.dt_max = dt_max or math.inf
        self.limiter = "cfl"
        self.last = math.nan

    def limits(self) -> dict[str, float]:
        vmax = self.system.max_speed()
        amax = self.system.max_fluid_acceleration()
        return {
            "cfl": self.cfl * self.h / (self.c0 + vmax),
            "force": self.force_cfl * math.sqrt(self.h / amax) if amax > 0 else math.inf,
            "viscous": self.dt_viscous,
            "dt_max": self.dt_max,
        }

    def __call__(self) -> float:
        lim = self.limits()
        self.limiter = min(lim, key=lim.get)
        self.last = lim[self.limiter]
        return self.last
