"""The scene's rigid bodies as one component: their coupling to the fluid (coupling.py), their
health checks, their recorder (run.h5 /bodies/<name>, bodies/<name>.csv), checkpoint state and
summary entries."""

from __future__ import annotations

import csv

import numpy as np

from ..schedules import IterationInterval
from .base import Component, count, tally
from .coupling import BodyCoupling

ACCEL_JUMP = 100.0  # warn when a body's acceleration jumps by this factor over its running scale
CSV_FIELDS = ("time", "x", "z", "angle", "u", "w", "omega", "ax", "az", "alpha", "fx", "fz", "moment")
CSV_UNITS = ("s", "m", "m", "rad", "m/s", "m/s", "rad/s", "m/s2", "m/s2", "rad/s2", "N/m", "N/m", "N m/m")
ARRAYS = ("q", "qdot", "qddot", "force", "moment")  # the coupling's state, checkpointed


class Bodies(Component):
    name = "bodies"
    moves = True

    def __init__(self, scene):
        self.scene = scene
        self.coupling = BodyCoupling(scene.bodies, scene.gravity, scene.case.numerics.body_tension == "clipped")
        self.state, self.rates = self.coupling.state, self.coupling.rates
        self.drives_flow = any(b.spec.motion == "prescribed" for b in scene.bodies)
        self.accel_scale = None
        self.fluid_inside: dict[str, dict] = {}  # per body that ever had fluid inside

    def place(self, t: float, system) -> None:
        self.coupling.place(t, system)

    def after_fluid(self, t: float, system) -> None:
        self.coupling.after_fluid(t, system)

    def checks(self):
        return [self.check_accelerations, self.check_fluid_inside, self.check_in_tank]

    def recorders(self):
        return [BodyRecorder(self.coupling)]

    def state_for_checkpoint(self) -> dict:
        arrays = {key: getattr(self.coupling, key) for key in ARRAYS}
        return {**arrays, "fluid_in_bodies": self.fluid_inside,
                "accel_scale": None if self.accel_scale is None else self.accel_scale.tolist()}

    def restore(self, state: dict) -> None:
        for key in ARRAYS:
            getattr(self.coupling, key)[...] = state[key]  # in place: the RK stages hold these arrays
        self.fluid_inside = {k: dict(v) for k, v in state.get("fluid_in_bodies", {}).items()}
        scale = state.get("accel_scale")
        self.accel_scale = None if scale is None else np.array(scale)

    def summary(self) -> dict:
        return {"fluid_in_bodies": self.fluid_inside}

    def energy_terms(self, gravity: float) -> list[float]:
        c, terms = self.coupling, []
        for k, body in enumerate(c.bodies):
            qd = c.qdot[k]
            terms.append(0.5 * body.props.mass * (qd[0] ** 2 + qd[1] ** 2) + 0.5 * body.props.inertia * qd[2] ** 2)
            terms.append(body.props.mass * gravity * c.q[k, 1])
        return terms

    def check_accelerations(self, sim, health, at: str) -> None:
        c = self.coupling
        acc = np.abs(c.qddot[:, :2]).max(1)
        g = max(self.scene.gravity, 1e-9)
        if self.accel_scale is None:
            self.accel_scale = np.maximum(acc, g)
        jump = acc > ACCEL_JUMP * self.accel_scale
        for k in np.nonzero(jump)[0]:
            name = c.bodies[k].name
            health.warn(f"jump-{name}", f"body '{name}' acceleration jumped to {acc[k]:.3g} m/s2 "
                        f"({acc[k] / self.accel_scale[k]:.0f} x its running scale) {at}; its loads may be "
                        "under-resolved: refine numerics.dx" + ("" if self.scene.case.numerics.delta
                                                                 else " or name numerics.density_diffusion"))
        self.accel_scale = np.maximum(0.99 * self.accel_scale + 0.01 * acc, g)

    def check_fluid_inside(self, sim, health, at: str) -> None:
        """Fluid particles whose centre lies inside a body's solid, and how deep: the normal
        distance below the nearest surface element (its first layer of boundary particles is at
        dx / 2, a wall is many dx thick). The deepest over the run goes to summary.json."""
        x = sim.system.x[: sim.system.nf]
        dx = self.scene.dx
        c = self.coupling
        for k, body in enumerate(c.bodies):
            q = c.q[k]
            inside = body.world_solid(q).contains(x)
            n = int(inside.sum())
            if not n:
                continue
            health.flag(inside)
            mid, normal = body.surface_world(q)
            pts = x[inside]
            nearest = np.argmin(((pts[:, None, :] - mid[None, :, :]) ** 2).sum(-1), axis=1)
            depth = float(np.max(((mid[nearest] - pts) * normal[nearest]).sum(1))) / dx
            count(self.fluid_inside.setdefault(body.name, tally()), depth)
            health.warn(f"inside-{body.name}", f"{n} fluid particles are inside body '{body.name}' {at}, the "
                        f"deepest {depth:.2f} dx below its surface: the body wall leaks; refine numerics.dx or "
                        "lower numerics.cfl (summary.json: fluid_in_bodies, over the whole run)")

    def check_in_tank(self, sim, health, at: str) -> None:
        """No solid contact is modelled: a body that reaches a tank wall is carried by a squeezed
        film of fluid only; one that passes into the wall stops the run."""
        L = self.scene.case.tank.length
        dx = self.scene.dx
        x = sim.system.x
        for body in self.coupling.bodies:
            bx = x[body.start:body.stop]
            # body particles sit dx/2 inside the body's surface
            depth = max(-bx[:, 1].min(), -bx[:, 0].min(), bx[:, 0].max() - L) + 0.5 * dx
            if depth > 0.0:
                health.warn(f"wall-{body.name}", f"body '{body.name}' touches the tank wall {at}; no solid "
                            "contact is modelled, only the fluid film between them carries the load")
            if depth > 2.0 * dx:
                health.fail(f"body '{body.name}' went {depth:.3g} m into the tank wall {at}: sph_floating models "
                            "no solid contact; a body this heavy rests on the bottom, which is outside its scope "
                            "(lower its density, or fix it with motion: fixed)")


