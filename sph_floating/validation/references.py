"""Reference data and analytic solutions from outside the code."""

import numpy as np

# Martin & Moyce (1952), n^2 = 2, a = 2.25 in: T = t sqrt(2 g / a) -> Z = x / a
MARTIN_MOYCE_N2_2 = np.array([
    (0.84, 1.22), (1.19, 1.44), (1.43, 1.67), (1.63, 1.89), (1.83, 2.11), (1.98, 2.33), (2.20, 2.56),
    (2.32, 2.78), (2.51, 3.00), (2.65, 3.22), (2.83, 3.44), (2.98, 3.67), (3.11, 3.89), (3.33, 4.11),
])


def surge_front(x: np.ndarray, dx: float, gap: float = 2.5) -> float:
    """Surge-front position: the farthest bulk particle, i.e. the last particle (in x) before the
    first gap wider than `gap` dx in the sorted x of all fluid particles. A particle thrown
    ahead past such a gap is spray, not front."""
    xs = np.sort(x[:, 0])
    jumps = np.nonzero(np.diff(xs) > gap * dx)[0]
    return float(xs[jumps[0]] if len(jumps) else xs[-1])


def martin_moyce_error(times: np.ndarray, fronts: np.ndarray, a: float, gravity: float) -> tuple[float, np.ndarray]:
    """RMS relative error of x/a against Martin & Moyce at their times (interpolated in time)."""
    T = times * np.sqrt(2.0 * gravity / a)
    Z = np.interp(MARTIN_MOYCE_N2_2[:, 0], T, fronts / a)
    rel = (Z - MARTIN_MOYCE_N2_2[:, 1]) / MARTIN_MOYCE_N2_2[:, 1]
    return float(np.sqrt(np.mean(rel**2))), Z
