"""Unit tests of the smoothing kernel, the neighbour search and the equation of state."""

import numpy as np
import pytest
from numba import njit

from sph_floating.kernels import fluid as fk
from sph_floating.kernels.neighbours import FAST_SKIN, SKIN, NeighbourList, neighbour_pairs_count
from sph_floating.kernels.smoothing import KERNELS, kernel_dwdr, kernel_gradient_factor, kernel_w


@njit
def _w_grid(xs, h, kind):
    out = np.empty((xs.shape[0], xs.shape[0]))
    for a in range(xs.shape[0]):
        for b in range(xs.shape[0]):
            out[a, b] = kernel_w(np.sqrt(xs[a] ** 2 + xs[b] ** 2), h, kind)
    return out


@njit
def _dw(r, h, kind):
    return kernel_dwdr(r, h, kind)


@njit
def _gradient_factor(r, h, kind):
    return kernel_gradient_factor(r, 1.0 / h, kind)


@njit
def _scalar_w(r, h, kind):
    return kernel_w(r, h, kind)


@pytest.mark.parametrize("name", list(KERNELS))
def test_kernel_normalised_and_compact(name):
    h, kind = 0.37, KERNELS[name]
    n = 801
    xs = np.linspace(-2.2 * h, 2.2 * h, n)
    d = xs[1] - xs[0]
    w = _w_grid(xs, h, kind)
    assert w.sum() * d * d == pytest.approx(1.0, abs=1e-4)
    r = np.hypot(*np.meshgrid(xs, xs))
    assert np.all(w[r >= 2 * h] == 0.0)
    assert np.all(w[r < 2 * h] > 0.0)


@pytest.mark.parametrize("name", list(KERNELS))
def test_kernel_derivative_matches_finite_difference_and_gradient_is_odd(name):
    h, kind = 0.5, KERNELS[name]
    for r in (0.1, 0.4, 0.5, 0.77, 1.3, 1.99):
        eps = 1e-6
        fd = (_scalar_w(r + eps, h, kind) - _scalar_w(r - eps, h, kind)) / (2 * eps)
        assert _dw(r, h, kind) == pytest.approx(fd, rel=1e-5)
    # grad_i W_ij = dW/dr r_ij / r is odd under i <-> j
    rij = np.array([0.3, -0.2])
    r = np.hypot(*rij)
    gi = _dw(r, h, kind) * rij / r
    gj = _dw(r, h, kind) * (-rij) / r
    assert np.allclose(gi, -gj)
    assert _dw(2.0 * h, h, kind) == 0.0
    # the pair loops' form F = dW/dr / r, written without the division
    for r in np.linspace(0.01, 2.2, 40) * h:
        assert _gradient_factor(r, h, kind) == pytest.approx(_dw(r, h, kind) / r, rel=1e-12, abs=0.0)


def _pairs_within(x, radius, nf=None):
    """Brute-force set of the pairs (i, j) closer than radius that row i lists: a fluid row the
    fluid j > i and every boundary particle, a boundary row (i >= nf) every fluid particle."""
    nf = len(x) if nf is None else nf
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1)
    close = d2 < radius * radius
    close[:nf, :nf] = np.triu(close[:nf, :nf], 1)
    close[nf:, nf:] = False
    return {(int(i), int(j)) for i, j in zip(*np.nonzero(close))}


def _listed(lists, x, radius):
    nbr, n_nbr = lists.args
    out = set()
    for i in range(len(x)):
        row = nbr[i, : n_nbr[i]]
        assert np.all(np.diff(row) > 0)  # ascending: sums run in index order
        out |= {(i, int(j)) for j in row if np.sum((x[i] - x[j]) ** 2) < radius * radius}
    return out


