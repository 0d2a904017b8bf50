"""What a component (bodies, piston, beach, gauges) hands the run; no-op defaults.

A component exists only when the case names it (simulation.assemble_components registers
them). The run assembles the parts of all components into lists and never asks which exist:

    place(t, system), after_fluid(t, system)   every evaluation of the rates, if `moves`
    state, rates                               arrays the RK stages integrate with the fluid
    checks()                                   health checks on the diagnostics schedule
    recorders()                                series sampled into run.h5 (and a CSV at the end)
    state_for_checkpoint(), restore(state)     what a resume needs beyond the particles
    summary()                                  its entries in summary.json
    drives_flow, energy_terms(g)               for the closed-tank energy check
"""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Health(Protocol):
    """What a check reports to (diagnostics.Diagnostics)."""

    def warn(self, key: str, message: str) -> None: ...  # logged once per key

    def flag(self, mask: np.ndarray) -> None: ...  # fluid particles marked in the diagnostic snapshot

    def fail(self, message: str, flagged: np.ndarray | None = None) -> None: ...  # raises InstabilityError


class Check(Protocol):
    def __call__(self, sim, health: Health, at: str) -> None: ...  # at: "at t = ... s (step ...)"


class Recorder(Protocol):
    """A series sampled on `schedule` (schedules.py); rows go to run.h5 at each flush."""

    name: str  # the key of its schedule's count in the checkpoint

    schedule: object

    def __call__(self, sim) -> None: ...

    def flush(self, record) -> None: ...

    def write_csv(self, run_dir, record) -> None: ...  # from run.h5, the whole history


class Component:
    name = ""
    moves = False  # True: the fluid system calls place and after_fluid in every evaluation
    drives_flow = False  # True: energy may grow (the closed-tank energy check is off)
    state: tuple | list = ()  # arrays integrated with the fluid: a component with an ODE sets its own
    rates: tuple | list = ()

    def place(self, t: float, system) -> None:
        """Position, velocity and acceleration of its boundary particles at time t."""

    def after_fluid(self, t: float, system) -> None:
        """Its own rates (loads, accelerations) once the fluid's rates are known."""

    def checks(self) -> list[Check]:
        return []

    def recorders(self) -> list[Recorder]:
        return []

    def state_for_checkpoint(self) -> dict:
        """Arrays (written as datasets, restored in place) and JSON values."""
        return {}

    def restore(self, state: dict) -> None:
        pass

    def summary(self) -> dict:
        return {}

    def energy_terms(self, gravity: float) -> list[float]:
        """Its kinetic and potential energies (J/m), added to the fluid's one by one."""
        return []


def tally() -> dict:
    """Checks that found fluid inside a solid, and the deepest it was (in dx)."""
    return {"checks_with_fluid_inside": 0, "max_depth_over_dx": 0.0}


def count(seen: dict, depth: float) -> None:
    seen["checks_with_fluid_inside"] += 1
    seen["max_depth_over_dx"] = max(seen["max_depth_over_dx"], depth)
