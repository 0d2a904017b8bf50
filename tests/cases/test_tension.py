"""numerics.tension: spray in tension landing on a wall.

A small clump whose continuity density has fallen below rho0 (a stretched sheet, a rebound) is
in tension under the Tait equation; the wall pressure, extrapolated from it, is clipped at zero,
so the wall does not push it back until it is compressed past rho0 again. That is how breaking
waves sank particles into the sloping beach (cases/regular_waves.yaml with the Wendland kernel).
With tension clipped the clump is at atmospheric pressure and rebounds from the wall.
"""

import numpy as np
import pytest

from sph_floating.build import build_scene
from sph_floating.case.loading import validate_case
from sph_floating.simulation import Simulation

DX = 0.01


def throw_clump(tension: str, kernel: str = "wendland_c2", rho_ratio: float = 0.6, speed: float = 2.0,
                t_end: float = 0.1) -> tuple[float, float]:
    """A 3 x 3 clump at rho_ratio * rho0 thrown at the tank bottom (60 deg below the horizontal);
    returns its lowest centre over the flight, in dx above the wall surface z = 0, and its final
    smallest density over rho0. A pool at the far end gives the case its water depth."""
    case = validate_case({
        "name": "clump", "tank": {"length": 0.8, "height": 0.3},
        "fluid": {"density": 1000.0, "sound_speed": 12.0,
                  "blocks": [{"x": [0.1, 0.1 + 3 * DX], "z": [0.05, 0.05 + 3 * DX]},
                             {"x": [0.6, 0.8], "z": [0.0, 0.06]}]},
        "numerics": {"dx": DX, "h_over_dx": 2.0, "kernel": kernel, "viscosity_alpha": 0.005,
                     "density_diffusion": 0.1, "density_diffusion_form": "renormalised", "tension": tension},
        "time": {"t_end": t_end, "output_every": t_end},
    })
    scene = build_scene(case)
    clump = slice(0, 9)  # the first block's particles come first
    assert np.allclose(scene.x[clump, 1].max(), 0.05 + 2.5 * DX)
    angle = np.radians(60.0)
    scene.v[clump] = speed * np.array([np.cos(angle), -np.sin(angle)])
    scene.rho[clump] = rho_ratio * scene.rho0
    sim = Simulation(scene)
    lowest = np.inf
    while sim.t < t_end:
        sim.dt = sim.stepper.step(sim.t, sim._choose_dt)
        sim.t += sim.dt
        lowest = min(lowest, scene.x[clump, 1].min())
    return lowest / DX, scene.rho[clump].min() / scene.rho0


@pytest.mark.parametrize("kernel", ["cubic_spline", "wendland_c2"])
def test_clump_in_tension_rebounds_when_tension_is_clipped(kernel):
    lowest, rho_min = throw_clump("clipped", kernel)
    # the wall's first particle layer is at -dx/2: a centre above +dx/4 was stopped by the
    # layer's pressure, short of the surface (measured 0.57 dx Wendland, 0.70 dx cubic)
    assert lowest > 0.25
    # no tension: the floor applies as each RK stage is evaluated, so the state after the last
    # step is within that step's change of rho0
    assert rho_min > 0.995


@pytest.mark.parametrize("kernel", ["cubic_spline", "wendland_c2"])
def test_clump_in_tension_sinks_into_the_wall_when_tension_is_allowed(kernel):
    # the failure the option exists for: no repulsion until recompressed past rho0
    lowest, _ = throw_clump("allowed", kernel)
    assert lowest < 0.0