def test_neighbour_lists_equal_brute_force_and_survive_moves_below_half_the_skin():
    rng = np.random.default_rng(1)
    x = rng.uniform([-0.1, -0.1], [1.0, 0.6], size=(1500, 2))
    h, nf = 0.02, 1200
    lists = NeighbourList((-0.2, -0.2), (1.1, 0.7), h, len(x), nf)
    assert lists.update(x)
    # every particle appears exactly once in the cell order
    assert np.array_equal(np.sort(lists.grid.sorted_index), np.arange(len(x)))
    assert _listed(lists, x, lists.radius) == _pairs_within(x, lists.radius, nf)
    assert neighbour_pairs_count(x, h, *lists.args) == len(_pairs_within(x, 2 * h, nf))
    # moved by just under skin/2 (the margin of a particle at rest): no rebuild, and every pair now within 2h is still listed
    step = rng.normal(size=x.shape)
    step *= 0.499 * SKIN * h / np.linalg.norm(step, axis=1).max()
    moved = np.ascontiguousarray(x + step)
    assert not lists.update(moved)
    assert _listed(lists, moved, 2 * h) == _pairs_within(moved, 2 * h, nf)
    # ... outside points (surface points, gauges) find the fluid around them on the same grid
    points = rng.uniform([0.0, 0.0], [0.9, 0.5], size=(50, 2))
    nbr, n_nbr = lists.for_points(moved, points)
    for q, pt in enumerate(points):
        near = np.nonzero(np.sum((moved[:nf] - pt) ** 2, axis=1) < 4 * h * h)[0]
        assert set(near) <= set(nbr[q, : n_nbr[q]])
    # a move beyond skin/2 (that margin) rebuilds
    moved[0] += [0.51 * SKIN * h, 0.0]
    assert lists.update(moved)
    assert _listed(lists, moved, lists.radius) == _pairs_within(moved, lists.radius, nf)


def test_margins_follow_the_speed_and_keep_every_pair_within_2h():
    """A fast jet over slow fluid: the jet's particles keep larger margins. Each moved by just
    under its own margin (the jet by 2.5 times the slow fluid's): no rebuild, and every pair within
    2h still listed; one slow particle past its margin rebuilds."""
    rng = np.random.default_rng(3)
    x = rng.uniform([0.0, 0.0], [1.0, 0.6], size=(1500, 2))
    h, nf = 0.02, 1200
    v = np.zeros_like(x)
    jet = (x[:, 1] > 0.3) & (np.arange(len(x)) < nf)
    v[jet] = [4.0, 0.0]
    v[~jet & (np.arange(len(x)) < nf)] = [0.4, 0.0]
    lists = NeighbourList((-0.2, -0.2), (1.2, 0.8), h, len(x), nf)
    assert lists.update(x, v)
    assert lists.margin[jet].min() == pytest.approx(0.5 * FAST_SKIN * h)
    assert lists.margin[~jet].max() == pytest.approx(0.5 * SKIN * h)
    step = rng.normal(size=x.shape)
    step *= (0.999 * lists.margin / np.linalg.norm(step, axis=1))[:, None]
    step[jet] = np.abs(step[jet])  # the jet runs into the slow fluid's rows
    moved = np.ascontiguousarray(x + step)
    assert not lists.update(moved, v)
    assert _listed(lists, moved, 2 * h) == _pairs_within(moved, 2 * h, nf)
    slow = int(np.nonzero(~jet)[0][0])
    moved[slow] += [1.01 * lists.margin[slow], 0.0]
    assert lists.update(moved, v)
    assert _listed(lists, moved, 2 * h) == _pairs_within(moved, 2 * h, nf)


def test_neighbour_lists_widen_when_a_row_is_full():
    x = np.random.default_rng(2).uniform(0.0, 0.1, size=(400, 2))  # ~all within reach of each other
    lists = NeighbourList((0.0, 0.0), (0.1, 0.1), 0.05, len(x), len(x))
    lists.update(x)
    assert lists.nbr.shape[1] > 32
    assert _listed(lists, x, lists.radius) == _pairs_within(x, lists.radius)


def test_tait_equation_of_state_round_trip():
    rho0, c0 = 1000.0, 30.0
    b = rho0 * c0**2 / 7
    rho = np.array([1000.0, 1010.0, 990.0])
    p = np.empty(3)
    fk.tait_pressure(rho, rho0, b, p)
    assert p[0] == 0.0
    assert p[1] == pytest.approx(b * ((1.01) ** 7 - 1))
    # small compressions: dp/drho = c0^2
    assert p[1] / 10.0 == pytest.approx(c0**2, rel=0.05)
    # boundary particles: the inverse law, the floor, and the mass of the volume they stand for
    back, mass, rest = np.empty(3), np.empty(3), np.full(3, rho0 * 1e-4)
    fk.boundary_density_and_mass(p.copy(), rho0, b, -np.inf, True, rest, back, mass)
    assert np.allclose(back, rho, rtol=1e-12)
    assert np.allclose(mass, rho * 1e-4, rtol=1e-12)  # constant volume: m = rho V
    floored, mass = p.copy(), rest.copy()
    fk.boundary_density_and_mass(floored, rho0, b, 0.0, False, rest, back, mass)
    assert floored[2] == 0.0 and back[2] == rho0 and np.allclose(back[:2], rho[:2], rtol=1e-12)
    assert np.all(mass == rest)  # from_mass: m = rho0 V whatever the density


