"""A wedge entering calm water at constant speed (deadrise 30 deg, V = 1 m/s, no gravity, breadth
0.4 m): the similarity regime, where the vertical force is F = C rho V^3 t with Zhao & Faltinsen's
C = 14.1.

Used by scripts/wedge_constant_speed.py and the slow test tests/validation/test_constant_speed_wedge.py.
The tank is `tank_scale` x (1 m long, 0.6 m of water): at scale 1 (the CI test's tank,
tests/cases/test_bodies.py) the walls confine the flow and raise C by 5-8 points against scales 2
and 3 (docs/schemes.md, "Wall dissipation"). Two fits over the
window where the Wagner half-width c = (pi / 2) V t / tan(beta) spans 10 dx to the end: of the
force, F = C rho V^3 t, and of its impulse, I = C rho V^3 t^2 / 2, which integrates the closed
tank's acoustic ringing away (the force fit follows the ring's phase at the window's end).
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import h5py
import numpy as np

from ..case.loading import apply_overrides, parse_overrides, validate_case
from ..run import execute
from ..validation.references import ZHAO_FALTINSEN_30DEG, moving_average

SPEED = 1.0  # m/s
DEADRISE = 30.0  # deg
BREADTH = 0.4  # m: the chine is reached 0.073 s after contact


def constant_speed_case(dx: float, sets: list[str] = (), t_end: float = 0.07, c0: float | str = "auto",
                        tank_scale: float = 3.0):
    """The case: keel dx / 2 above the water at the tank's centre, moving down at SPEED."""
    gap = 0.5 * dx
    height = 0.5 * BREADTH * math.tan(math.radians(DEADRISE))
    length, depth = 1.0 * tank_scale, 0.6 * tank_scale
    data = {"name": "wedge_cs", "tank": {"length": length, "height": depth + 0.2},
            "fluid": {"gravity": 0.0, "sound_speed": c0, "blocks": [{"x": [0.0, length], "z": [0.0, depth]}]},
            "bodies": {"wedge": {"shape": {"kind": "wedge", "deadrise_deg": DEADRISE, "breadth": BREADTH}, "mass": 10.0,
                                 "position": [0.5 * length, depth + gap + 2 * height / 3], "motion": "prescribed",
                                 "prescribed": {"velocity": [0.0, -SPEED]}}},
            "numerics": {"dx": dx}, "time": {"t_end": t_end, "output_every": t_end / 3}, "output": {"vtu": False}}
    return validate_case(apply_overrides(data, parse_overrides(list(sets))))


def entry_coefficients(time: np.ndarray, force_z: np.ndarray, dx: float) -> dict:
    """C by the force fit and by the impulse fit over the window, and the force's noise (RMS of F
    minus its 2 ms moving average over the window, over mean F), from the body's recorded time and
    vertical force; contact is at time dx / (2 SPEED) (the keel starts dx / 2 above the water)."""
    t = time - 0.5 * dx / SPEED
    half_width = 0.5 * math.pi * SPEED * t / math.tan(math.radians(DEADRISE))
    window = half_width >= 10 * dx
    scale = 1000.0 * SPEED**3
    coef = float(np.sum(force_z[window] * t[window]) / np.sum(t[window] ** 2) / scale)
    impulse = np.concatenate([[0.0], np.cumsum(0.5 * (force_z[1:] + force_z[:-1]) * np.diff(t))])
    model = 0.5 * t[window] ** 2
    coef_impulse = float(np.sum(impulse[window] * model) / np.sum(model**2) / scale)
    tf, ff = moving_average(t, force_z, 0.002)
    sel = (tf >= t[window][0]) & (tf <= t[window][-1])
    noise = float(np.sqrt(np.mean((np.interp(tf[sel], t, force_z) - ff[sel]) ** 2)) / np.mean(ff[sel]))
    return {"C": coef, "error": coef / ZHAO_FALTINSEN_30DEG - 1, "C_impulse": coef_impulse,
            "error_impulse": coef_impulse / ZHAO_FALTINSEN_30DEG - 1, "noise": noise}


def constant_speed_entry(dx: float, sets: list[str] = (), t_end: float = 0.07, c0: float | str = "auto",
                         tank_scale: float = 3.0) -> dict:
    """Run it: entry_coefficients, c0 and wall time."""
    case = constant_speed_case(dx, sets, t_end, c0, tank_scale)
    with tempfile.TemporaryDirectory() as tmp:
        summary = execute(case, Path(tmp) / "run", quiet=True, progress=False)
        with h5py.File(Path(tmp) / "run" / "run.h5") as f:
            time, force_z = f["bodies/wedge/time"][:], f["bodies/wedge/force"][:, 1]
    return {**entry_coefficients(time, force_z, dx), "wall_s": summary["wall_time_s"], "c0": summary["sound_speed"]}