class BodyRecorder:
    """Every step: each body's state, accelerations and fluid loads (time t, rates fresh at t)."""

    name = "bodies"

    def __init__(self, coupling: BodyCoupling):
        self.coupling = coupling
        self.schedule = IterationInterval(1)
        self.rows = [[] for _ in coupling.bodies]

    def __call__(self, sim) -> None:
        sim.system.ensure_fresh(sim.t)  # the next step's first stage reuses this evaluation
        c = self.coupling
        for k in range(len(c.bodies)):
            self.rows[k].append((sim.t, *c.q[k], *c.qdot[k], *c.qddot[k], *c.force[k], c.moment[k]))

    def flush(self, record) -> None:
        for k, body in enumerate(self.coupling.bodies):
            if not self.rows[k]:
                continue
            a = np.array(self.rows[k], float)
            record.append_series(f"bodies/{body.name}", {
                "time": a[:, 0], "position": a[:, 1:3], "angle": a[:, 3], "velocity": a[:, 4:6],
                "omega": a[:, 6], "acceleration": a[:, 7:9], "angular_acceleration": a[:, 9],
                "force": a[:, 10:12], "moment": a[:, 12]})
            self.rows[k] = []

    def write_csv(self, run_dir, record) -> None:
        """bodies/<name>.csv from run.h5 (the whole history, also across a resume)."""
        (run_dir / "bodies").mkdir(exist_ok=True)
        for body in self.coupling.bodies:
            g = record.f[f"bodies/{body.name}"]
            cols = np.column_stack([g["time"][:], g["position"][:], g["angle"][:], g["velocity"][:], g["omega"][:],
                                    g["acceleration"][:], g["angular_acceleration"][:], g["force"][:], g["moment"][:]])
            with open(run_dir / "bodies" / f"{body.name}.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow([f"{n} [{u}]" for n, u in zip(CSV_FIELDS, CSV_UNITS)])
                w.writerows(("%.9g" % v for v in row) for row in cols)
