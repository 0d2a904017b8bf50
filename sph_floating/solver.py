"""The right-hand side of the coupled system: fluid particles plus whatever moves the walls.

The state is a list of arrays integrated together by the RK3 stepper:
    fluid x, v, rho   (views into the global particle arrays)
    + the state arrays of each component that has an ODE (bodies: q, qdot).
Components (bodies, wavemakers) are objects with `place(t)` (set their boundary particles'
position, velocity and acceleration) and optionally `after_fluid(t)` (loads, their own rates).
A scene without them has none and pays nothing.
"""

from __future__ import annotations

import numpy as np

from .build import Scene
from .kernels import fluid as fk
from .kernels.neighbours import NeighbourList
from .kernels.smoothing import KERNELS


class FluidSystem:
    def __init__(self, scene: Scene, components: list | None = None):
        self.scene = scene
        s = scene
        nf = s.n_fluid
        self.nf = nf
        self.x, self.v, self.rho, self.m = s.x, s.v, s.rho, s.m
        self.wall_acc = s.wall_acc
        self.p = np.zeros(s.n_particles)
        self.acc = np.zeros((nf, 2))
        self.drho = np.zeros(nf)
        self.wall_wsum = np.zeros(s.n_particles - nf)
        self.neighbours = NeighbourList(s.grid_lower, s.grid_upper, s.h, s.n_particles, nf)
        self.gravity = (0.0, -s.gravity)
        num = s.case.numerics
        self.alpha = num.viscosity_alpha
        # the Riemann dissipation's limiter beta = min(eta dU, c0), eta = 3 (Zhang, Hu & Adams 2017); 0: Monaghan's
        self.riemann_eta = 3.0 if num.dissipation == "riemann" else 0.0
        self.kernel = KERNELS[num.kernel]
        self.clip_tension = num.tension == "clipped"
        # walls that never pull: wall pressure floored at 0, p_i / rho_i^2 floored at 0 in wall pairs
        self.wall_floor = 0.0 if num.wall_tension == "clipped" else -np.inf
        self.wall_constant_volume = num.wall_volume == "constant"
        # walls damp the fluid's normal approach as a mirrored fluid neighbour would, or its approach and
        # slide as a fluid neighbour at the wall's velocity would (kernels.fluid.fluid_rates)
        self.wall_damping = fk.WALL_DAMPING[num.wall_dissipation]
        self.wall_normal = np.zeros((nf, 2)) if self.wall_damping == fk.WALL_DAMPING["mirrored"] else fk.NO_WALL_NORMAL
        # the dissipation acts on what each side's linear velocity field leaves of the approach
        self.reconstruct = num.dissipation_reconstruction == "linear"
        self.grad_v = np.zeros((nf, 4)) if self.reconstruct else fk.NO_VELOCITY_GRADIENT
        self.wall_rest_mass = s.m[nf:].copy()  # the build's rho0 dx^2; with constant volume m[nf:] follows rho
        # body surface pressure: Shepard's denominator, or floored at a fully wetted wall's sum
        # of W (half the plane at number density 1 / dx^2), so empty support counts as p = 0
        self.surface_wsum_floor = 0.5 / s.dx**2 if num.body_pressure == "half_space" else 0.0
        self.delta = num.delta or 0.0
        self.grad_rho = fk.NO_GRADIENT
        self.renormalise = False
        if self.delta:
            # the density gradient G that the diffusion leaves alone: hydrostatic, rho0 g / c0^2,
            # or the renormalised gradient of the current density, recomputed per evaluation
            self.grad_rho = np.zeros((nf, 2))
            self.grad_rho[:, 1] = -s.rho0 * s.gravity / (s.c0 * s.c0)
            self.renormalise = num.density_diffusion.form == "renormalised"
            self.rho_column = self.rho.reshape(-1, 1)  # the density as the one field of renormalised_gradient
        # partial-sum columns: fluid_rates 3, the renormalised density gradient 5, the velocity's 7
        self.scratch = fk.rates_scratch(nf, s.n_particles, 7 if self.reconstruct else 5 if self.renormalise else 3)
        self.components = list(components or [])
        self.state = [self.x[:nf], self.v[:nf], self.rho[:nf]]
        self.rates = [self.v[:nf], self.acc, self.drho]
        for comp in self.components:
            self.state += comp.state
            self.rates += comp.rates
        self.fresh = False  # rates belong to the current state
        self.n_evaluations = 0
        # slot k of the fluid holds the build's particle fluid_id[k] (reorder_fluid moves them)
        self.fluid_id = np.arange(nf)

    def per_fluid_particle(self) -> list[np.ndarray]:
        """Every array with a row per fluid particle that outlives an evaluation (the rates, and
        what a step's later stages reuse), as views of its fluid rows."""
        nf = self.nf
        arrays = [self.x, self.v, self.rho, self.m, self.p, self.wall_acc, self.acc, self.drho, self.fluid_id]
        arrays += [a for a in (self.wall_normal, self.grad_v, self.grad_rho) if a.shape[0] == nf]
        return [a[:nf] for a in arrays]

    def reorder_fluid(self) -> None:
        """Store the fluid in the neighbour grid's cell order, so that neighbours lie near each other in
        memory and the list fill meets its rows almost sorted, as the flow mixes the build's order.
        Sums run in index order, so results change in their last bits only; fresh rates stay fresh.
        Outputs, checkpoints and diagnostics name particles by fluid_id (in_build_order)."""
        order = self.neighbours.grid.order(self.x[: self.nf])
        for a in self.per_fluid_particle():
            a[...] = a[order]
        self.neighbours.valid = False  # the lists name slots

    def in_build_order(self, a: np.ndarray) -> np.ndarray:
        """Rows of a fluid array (a[:nf], current slots) in the build's particle order."""
        out = np.empty_like(a[: self.nf])
        out[self.fluid_id] = a[: self.nf]
        return out

    def evaluate(self, t: float, within_step: bool = False) -> None:
        """The rates at the current state. within_step: an RK stage inside a step, which keeps what
        is refreshed once per step, at the step's input state (the velocity gradient of the
        dissipation's reconstruction: it only shapes the dissipation, and a pass per stage costs
        as much as the pair loop)."""
        s, nf = self.scene, self.nf
        for comp in self.components:
            comp.place(t, self)
        self.neighbours.update(self.x, self.v)
        if self.clip_tension:
            # a projection of the state (each RK stage is evaluated here before it is used)
            np.maximum(self.rho[:nf], s.rho0, out=self.rho[:nf])
        fk.tait_pressure(self.rho[:nf], s.rho0, s.b, self.p[:nf])
        if s.n_particles > nf:
            fk.extrapolate_pressure(self.x[nf:], self.wall_acc[nf:], nf, *self.neighbours.args, self.x, self.rho, self.p,
                                    s.h, self.kernel, *self.gravity, self.p[nf:], self.wall_wsum)
            # floored, the wall does not hold the water in tension (the fluid separates instead).
            # Body loads use the unfloored surface pressure: flooring would rectify the acoustic noise.
            fk.boundary_density_and_mass(self.p[nf:], s.rho0, s.b, self.wall_floor, self.wall_constant_volume,
                                         self.wall_rest_mass, self.rho[nf:], self.m[nf:])
        if self.renormalise:
            fk.renormalised_gradient(nf, self.x, self.rho_column, self.rho, self.m, s.h, self.kernel, *self.neighbours.args,
                                     self.grad_rho, self.scratch[1])
        if self.reconstruct and not within_step:
            fk.renormalised_gradient(nf, self.x, self.v, self.rho, self.m, s.h, self.kernel, *self.neighbours.args,
                                     self.grad_v, self.scratch[1])
        fk.fluid_rates(nf, self.x, self.v, self.rho, self.p, self.m, s.h, self.kernel, self.alpha, self.riemann_eta, s.c0,
                       *self.gravity, *self.neighbours.args, self.delta, self.grad_rho, self.wall_floor, self.wall_damping,
                       self.wall_normal, self.reconstruct, self.grad_v, self.acc, self.drho, *self.scratch)
        for comp in self.components:
            comp.after_fluid(t, self)
        self.fresh = True
        self.n_evaluations += 1

    def ensure_fresh(self, t: float) -> None:
        if not self.fresh:
            self.evaluate(t)

    def interpolate_pressure(self, points: np.ndarray, accelerations: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pressure at arbitrary points from the fluid (same formula as the walls)."""
        out = np.zeros(len(points))
        wsum = np.zeros(len(points))
        fk.extrapolate_pressure(np.ascontiguousarray(points), np.ascontiguousarray(accelerations), 0,
                                *self.neighbours.for_points(self.x, points, self.v), self.x, self.rho, self.p, self.scene.h,
                                self.kernel, *self.gravity, out, wsum)
        return out, wsum

    def pressure_terms(self, points: np.ndarray, wsum_floor: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """p0, R and the kernel sum at points: the pressure there is p0 - a . R for a wall
        point accelerating at a (kernels.fluid.extrapolation_terms). wsum_floor: the case's body
        pressure unless given (0: Shepard's mean)."""
        n = len(points)
        floor = self.surface_wsum_floor if wsum_floor is None else wsum_floor
        p0, r, wsum = np.zeros(n), np.zeros((n, 2)), np.zeros(n)
        lists = self.neighbours.for_points(self.x, points, self.v)
        fk.extrapolation_terms(np.ascontiguousarray(points), 0, *lists, self.x, self.rho,
                               self.p, self.scene.h, self.kernel, *self.gravity, floor, p0, r, wsum)
        return p0, r, wsum

    def wall_dissipation_load(self, start: int, stop: int, centre) -> np.ndarray:
        """(Fx, Fz, M about centre) that the walls' dissipation of the rates just evaluated
        puts on boundary particles start..stop-1 (a body's); zeros without it."""
        if not self.wall_damping:
            return np.zeros(3)
        f = np.zeros((stop - start, 2))
        fk.wall_reaction(start, stop, self.nf, self.x, self.v, self.rho, self.p, self.m, self.scene.h, self.kernel,
                         self.wall_floor, False, self.wall_damping, self.alpha, self.riemann_eta, self.scene.c0, self.wall_normal,
                         *self.neighbours.args, f)
        r = self.x[start:stop] - np.asarray(centre)
        return np.array([*f.sum(0), (r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]).sum()])

    # --- diagnostics -------------------------------------------------------------------------
    def max_speed(self) -> float:
        return fk.max_norm(self.v)

    def max_fluid_acceleration(self) -> float:
        return fk.max_norm(self.acc)

    def kinetic_energy(self) -> float:
        return fk.kinetic_energy(self.v[: self.nf], self.m[: self.nf])

    def potential_height(self) -> float:
        """sum_i m_i z_i over the fluid (the potential energy over g)."""
        return fk.mass_moment_z(self.x[: self.nf], self.m[: self.nf])

    def max_density_deviation(self) -> float:
        return fk.max_abs_deviation(self.rho[: self.nf], self.scene.rho0)

