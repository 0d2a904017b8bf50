"""All rigid bodies of a scene as one component of the coupled system.

State: q = (X, Z, theta) and qdot = (U, W, omega) per body, integrated with the fluid.
The walls' acceleration used by the boundary pressure is the body's acceleration from the
previous evaluation (explicit coupling).
"""

from __future__ import annotations

import numpy as np


class BodyCoupling:
    def __init__(self, bodies, gravity: float):
        self.bodies = bodies
        self.gravity = gravity
        n = len(bodies)
        init = [b.initial_state() for b in bodies]
        self.q = np.array([q for q, _ in init], float).reshape(n, 3)
        self.qdot = np.array([qd for _, qd in init], float).reshape(n, 3)
        self.qddot = np.array([b.free_fall_acceleration(gravity) for b in bodies]).reshape(n, 3)
        self.force = np.zeros((n, 2))
        self.moment = np.zeros(n)
        self.state = [self.q, self.qdot]
        self.rates = [self.qdot, self.qddot]
        self.surface_pressure = [np.zeros(len(b.surf_mid)) for b in bodies]

    def place(self, t: float, system) -> None:
        for k, body in enumerate(self.bodies):
            pos, vel, acc = body.kinematics(body.local_particles, self.q[k], self.qdot[k], self.qddot[k])
            sl = slice(body.start, body.stop)
            system.x[sl] = pos
            system.v[sl] = vel
            system.wall_acc[sl] = acc

    def after_fluid(self, t: float, system) -> None:
        points, accs, counts = [], [], []
        for k, body in enumerate(self.bodies):
            pos, _, acc = body.kinematics(body.surf_mid, self.q[k], self.qdot[k], self.qddot[k])
            points.append(pos)
            accs.append(acc)
            counts.append(len(pos))
        p, _ = system.interpolate_pressure(np.concatenate(points), np.concatenate(accs))
        start = 0
        for k, body in enumerate(self.bodies):
            ps = p[start:start + counts[k]]
            start += counts[k]
            self.surface_pressure[k] = ps
            force, moment = body.loads(ps, self.q[k])
            self.force[k] = force
            self.moment[k] = moment
            self.qddot[k] = body.acceleration(force, moment, self.gravity)
