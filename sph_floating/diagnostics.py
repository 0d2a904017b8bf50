"""Health checks of a run, called on a schedule (every few steps), never inside the kernels.

Fatal conditions raise InstabilityError with the likely cause and the fix, after marking the
offending particles (`flagged`) for the diagnostic snapshot. Warnings are logged once each and
listed in summary.json.
"""

from __future__ import annotations

import math

import numpy as np

from .kernels.fluid import count_nonfinite
from .simulation import InstabilityError

DENSITY_WARN, DENSITY_FATAL = 0.03, 0.2
DT_COLLAPSE = 1e-3  # fatal when dt falls below this fraction of the first step's dt
ACCEL_JUMP = 100.0  # warn when a body's acceleration jumps by this factor over its running scale
ENERGY_GROWTH = 0.05  # warn: of max(kinetic energy, fluid weight x dx)
ENERGY_FATAL = 0.5  # stop: of the initial potential energy above the tank bottom


class Diagnostics:
    def __init__(self, scene, log):
        self.scene = scene
        self.log = log
        self.lower = np.array(scene.grid_lower)
        self.upper = np.array(scene.grid_upper)
        self.warned: dict[str, str] = {}
        self.flagged = np.zeros(scene.n_fluid, bool)
        self.dt_first = None
        self.accel_scale = None
        # energy may only grow where something drives the flow
        driven = scene.wavemaker is not None or any(b.spec.motion == "prescribed" for b in scene.bodies)
        self.closed = not driven
        self.energy0 = None
        self.energy_scale = 0.0
        self.potential0 = 1.0
        self.energy_drift = None  # (E - E0) / (initial potential energy above the bottom), closed tanks
        self.fluid_in_bodies: dict[str, dict] = {}  # per body: checks that found fluid inside, deepest
        self.beach = None
        self.fluid_in_beach = None  # the same tally for the beach, in scenes that have one
        if scene.case.beach is not None:
            from .build import beach_faces, beach_polygon

            self.beach = beach_polygon(scene.case)
            self.beach_faces = beach_faces(scene.case)
            self.fluid_in_beach = _tally()

    def state(self) -> dict:
        return {"warned": self.warned, "dt_first": self.dt_first, "energy0": self.energy0,
                "energy_scale": self.energy_scale, "potential0": self.potential0,
                "fluid_in_bodies": self.fluid_in_bodies, "fluid_in_beach": self.fluid_in_beach,
                "accel_scale": None if self.accel_scale is None else self.accel_scale.tolist()}

    def restore(self, state: dict) -> None:
        self.warned, self.dt_first = dict(state["warned"]), state["dt_first"]
        self.energy0, self.energy_scale = state["energy0"], state["energy_scale"]
        self.potential0 = state["potential0"]
        self.fluid_in_bodies = {k: dict(v) for k, v in state.get("fluid_in_bodies", {}).items()}
        if self.beach is not None and state.get("fluid_in_beach"):
            self.fluid_in_beach = dict(state["fluid_in_beach"])
        self.accel_scale = None if state["accel_scale"] is None else np.array(state["accel_scale"])

    def warn(self, key: str, message: str) -> None:
        if key not in self.warned:
            self.warned[key] = message
            self.log.warning(message)

    @property
    def warnings(self) -> list[str]:
        return list(self.warned.values())

    def fail(self, message: str, flagged: np.ndarray | None = None) -> None:
        if flagged is not None:
            self.flagged = flagged
        raise InstabilityError(message)

    def __call__(self, sim) -> None:
        sys = sim.system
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
        if sim.bodies is not None:
            self._bodies(sim, at)
        if self.beach is not None:
            self._fluid_in_beach(sim, at)
        if self.closed:
            self._energy(sim, at)

    def _bodies(self, sim, at: str) -> None:
        acc = np.abs(sim.bodies.qddot[:, :2]).max(1)
        g = max(self.scene.gravity, 1e-9)
        if self.accel_scale is None:
            self.accel_scale = np.maximum(acc, g)
        jump = acc > ACCEL_JUMP * self.accel_scale
        for k in np.nonzero(jump)[0]:
            name = sim.bodies.bodies[k].name
            self.warn(f"jump-{name}", f"body '{name}' acceleration jumped to {acc[k]:.3g} m/s2 "
                      f"({acc[k] / self.accel_scale[k]:.0f} x its running scale) {at}; its loads may be "
                      "under-resolved: refine numerics.dx or name numerics.density_diffusion")
        self.accel_scale = np.maximum(0.99 * self.accel_scale + 0.01 * acc, g)
        self._fluid_in_bodies(sim, at)
        self._bodies_in_tank(sim, at)

    def _bodies_in_tank(self, sim, at: str) -> None:
        """No solid contact is modelled: a body that reaches a tank wall is carried by a squeezed
        film of fluid only; one that passes into the wall stops the run."""
        L = self.scene.case.tank.length
        dx = self.scene.dx
        x = sim.system.x
        for body in sim.bodies.bodies:
            bx = x[body.start:body.stop]
            # body particles sit dx/2 inside the body's surface
            depth = max(-bx[:, 1].min(), -bx[:, 0].min(), bx[:, 0].max() - L) + 0.5 * dx
            if depth > 0.0:
                self.warn(f"wall-{body.name}", f"body '{body.name}' touches the tank wall {at}; no solid contact "
                          "is modelled, only the fluid film between them carries the load")
            if depth > 2.0 * dx:
                self.fail(f"body '{body.name}' went {depth:.3g} m into the tank wall {at}: sph_floating models no "
                          "solid contact; a body this heavy rests on the bottom, which is outside its scope "
                          "(lower its density, or fix it with motion: fixed)")

    def _fluid_in_bodies(self, sim, at: str) -> None:
        """Fluid particles whose centre lies inside a body's solid, and how deep: the normal
        distance below the nearest surface element (its first layer of boundary particles is at
        dx / 2, a wall is many dx thick). The deepest over the run goes to summary.json."""
        from .build import _world_solid

        x = sim.system.x[: sim.system.nf]
        dx = self.scene.dx
        for k, body in enumerate(sim.bodies.bodies):
            q = sim.bodies.q[k]
            inside = _world_solid(body, q).contains(x)
            n = int(inside.sum())
            if not n:
                continue
            self.flagged |= inside
            mid, normal = body.surface_world(q)
            pts = x[inside]
            nearest = np.argmin(((pts[:, None, :] - mid[None, :, :]) ** 2).sum(-1), axis=1)
            depth = float(np.max(((mid[nearest] - pts) * normal[nearest]).sum(1))) / dx
            _count(self.fluid_in_bodies.setdefault(body.name, _tally()), depth)
            self.warn(f"inside-{body.name}", f"{n} fluid particles are inside body '{body.name}' {at}, the deepest "
                      f"{depth:.2f} dx below its surface: the body wall leaks; refine numerics.dx or lower "
                      "numerics.cfl (summary.json: fluid_in_bodies, over the whole run)")

    def _fluid_in_beach(self, sim, at: str) -> None:
        """Fluid centres inside the beach and how deep below its sloping surface (its first layer of
        boundary particles is at dx / 2)."""
        from .geometry import distance_to_segments

        x = sim.system.x[: sim.system.nf]
        inside = self.beach.contains(x)
        n = int(inside.sum())
        if not n:
            return
        self.flagged |= inside
        depth = float(distance_to_segments(x[inside], *self.beach_faces).max()) / self.scene.dx
        _count(self.fluid_in_beach, depth)
        self.warn("inside-beach", f"{n} fluid particles are inside the beach {at}, the deepest {depth:.2f} dx below "
                  "its surface (its first layer of boundary particles is 0.5 dx deep); if that grows, refine "
                  "numerics.dx or, where waves break on it, name numerics.tension: clipped (summary.json: "
                  "fluid_in_beach, over the whole run)")

    def _energy(self, sim, at: str) -> None:
        sys = sim.system
        nf = sys.nf
        g = self.scene.gravity
        e = sys.kinetic_energy() + g * float(np.dot(sys.m[:nf], sys.x[:nf, 1]))
        if sim.bodies is not None:
            for k, body in enumerate(sim.bodies.bodies):
                qd = sim.bodies.qdot[k]
                e += 0.5 * body.props.mass * (qd[0] ** 2 + qd[1] ** 2) + 0.5 * body.props.inertia * qd[2] ** 2
                e += body.props.mass * g * sim.bodies.q[k, 1]
        if self.energy0 is None:
            self.energy0 = e
            self.energy_scale = max(float(sys.m[:nf].sum()) * g * self.scene.dx, 1e-30)
            self.potential0 = max(g * float(np.dot(sys.m[:nf], sys.x[:nf, 1])), 1e-30)
        self.energy_drift = (e - self.energy0) / self.potential0
        self.energy_scale = max(self.energy_scale, sys.kinetic_energy())
        if self.energy_drift > ENERGY_FATAL:
            self.fail(f"mechanical energy grew by {self.energy_drift:.0%} of the initial potential energy in a closed, "
                      f"unforced tank {at}. Likely cause: pressure noise growing without density diffusion (a stiff "
                      "fluid, a fine resolution); name numerics.density_diffusion: 0.1 or lower fluid.sound_speed")
        if e - self.energy0 > ENERGY_GROWTH * self.energy_scale and math.isfinite(e):
            self.warn("energy", f"mechanical energy grew by {e - self.energy0:.3g} J/m in a closed, unforced tank "
                      f"{at}: a sign of instability; name numerics.density_diffusion: 0.1 or lower numerics.cfl")


def _tally() -> dict:
    return {"checks_with_fluid_inside": 0, "max_depth_over_dx": 0.0}


def _count(tally: dict, depth: float) -> None:
    tally["checks_with_fluid_inside"] += 1
    tally["max_depth_over_dx"] = max(tally["max_depth_over_dx"], depth)
