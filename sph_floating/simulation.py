"""The time loop. Side effects (output, progress, checks) are callbacks on schedules."""

from __future__ import annotations

import math
import signal
import threading
import time

from .build import Scene
from .errors import RunError
from .integrator import SSPRK3, TimeStepControl
from .solver import FluidSystem

# steps between reorderings of the fluid's storage (solver.FluidSystem.reorder_fluid; docs/performance.md)
REORDER_EVERY = 20


class InstabilityError(RunError):
    """A run went unstable; the message names the likely cause and the fix."""


def assemble_components(scene: Scene) -> list:
    """The components the case names, in the order they act (components/base.py): a new
    component is registered here, imported only when its case section is present."""
    components = []
    if scene.bodies:
        from .components.bodies import Bodies

        components.append(Bodies(scene))
    if scene.wavemaker is not None:
        components.append(scene.wavemaker)
    if scene.case.beach is not None:
        from .components.beach import Beach

        components.append(Beach(scene))
    if scene.case.gauges is not None:
        from .components.gauges import Gauges

        components.append(Gauges(scene))
    return components


class Simulation:
    def __init__(self, scene: Scene):
        self.scene = scene
        case = scene.case
        self.components = assemble_components(scene)
        bodies = self.component("bodies")
        self.bodies = bodies.coupling if bodies is not None else None  # BodyCoupling: q, qdot, loads
        # only what moves walls is called in every evaluation of the rates
        self.system = FluidSystem(scene, [c for c in self.components if c.moves])
        self.stepper = SSPRK3(self.system)
        self.dt_control = TimeStepControl(self.system, case.numerics, case.time.dt_max)
        self.t = case.time.start
        self.t_end = case.time.t_end
        self.step = 0
        self.dt = math.nan
        self.min_dt = math.inf
        self.limiter_steps: dict[str, int] = {}
        self.callbacks: list[tuple[object, object]] = []
        self.loop_wall = 0.0

    def component(self, name: str):
        """The component called `name`, None when the case has none."""
        return next((c for c in self.components if c.name == name), None)

    def add_callback(self, schedule, fn) -> None:
        self.callbacks.append((schedule, fn))

    def _choose_dt(self) -> float:
        dt = self.dt_control()
        self.min_dt = min(self.min_dt, dt)
        self.limiter_steps[self.dt_control.limiter] = self.limiter_steps.get(self.dt_control.limiter, 0) + 1
        remaining = min([self.t_end] + [s.next_time() for s, _ in self.callbacks]) - self.t
        if remaining <= dt:
            return remaining  # land exactly on the output time
        if remaining < 2.0 * dt:
            return 0.5 * remaining  # two equal steps rather than one and a sliver
        return dt

    def advance(self) -> None:
        """One step, then the callbacks that are due (the benchmarks step with this too, so they time
        the loop `sphfloat run` runs)."""
        if self.step % REORDER_EVERY == 0:
            # by the step count, so that a resumed run reorders where the first one did (bit-for-bit resume)
            self.system.reorder_fluid()
        self.dt = self.stepper.step(self.t, self._choose_dt)
        if not self.dt > 0.0:
            raise InstabilityError("time step collapsed to zero")
        self.t += self.dt
        self.step += 1
        for schedule, fn in self.callbacks:
            if schedule.due(self):
                fn(self)

    def run(self) -> None:
        """Step to t_end. Ctrl-C is honoured between steps, never inside one, so the state left
        behind is consistent (and can be checkpointed); it then raises KeyboardInterrupt."""
        tol = 1e-12 * max(1.0, abs(self.t_end))
        start = time.perf_counter()
        stop = []
        previous = None
        if threading.current_thread() is threading.main_thread():
            previous = signal.signal(signal.SIGINT, lambda *_: stop.append(True))
        try:
            while self.t < self.t_end - tol:
                if stop:
                    raise KeyboardInterrupt
                self.advance()
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
            self.loop_wall += time.perf_counter() - start