def _block_with_free_surface(dx=0.01, nx=20, nz=12):
    """A lattice of fluid with a free top, sides and bottom: the kernel support is truncated on
    every edge and corner, as at a free surface."""
    gx, gz = np.meshgrid((np.arange(nx) + 0.5) * dx, (np.arange(nz) + 0.5) * dx)
    x = np.ascontiguousarray(np.column_stack([gx.ravel(), gz.ravel()]))
    h = 2.0 * dx
    lists = NeighbourList((-dx, -dx), ((nx + 1) * dx, (nz + 1) * dx), h, len(x), len(x))
    lists.update(x)
    return x, h, lists


def test_renormalised_density_gradient_is_exact_for_a_linear_field_up_to_the_free_surface():
    x, h, lists = _block_with_free_surface()
    rho = 1000.0 + 30.0 * x[:, 0] - 80.0 * x[:, 1]
    m = np.full(len(x), 1000.0 * 0.01**2)
    grad = np.zeros((len(x), 2))
    fk.renormalised_gradient(len(x), x, rho.reshape(-1, 1), rho, m, h, 0, *lists.args, grad,
                             fk.rates_scratch(len(x), len(x))[1])
    # the renormalisation matrix makes the gradient exact for a linear field, corners included
    assert np.allclose(grad, [30.0, -80.0], rtol=1e-9, atol=1e-9)


def test_renormalised_diffusion_leaves_a_linear_density_alone_and_smooths_noise():
    """Antuono et al. (2010): psi_ij vanishes for a linear density field (hydrostatics), so the
    term is zero there even at the free surface; on a checkerboard perturbation it is diffusive
    (drho/dt opposite to the perturbation)."""
    x, h, lists = _block_with_free_surface()
    n = len(x)
    m = np.full(n, 1000.0 * 0.01**2)
    v, p = np.zeros((n, 2)), np.zeros(n)
    c0, delta = 20.0, 0.1

    def rates(rho):
        acc, drho, grad = np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2))
        fk.renormalised_gradient(n, x, rho.reshape(-1, 1), rho, m, h, 0, *lists.args, grad, fk.rates_scratch(n, n)[1])
        fk.fluid_rates(n, x, v, rho, p, m, h, 0, 0.0, 0.0, c0, 0.0, -9.81, *lists.args, delta, grad, 0.0, False,
                       fk.NO_WALL_NORMAL, False, fk.NO_VELOCITY_GRADIENT, acc, drho,
                       *fk.rates_scratch(n, n))
        return drho

    linear = 1000.0 + 5.0 * (0.12 - x[:, 1])
    assert np.abs(rates(linear)).max() < 1e-9 * delta * h * c0 * 1000.0 / h**2
    ix, iz = np.round(x[:, 0] / 0.01 - 0.5).astype(int), np.round(x[:, 1] / 0.01 - 0.5).astype(int)
    wiggle = np.where((ix + iz) % 2 == 0, 1.0, -1.0)
    drho = rates(linear + wiggle)
    assert np.all(drho * wiggle < 0.0)
    # the hydrostatic form (G = rho0 g / c0^2 everywhere) leaves the hydrostatic density alone...
    hydrostatic = np.zeros((n, 2))
    hydrostatic[:, 1] = -1000.0 * 9.81 / c0**2
    acc, drho_h = np.zeros((n, 2)), np.zeros(n)
    fk.fluid_rates(n, x, v, 1000.0 * (1 + 9.81 * (0.12 - x[:, 1]) / c0**2), p, m, h, 0, 0.0, 0.0, c0, 0.0, -9.81,
                   *lists.args, delta, hydrostatic, 0.0, False, fk.NO_WALL_NORMAL, False, fk.NO_VELOCITY_GRADIENT, acc,
                   drho_h, *fk.rates_scratch(n, n))
    assert np.abs(drho_h).max() < 1e-9
    # ...but not other linear densities, which the renormalised form leaves alone
    tilted = 1000.0 + 30.0 * x[:, 0]
    fk.fluid_rates(n, x, v, tilted, p, m, h, 0, 0.0, 0.0, c0, 0.0, -9.81, *lists.args, delta, hydrostatic, 0.0, False,
                   fk.NO_WALL_NORMAL, False, fk.NO_VELOCITY_GRADIENT, acc, drho_h,
                   *fk.rates_scratch(n, n))
    assert np.abs(drho_h).max() > 1e-3
    assert np.abs(rates(tilted)).max() < 1e-9 * delta * h * c0 * 1000.0 / h**2
