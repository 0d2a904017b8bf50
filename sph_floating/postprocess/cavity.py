"""Water inside a pierced box over time, from a run's snapshots.

A fluid particle is inside when its position in the body frame, r0 = R(-theta) (x - X), lies in
the inner rectangle; its mass is the constant m = rho(t = 0) dx^2 the build gave it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..case.loading import load_run_case
from ..case.models import PiercedBoxShape
from ..components.body import mass_properties
from ..geometry import rotation
from .rundata import open_record


def water_inside(run_dir: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """{pierced box: (snapshot times, fluid mass per unit width [kg/m] inside its cavity)};
    empty for a run without pierced boxes."""
    run_dir = Path(run_dir)
    case = load_run_case(run_dir)[0]
    boxes = {n: b for n, b in (case.bodies or {}).items() if isinstance(b.shape, PiercedBoxShape)}
    if not boxes:
        return {}
    dx = case.numerics.dx
    result = {}
    with open_record(run_dir) as f:
        times = f["snapshots/time"][:]
        xs = f["particles/fluid/x"]
        mass = f["particles/fluid/rho"][0] * dx * dx
        for name, body in boxes.items():
            cog = mass_properties(body).cog_shape  # the body frame's origin in the shape frame
            half = 0.5 * np.array([body.shape.inner_width, body.shape.inner_height])
            rec = f[f"bodies/{name}"]
            bt, pos, ang = rec["time"][:], rec["position"][:], rec["angle"][:]
            inside = np.zeros(len(times))
            for k, t in enumerate(times):
                centre = np.array([np.interp(t, bt, pos[:, 0]), np.interp(t, bt, pos[:, 1])])
                local = (xs[k] - centre) @ rotation(float(np.interp(t, bt, ang)))  # R^T applied to rows
                inside[k] = mass[np.all(np.abs(local + cog) < half, axis=1)].sum()
            result[name] = (times, inside)
    return result
