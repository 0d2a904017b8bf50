"""A sloping beach at the right end of the tank: a fixed solid with layers of boundary particles,
and its check for fluid that got inside it (tallied over the run in summary.json)."""

from __future__ import annotations

import numpy as np

from ..geometry import Solid, boundary_layers, distance_to_segments
from .base import Component, count, tally


def beach_polygon(case) -> Solid:
    """The beach as a solid: (x_start, 0) up the slope to the right wall, down to the bottom."""
    L, x0 = case.tank.length, case.beach.x_start
    top = min((L - x0) * case.beach.slope, case.tank.height)
    x_top = x0 + top / case.beach.slope
    pts = [[x0, 0.0], [L, 0.0], [L, top]] + ([[x_top, top]] if x_top < L - 1e-12 else [])
    return Solid((np.array(pts, float),))


def beach_faces(case) -> tuple[np.ndarray, np.ndarray]:
    """Starts and ends of the beach's edges that face the water: the slope and, where the tank
    height cuts it, the flat top (beach_polygon's edges after the bottom and the right wall)."""
    poly = beach_polygon(case).pieces[0]
    return poly[2:], np.roll(poly, -1, axis=0)[2:]


def beach_particles(case, dx: float, n_layers: int) -> np.ndarray:
    """Boundary layers inside the beach, less those under the bottom or behind the right wall
    (the tank walls' own layers are there)."""
    L = case.tank.length
    return boundary_layers(beach_polygon(case), dx, n_layers, lambda p: (p[:, 1] > 0.0) & (p[:, 0] < L))


class Beach(Component):
    name = "beach"

    def __init__(self, scene):
        self.dx = scene.dx
        self.solid = beach_polygon(scene.case)
        self.faces = beach_faces(scene.case)
        self.fluid_inside = tally()

    def checks(self):
        return [self.check_fluid_inside]

    def check_fluid_inside(self, sim, health, at: str) -> None:
        """Fluid centres inside the beach and how deep below its sloping surface (its first layer of
        boundary particles is at dx / 2)."""
        x = sim.system.x[: sim.system.nf]
        inside = self.solid.contains(x)
        n = int(inside.sum())
        if not n:
            return
        health.flag(inside)
        depth = float(distance_to_segments(x[inside], *self.faces).max()) / self.dx
        count(self.fluid_inside, depth)
        health.warn("inside-beach", f"{n} fluid particles are inside the beach {at}, the deepest {depth:.2f} dx "
                    "below its surface (its first layer of boundary particles is 0.5 dx deep); if that grows, "
                    "refine numerics.dx or, where waves break on it, name numerics.tension: clipped "
                    "(summary.json: fluid_in_beach, over the whole run)")

    def state_for_checkpoint(self) -> dict:
        return {"fluid_in_beach": self.fluid_inside}

    def restore(self, state: dict) -> None:
        if state.get("fluid_in_beach"):
            self.fluid_inside = dict(state["fluid_in_beach"])

    def summary(self) -> dict:
        return {"fluid_in_beach": self.fluid_inside}
