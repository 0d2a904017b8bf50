"""The fluid's own health, on schedules (never inside the kernels): its series of global values
with the Mach check, and the checks of non-finite values, escape, density, time step and
energy; then the checks the components hand over (components/base.py).

Fatal conditions raise InstabilityError with the likely cause and the fix, after marking the
offending particles (`flagged`) for the diagnostic snapshot. Warnings are logged once each and
listed in summary.json.
"""

from __future__ import annotations

import math

import numpy as np

from .kernels.fluid import count_nonfinite
from .schedules import IterationInterval
from .simulation import InstabilityError

MACH_LIMIT = 0.1
DENSITY_WARN, DENSITY_FATAL = 0.03, 0.2
DT_COLLAPSE = 1e-3  # fatal when dt falls below this fraction of the first step's dt
ENERGY_GROWTH = 0.05  # warn: of max(kinetic energy, fluid weight x dx)
ENERGY_FATAL = 0.5  # stop: of the initial potential energy above the tank bottom


class SeriesRecorder:
    """Global diagnostics every `time.series_every` steps: /series in run.h5."""

    name = "series"
    NAMES = ("time", "step", "dt", "kinetic_energy", "max_speed", "max_mach", "max_density_deviation")

    def __init__(self, scene, log):
        self.schedule = IterationInterval(scene.case.time.series_every)
        self.rows: list[tuple] = []
        self.log = log
        self.max_mach = 0.0
        self.max_density_deviation = 0.0
        self.mach_warned = False

    def __call__(self, sim) -> None:
        sys = sim.system
        sys.ensure_fresh(sim.t)
        vmax = float(np.sqrt((sys.v[: sys.nf] ** 2).sum(1).max()))
        mach = vmax / sim.scene.c0
        dev = sys.max_density_deviation()
        self.max_mach = max(self.max_mach, mach)
        self.max_density_deviation = max(self.max_density_deviation, dev)
        if mach > MACH_LIMIT and not self.mach_warned:
            self.mach_warned = True
            self.log.warning(f"t = {sim.t:.4g} s: Mach number {mach:.3f} exceeds {MACH_LIMIT}; "
                             f"raise fluid.sound_speed (now {sim.scene.c0:.3g} m/s) for a weakly-compressible flow")
        self.rows.append((sim.t, sim.step, sim.dt, sys.kinetic_energy(), vmax, mach, dev))

    def state(self) -> dict:
        return {"max_mach": self.max_mach, "max_density_deviation": self.max_density_deviation,
                "mach_warned": self.mach_warned}

    def restore(self, state: dict) -> None:
        self.max_mach, self.max_density_deviation = state["max_mach"], state["max_density_deviation"]
        self.mach_warned = state["mach_warned"]

    def flush(self, record) -> None:
        if self.rows:
            cols = np.array(self.rows, float)
            record.append_series("series", {k: cols[:, i] for i, k in enumerate(self.NAMES)})
            self.rows = []

    def write_csv(self, run_dir, record) -> None:
        pass  # the series stays in run.h5 only


class Diagnostics:
    """The health checks, every few steps: the fluid's, then each component's."""

    def __init__(self, scene, log, components=()):
        self.scene = scene
        self.log = log
        self.lower = np.array(scene.grid_lower)
        self.upper = np.array(scene.grid_upper)
        self.warned: dict[str, str] = {}
        self.flagged = np.zeros(scene.n_fluid, bool)  # in the build's particle order
        self.fluid_id = np.arange(scene.n_fluid)  # the solver's, from the first check on (flag)
        self.dt_first = None
        self.checks = [check for c in components for check in c.checks()]
        # energy may only grow where something drives the flow; the energy of the others counts
        self.closed = not any(c.drives_flow for c in components)
        self.components = list(components)
        self.energy0 = None
        self.energy_scale = 0.0
        self.potential0 = 1.0
        self.energy_drift = None  # (E - E0) / (initial potential energy above the bottom), closed tanks

    def state(self) -> dict:
        return {"warned": self.warned, "dt_first": self.dt_first, "energy0": self.energy0,
                "energy_scale": self.energy_scale, "potential0": self.potential0}

    def restore(self, state: dict) -> None:
        self.warned, self.dt_first = dict(state["warned"]), state["dt_first"]
        self.energy0, self.energy_scale = state["energy0"], state["energy_scale"]
        self.potential0 = state["potential0"]

    def warn(self, key: str, message: str) -> None:
        if key not in self.warned:
            self.warned[key] = message
            self.log.warning(message)

    @property
    def warnings(self) -> list[str]:
        return list(self.warned.values())

    def flag(self, mask: np.ndarray) -> None:
        """Mark fluid particles (mask over the solver's current slots)."""
        self.flagged[self.fluid_id[mask]] = True

    def fail(self, message: str, flagged: np.ndarray | None = None) -> None:
        if flagged is not None:
            self.flagged = np.zeros_like(self.flagged)
            self.flag(flagged)
        raise InstabilityError(message)

    def __call__(self, sim) -> None:
        sys = sim.system
        self.fluid_id = sys.fluid_id
        nf = sys.nf
        at = f"at t = {sim.t:.6g} s (step {sim.step})"
        if count_nonfinite(sys.rho[:nf]) + count_nonfinite(sys.v[:nf].reshape(-1)):
            bad = ~np.isfinite(sys.rho[:nf]) | ~np.isfinite(sys.v[:nf]).all(1)
            self.fail(f"non-finite density or velocity in {bad.sum()} fluid particles {at}. Likely cause: "
                      "the time step is too large for the forces or c0 too low; lower numerics.cfl, "
                      "raise fluid.sound_speed or refine numerics.dx", bad)
        x = sys.x[:nf]
        out = (x < self.lower).any(1) | (x > self.upper).any(1)
        if out.any():
            self.fail(f"{out.sum()} fluid particles left the domain {at}. Likely cause: particles crossed a "
                      "wall or were thrown out by a pressure blow-up; refine numerics.dx, lower numerics.cfl, "
                      "or raise tank.height if the splash is real", out)
        dev = sys.max_density_deviation()
        if dev > DENSITY_FATAL:
            # one particle squeezed in a slam is noise; a crowd of them is a compressible flow
            far = np.abs(sys.rho[:nf] / self.scene.rho0 - 1) > DENSITY_FATAL
            if far.sum() > max(10, 1e-3 * nf):
                self.fail(f"density deviates more than {DENSITY_FATAL:.0%} from rho0 in {far.sum()} fluid particles "
                          f"{at}: the flow is no longer weakly compressible; raise fluid.sound_speed", far)
        if dev > DENSITY_WARN:
            self.warn("density", f"density deviation {dev:.1%} exceeds {DENSITY_WARN:.0%} {at}; raise fluid.sound_speed")
        dt = sim.dt_control.last
        if self.dt_first is None:
            self.dt_first = dt
        elif dt < DT_COLLAPSE * self.dt_first:
            self.fail(f"time step collapsed to {dt:.3g} s ({dt / self.dt_first:.1e} of the first, set by the "
                      f"{sim.dt_control.limiter} limit) {at}. Likely cause: particles are crushed against a wall "
                      "or body (a body overlapping the water at release, an under-resolved impact); refine "
                      "numerics.dx or release the body clear of the water")
        for check in self.checks:
            check(sim, self, at)
        if self.closed:
            self._energy(sim, at)

    def _energy_cause(self) -> str:
        """The likely cause of growing energy and its fix, for the scheme in use."""
        if self.scene.case.numerics.delta is None:
            return ("pressure noise growing without density diffusion (a stiff fluid, a fine resolution); "
                    "name numerics.density_diffusion: 0.1 or lower fluid.sound_speed")
        return "a stiff fluid or too long a time step; lower fluid.sound_speed or numerics.cfl"

    def _energy(self, sim, at: str) -> None:
        sys = sim.system
        nf = sys.nf
        g = self.scene.gravity
        e = sys.kinetic_energy() + g * sys.potential_height()
        for component in self.components:
            for term in component.energy_terms(g):
                e += term
        if self.energy0 is None:
            self.energy0 = e
            self.energy_scale = max(float(sys.m[:nf].sum()) * g * self.scene.dx, 1e-30)
            self.potential0 = max(g * sys.potential_height(), 1e-30)
        self.energy_drift = (e - self.energy0) / self.potential0
        self.energy_scale = max(self.energy_scale, sys.kinetic_energy())
        if self.energy_drift > ENERGY_FATAL:
            self.fail(f"mechanical energy grew by {self.energy_drift:.0%} of the initial potential energy in a closed, "
                      f"unforced tank {at}. Likely cause: {self._energy_cause()}")
        if e - self.energy0 > ENERGY_GROWTH * self.energy_scale and math.isfinite(e):
            self.warn("energy", f"mechanical energy grew by {e - self.energy0:.3g} J/m in a closed, unforced tank "
                      f"{at}: a sign of instability ({self._energy_cause()})")
