"""Fluid rates of change and the boundary pressure, over the neighbour lists of kernels/neighbours.py.

Particles 0..nf-1 are fluid, nf..n-1 boundary (tank walls, piston, bodies). Boundary
particles carry the velocity and acceleration of the wall they belong to. Every pair loop is
`for k in range(n_nbr[i]): j = nbr[i, k]` with the distance test r < 2h (lists reach 2h + skin).
A fluid row lists the fluid above i, then the walls; a boundary row lists the fluid.
"""

import numba
import numpy as np
from numba import njit, prange

from .smoothing import kernel_gradient_factor, kernel_w


@njit(parallel=True, cache=True)
def tait_pressure(rho, rho0, b, p):
    """Tait equation of state, gamma = 7: p = B ((rho / rho0)^7 - 1), B = rho0 c0^2 / 7."""
    for i in prange(rho.shape[0]):
        r = rho[i] / rho0
        r2 = r * r
        p[i] = b * (r2 * r2 * r2 * r - 1.0)


@njit(parallel=True, cache=True)
def boundary_density_and_mass(p, rho0, b, p_floor, constant_volume, rest_mass, rho, m):
    """What the fluid sees of boundary particles of rest mass m0 = rho0 V, from their extrapolated
    pressure p (in place):
        p   = max(p, p_floor)                 (p_floor = 0: a wall never pulls)
        rho = rho0 (1 + p / B)^(1/7)          (inverse Tait; the base floored so tension stays finite)
        m   = m0 rho / rho0 with constant_volume (the volume stays V, Adami, Hu & Adams 2012); else m
              is left as it is, m0 (the volume m / rho shrinks as the pressure rises: under a 0.3 m
              column at c0 = 24 m/s the floor's push falls 0.5 % short, 13 % of g down on the bottom row)"""
    for i in prange(p.shape[0]):
        p[i] = max(p[i], p_floor)
        rho[i] = rho0 * max(1.0 + p[i] / b, 1e-7) ** (1.0 / 7.0)
        if constant_volume:
            m[i] = rest_mass[i] * rho[i] / rho0


@njit(inline="always", cache=True)
def _fluid_sums(row, px, pz, nbr, n_nbr, x, rho, p, h, kernel):
    """Kernel sums over the fluid listed in row `row` around (px, pz): sum W, sum p W,
    sum rho (x_t - x_f) W (the rows of boundary particles and outside points list fluid only)."""
    r2max = 4.0 * h * h
    wsum = 0.0
    pw = 0.0
    rwx = 0.0
    rwz = 0.0
    for k in range(n_nbr[row]):
        j = nbr[row, k]
        dx = px - x[j, 0]
        dz = pz - x[j, 1]
        r2 = dx * dx + dz * dz
        if r2 >= r2max:
            continue
        w = kernel_w(np.sqrt(r2), h, kernel)
        wsum += w
        pw += p[j] * w
        rwx += rho[j] * dx * w
        rwz += rho[j] * dz * w
    return wsum, pw, rwx, rwz


@njit(parallel=True, cache=True)
def extrapolate_pressure(tx, ta, row0, nbr, n_nbr, x, rho, p, h, kernel, gx, gz, out_p, out_wsum):
    """Pressure at target points (boundary particles, body surface points) from the fluid
    (Adami, Hu & Adams 2012):
        p_t = [sum_f p_f W_tf + (g - a_t) . sum_f rho_f (x_t - x_f) W_tf] / sum_f W_tf
    The (g - a_t) term carries hydrostatics and the wall's acceleration. No fluid neighbour: 0.
    Target t's neighbours are row row0 + t of the lists."""
    for t in prange(tx.shape[0]):
        wsum, pw, rwx, rwz = _fluid_sums(row0 + t, tx[t, 0], tx[t, 1], nbr, n_nbr, x, rho, p, h, kernel)
        out_wsum[t] = wsum
        if wsum > 0.0:
            out_p[t] = (pw + (gx - ta[t, 0]) * rwx + (gz - ta[t, 1]) * rwz) / wsum
        else:
            out_p[t] = 0.0


@njit(parallel=True, cache=True)
def _pressure_over_density2(p, rho, out):
    for i in prange(p.shape[0]):
        out[i] = p[i] / (rho[i] * rho[i])


def rates_scratch(nf, n_particles, n_columns=7):
    """The scratch arrays of the pair loops: p / rho^2 per particle, and one (nf, n_columns)
    partial-sum block per thread (the chunks of fluid_rates need 3 columns, renormalised_gradient
    5 for the density, 7 for the velocity)."""
    return np.zeros(n_particles), np.zeros((numba.get_num_threads(), nf, n_columns))


NO_GRADIENT = np.zeros((1, 2))  # fluid_rates' grad when delta = 0
NO_VELOCITY_GRADIENT = np.zeros((1, 4))  # fluid_rates' grad_v without reconstruction
NO_WALL_NORMAL = np.zeros((1, 2))  # fluid_rates' wall_normal unless wall_damping = 1
# fluid_rates' and wall_reaction's wall_damping, from numerics.wall_dissipation
WALL_DAMPING = {"none": 0, "mirrored": 1, "wall_velocity": 2}


@njit(inline="always", cache=True)
def _wall_dissipation(vx, vz, nx, nz, dx, dz, r2, rho_i, rho_j, h, visc, eta, c0, mirrored):
    """Pi_ij of a fluid-wall pair (fluid i, wall j; v = v_i - v_j, n = n_i, (dx, dz) = x_ij) on the
    free-slip mirror velocity, v_ij* . x_ij = 2 (v . n)(n . x_ij) (mirrored), or on the wall
    particle's own velocity, v . x_ij; 0 unless the pair closes."""
    if mirrored:
        vg = 2.0 * (vx * nx + vz * nz) * (nx * dx + nz * dz)
    else:
        vg = vx * dx + vz * dz
    if vg >= 0.0:
        return 0.0
    rho_ij = 0.5 * (rho_i + rho_j)
    if eta > 0.0:
        du = -vg / max(np.sqrt(r2), 1e-12 * h)
        return rho_ij * min(eta * du, c0) * du / (rho_i * rho_j)
    return -visc * vg / ((r2 + 0.01 * h * h) * rho_ij)


@njit(parallel=True, cache=True)
def _sum_chunks(partial, nf, n_columns):
    """partial[0, i, k] = sum over chunks c of partial[c, i, k] (k < n_columns), in chunk order."""
    for i in prange(nf):
        for k in range(n_columns):
            total = partial[0, i, k]
            for c in range(1, partial.shape[0]):
                total += partial[c, i, k]
            partial[0, i, k] = total


@njit(parallel=True, cache=True)
def fluid_rates(nf, x, v, rho, p, m, h, kernel, alpha, eta, c0, gx, gz, nbr, n_nbr, delta, grad, wall_floor,
                wall_damping, wall_normal, reconstruct, grad_v, acc, drho, p_over_rho2, partial):
    """Weakly-compressible Euler equations, symmetric SPH form, F_ij = dW/dr / r (grad_i W_ij = F_ij x_ij):
        dv_i/dt   = g - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) F_ij x_ij
        drho_i/dt = sum_j m_j v_ij . x_ij F_ij  [+ delta h c0 sum_j psi_ij . x_ij F_ij V_j]
    Pi_ij acts on approaching fluid pairs (on wall pairs only with wall_damping, below). With eta = 0 it is Monaghan's
        Pi_ij = -alpha c0 mu_ij / rho_ij,  mu_ij = h v_ij . x_ij / (r^2 + 0.01 h^2);
    with eta > 0 the dissipation of the low-dissipation Riemann solver (Zhang, Hu & Adams 2017):
        Pi_ij = 2 P_d / (rho_i rho_j),  P_d = rho_ij beta dU / 2,  beta = min(eta dU, c0),
    dU = -v_ij . x_ij / r the speed at which the pair closes (P_d grows as dU^2 for slow approaches,
    so gravity waves and particle noise see little of it; an impact sees the acoustic rho c0 dU / 2).
    rho_ij is the pair's mean density. Against a wall the pair uses max(p_i / rho_i^2, wall_floor):
    wall_floor = 0, walls repel or do nothing, never attract; -inf, walls carry tension too (walls
    get no rates).
    wall_damping (WALL_DAMPING): 0, wall pairs are not damped (free slip); 2, they are damped as
    fluid pairs, with the wall particle's own velocity (the slide along the wall too: the walls of
    Monaghan's and of PySPH's WCSPH); 1, they are damped with the wall particle's velocity replaced by
    the free-slip mirror of i's, v_j* = v_i - 2 ((v_i - v_j) . n_i) n_i: the pair closes at the
    normal approach only, v_ij* . x_ij = 2 ((v_i - v_j) . n_i)(n_i . x_ij), so sliding along a wall
    is not resisted, approaching it is, also at zero pressure (where a clipped wall does not push).
    n_i = -sum_w F_iw x_iw / |.|, the direction away from the walls in i's support, is kept in
    wall_normal (nf x 2; zero without wall neighbours) for the walls' reaction
    (wall_reaction); wall_normal is touched only with wall_damping = 1.
    reconstruct: a fluid pair's dissipation acts on the approach that the particles' linear
    velocity fields do not explain (grad_v, renormalised_gradient of the velocity; Christensen 1990, Frontiere, Raskin
    & Owen 2017): each side's velocity is carried to the pair's midpoint, v_i - G_i x_ij / 2 and
    v_j + G_j x_ij / 2, with q_i = x_ij . G_i x_ij and the van Leer limiter phi = 4 q_i q_j / (q_i + q_j)^2
    (0 where the two disagree in sign), so the pair closes at
        w_ij = v_ij . x_ij - phi (q_i + q_j) / 2,
    and Pi_ij takes min(v_ij . x_ij, 0) <= max(min(v_ij . x_ij, 0), min(w_ij, 0)) <= 0 in place of
    min(v_ij . x_ij, 0): no more than without it, never on a receding pair (it stays dissipative), and
    zero on a linear velocity field (a smooth flow: gravity waves), while particle noise, whose
    gradient is not its jump, is damped in full.
    delta-SPH (delta > 0): psi_ij = 2 (rho_j - rho_i) x_ji / r^2 - (G_i + G_j), zero on a density
    field that is linear with gradient G: G = rho0 g / c0^2 everywhere ('hydrostatic': Molteni &
    Colagrossi 2009 without the hydrostatic part, Fourtakas et al. 2019) or the renormalised
    gradient ('renormalised': Antuono et al. 2010; renormalised_gradient). Wall particles
    take part with the density of their extrapolated pressure and G_j = G_i: diffusion between
    fluid particles only would pull the fluid's density at a wall toward the interior's, lowering
    the pressure a body feels (the free-fall wedge then lost 25 % too little speed, docs/schemes.md).
    Each fluid pair is evaluated once, from its lower index: i takes its part, j the opposite
    (momentum and mass exchange are antisymmetric). Chunk c of the particles accumulates into
    partial[c], summed in chunk order, so sums do not depend on scheduling.
    Scratch: p_over_rho2 (one per particle), partial (rates_scratch)."""
    _pressure_over_density2(p, rho, p_over_rho2)
    n_chunks = partial.shape[0]
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    visc, eps2 = alpha * c0 * h, 0.01 * h * h
    riemann = eta > 0.0
    diffuse = delta > 0.0
    dcoef = delta * h * c0
    for c in prange(n_chunks):
        own = partial[c]
        own[:, :3] = 0.0
        within = np.empty(nbr.shape[1], np.int64)
        sep = np.empty((nbr.shape[1], 3))
        for i in range(c * nf // n_chunks, (c + 1) * nf // n_chunks):
            px, pz, vix, viz = x[i, 0], x[i, 1], v[i, 0], v[i, 1]
            rho_i, pr_i, m_i = rho[i], p_over_rho2[i], m[i]
            ax = 0.0
            az = 0.0
            dr = 0.0
            nwx = 0.0
            nwz = 0.0
            if wall_damping == 1:
                # the wall particles end the row (ascending indices, boundary after fluid)
                k = n_nbr[i] - 1
                while k >= 0 and nbr[i, k] >= nf:
                    j = nbr[i, k]
                    dx = px - x[j, 0]
                    dz = pz - x[j, 1]
                    r2 = dx * dx + dz * dz
                    if r2 < r2max:
                        f = kernel_gradient_factor(np.sqrt(r2), inv_h, kernel)
                        nwx -= f * dx
                        nwz -= f * dz
                    k -= 1
                nn = np.sqrt(nwx * nwx + nwz * nwz)
                if nn > 0.0:
                    nwx /= nn
                    nwz /= nn
                wall_normal[i, 0] = nwx
                wall_normal[i, 1] = nwz
            # the row holds j > i only (j < i was done from row j); the pairs within 2h are
            # gathered first without a branch, so the pair loop below runs over them only
            n_in = 0
            for k in range(n_nbr[i]):
                j = nbr[i, k]
                dx = px - x[j, 0]
                dz = pz - x[j, 1]
                r2 = dx * dx + dz * dz
                within[n_in] = j
                sep[n_in, 0] = dx
                sep[n_in, 1] = dz
                sep[n_in, 2] = r2
                n_in += np.int64(r2 < r2max)
            for q in range(n_in):
                j = within[q]
                dx = sep[q, 0]
                dz = sep[q, 1]
                r2 = sep[q, 2]
                r = np.sqrt(r2)
                f = kernel_gradient_factor(r, inv_h, kernel)
                vdotr = (vix - v[j, 0]) * dx + (viz - v[j, 1]) * dz
                vf = vdotr * f
                m_j = m[j]
                if j >= nf:
                    # fluid-wall pair: with wall_floor = 0 a particle in tension is not drawn to the wall
                    cf = (max(pr_i, wall_floor) + p_over_rho2[j]) * f
                    if wall_damping > 0:
                        cf += _wall_dissipation(vix - v[j, 0], viz - v[j, 1], nwx, nwz, dx, dz, r2, rho_i, rho[j],
                                                h, visc, eta, c0, wall_damping == 1) * f
                    ax -= m_j * cf * dx
                    az -= m_j * cf * dz
                    dr += m_j * vf
                    if diffuse:
                        d = -(2.0 * (rho[j] - rho_i) + 2.0 * (grad[i, 0] * dx + grad[i, 1] * dz)) * f * dcoef
                        dr += d * m_j / rho[j]
                    continue
                # dissipation on approaching pairs only: min(v_ij . x_ij, 0)
                closing = min(vdotr, 0.0)
                if reconstruct:
                    q_i = grad_v[i, 0] * dx * dx + (grad_v[i, 1] + grad_v[i, 2]) * dx * dz + grad_v[i, 3] * dz * dz
                    q_j = grad_v[j, 0] * dx * dx + (grad_v[j, 1] + grad_v[j, 2]) * dx * dz + grad_v[j, 3] * dz * dz
                    qs = q_i + q_j
                    phi = max(4.0 * q_i * q_j, 0.0) / (qs * qs) if qs != 0.0 else 0.0
                    closing = max(closing, min(vdotr - 0.5 * phi * qs, 0.0))
                if riemann:
                    du = -closing / max(r, 1e-12 * h)
                    coef = pr_i + p_over_rho2[j] + 0.5 * (rho_i + rho[j]) * min(eta * du, c0) * du / (rho_i * rho[j])
                else:
                    coef = pr_i + p_over_rho2[j] - visc * closing / ((r2 + eps2) * 0.5 * (rho_i + rho[j]))
                cf = coef * f
                ax -= m_j * cf * dx
                az -= m_j * cf * dz
                dr += m_j * vf
                own[j, 0] += m_i * cf * dx
                own[j, 1] += m_i * cf * dz
                own[j, 2] += m_i * vf
                if diffuse:
                    # psi_ij . x_ij F = -F [2 (rho_j - rho_i) + (G_i + G_j) . x_ij]; for j the same with
                    # the opposite sign and V_i
                    d = -(2.0 * (rho[j] - rho_i) + (grad[i, 0] + grad[j, 0]) * dx
                          + (grad[i, 1] + grad[j, 1]) * dz) * f * dcoef
                    dr += d * m_j / rho[j]
                    own[j, 2] -= d * m_i / rho_i
            own[i, 0] += ax
            own[i, 1] += az
            own[i, 2] += dr
    _sum_chunks(partial, nf, 3)
    for i in prange(nf):
        acc[i, 0] = partial[0, i, 0] + gx
        acc[i, 1] = partial[0, i, 1] + gz
        drho[i] = partial[0, i, 2]


@njit(parallel=True, cache=True)
def renormalised_gradient(nf, x, field, rho, m, h, kernel, nbr, n_nbr, grad, partial):
    """Renormalised gradient of one or two fields over the fluid (Randles & Libersky 1996):
        <grad f>_i = L_i sum_j (f_j - f_i) grad_i W_ij V_j,
        L_i = [sum_j (x_j - x_i) (x) grad_i W_ij V_j]^-1,
    exact for a linear field also where the kernel support is truncated (free surface). Walls are
    left out (the density of their extrapolated pressure, the velocity of a free-slip wall, are not
    the fluid's). field: (n, c), c = 1 (the density: grad is (nf, 2)) or 2 (the velocity: grad is
    (nf, 4), (du/dx, du/dz, dw/dx, dw/dz)). Where det L^-1 <= 0.01 (isolated particles) the
    gradient is set to zero.
    Each fluid pair once, as in fluid_rates: with grad_i W_ij = F x_ij, the pair gives
    i: -x_ij (x) x_ij F V_j and (f_j - f_i) F x_ij V_j; j the same with V_i.
    partial: (n_chunks, nf, >= 3 + 2 c) scratch (rates_scratch), columns A_xx, A_xz, A_zz, then
    s_x, s_z per field."""
    n_chunks = partial.shape[0]
    n_fields = field.shape[1]
    n_columns = 3 + 2 * n_fields
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    for c in prange(n_chunks):
        own = partial[c]
        own[:, :n_columns] = 0.0
        for i in range(c * nf // n_chunks, (c + 1) * nf // n_chunks):
            px, pz = x[i, 0], x[i, 1]
            v_i = m[i] / rho[i]
            axx = 0.0
            axz = 0.0
            azz = 0.0
            s0x = 0.0
            s0z = 0.0
            s1x = 0.0
            s1z = 0.0
            for k in range(n_nbr[i]):
                j = nbr[i, k]
                if j >= nf:
                    break  # the walls end the row (which holds j > i only: j < i was done from row j)
                dx = px - x[j, 0]
                dz = pz - x[j, 1]
                r2 = dx * dx + dz * dz
                if r2 >= r2max:
                    continue
                f = kernel_gradient_factor(np.sqrt(r2), inv_h, kernel)
                v_j = m[j] / rho[j]
                gxx, gxz, gzz = dx * dx * f, dx * dz * f, dz * dz * f
                axx -= gxx * v_j
                axz -= gxz * v_j
                azz -= gzz * v_j
                own[j, 0] -= gxx * v_i
                own[j, 1] -= gxz * v_i
                own[j, 2] -= gzz * v_i
                d = (field[j, 0] - field[i, 0]) * f
                s0x += d * dx * v_j
                s0z += d * dz * v_j
                own[j, 3] += d * dx * v_i
                own[j, 4] += d * dz * v_i
                if n_fields == 2:
                    d = (field[j, 1] - field[i, 1]) * f
                    s1x += d * dx * v_j
                    s1z += d * dz * v_j
                    own[j, 5] += d * dx * v_i
                    own[j, 6] += d * dz * v_i
            own[i, 0] += axx
            own[i, 1] += axz
            own[i, 2] += azz
            own[i, 3] += s0x
            own[i, 4] += s0z
            if n_fields == 2:
                own[i, 5] += s1x
                own[i, 6] += s1z
    _sum_chunks(partial, nf, n_columns)
    for i in prange(nf):
        axx, axz, azz = partial[0, i, 0], partial[0, i, 1], partial[0, i, 2]
        det = axx * azz - axz * axz
        # det = 1 in full support, 0.33 at a flat free surface, 0.09 at a lattice corner, ~0.003 for
        # three particles in a clump: below 0.01 the inverse is mostly noise
        for a in range(n_fields):
            if det > 0.01:
                sx, sz = partial[0, i, 3 + 2 * a], partial[0, i, 4 + 2 * a]
                grad[i, 2 * a] = (azz * sx - axz * sz) / det
                grad[i, 2 * a + 1] = (-axz * sx + axx * sz) / det
            else:
                grad[i, 2 * a] = 0.0
                grad[i, 2 * a + 1] = 0.0


@njit(parallel=True, cache=True)
def rk_stage(out, y0, dydt, a, b, dt):
    """One Shu-Osher stage in place, on flat arrays: out = a * y0 + b * (out + dt * dydt)."""
    for k in prange(out.shape[0]):
        out[k] = a * y0[k] + b * (out[k] + dt * dydt[k])


@njit(cache=True)
def rk_stage_serial(out, y0, dydt, a, b, dt):
    """rk_stage for small arrays (body states), where a parallel launch costs more than the work."""
    for k in range(out.shape[0]):
        out[k] = a * y0[k] + b * (out[k] + dt * dydt[k])


@njit(parallel=True, cache=True)
def max_norm(vec):
    """max_i |vec_i| over rows of an (n, 2) array."""
    best = 0.0
    for i in prange(vec.shape[0]):
        s = vec[i, 0] * vec[i, 0] + vec[i, 1] * vec[i, 1]
        best = max(best, s)
    return np.sqrt(best)


@njit(parallel=True, cache=True)
def max_abs_deviation(rho, rho0):
    """max_i |rho_i / rho0 - 1|."""
    best = 0.0
    for i in prange(rho.shape[0]):
        best = max(best, abs(rho[i] / rho0 - 1.0))
    return best


@njit(parallel=True, cache=True)
def kinetic_energy(v, m):
    e = 0.0
    for i in prange(v.shape[0]):
        e += 0.5 * m[i] * (v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1])
    return e


@njit(parallel=True, cache=True)
def mass_moment_z(x, m):
    """sum_i m_i z_i (a numba reduction, not numpy's BLAS dot: sph_floating/__init__.py)."""
    s = 0.0
    for i in prange(x.shape[0]):
        s += m[i] * x[i, 1]
    return s


@njit(parallel=True, cache=True)
def count_nonfinite(a):
    n = 0
    for k in prange(a.shape[0]):
        if not np.isfinite(a[k]):
            n += 1
    return n


@njit(parallel=True, cache=True)
def extrapolation_terms(tx, row0, nbr, n_nbr, x, rho, p, h, kernel, gx, gz, wsum_floor, out_p0, out_r, out_wsum):
    """The two parts of the wall pressure at target points, split so that a body's acceleration
    can be treated implicitly:  p_t = p0_t - a_t . R_t  with
        S_t  = max(sum_f W_tf, wsum_floor)
        p0_t = [sum_f p_f W_tf + g . sum_f rho_f (x_t - x_f) W_tf] / S_t
        R_t  = sum_f rho_f (x_t - x_f) W_tf / S_t
    wsum_floor = 0: Shepard's mean; 1 / (2 dx^2), a fully wetted wall's sum: support left empty
    by the fluid counts as air at p = 0 (target t: row row0 + t of the lists)."""
    for t in prange(tx.shape[0]):
        wsum, pw, rwx, rwz = _fluid_sums(row0 + t, tx[t, 0], tx[t, 1], nbr, n_nbr, x, rho, p, h, kernel)
        out_wsum[t] = wsum
        if wsum > 0.0:
            s = max(wsum, wsum_floor)
            out_r[t, 0] = rwx / s
            out_r[t, 1] = rwz / s
            out_p0[t] = (pw + gx * rwx + gz * rwz) / s
        else:
            out_r[t, 0] = 0.0
            out_r[t, 1] = 0.0
            out_p0[t] = 0.0


@njit(parallel=True, cache=True)
def wall_reaction(start, stop, nf, x, v, rho, p, m, h, kernel, wall_floor, with_pressure, wall_damping, alpha, eta, c0,
                  wall_normal, nbr, n_nbr, out):
    """The force that the fluid's wall pairs of fluid_rates put on boundary particles start..stop-1
    (the reaction of what the fluid feels from them; F_ij = dW/dr / r; boundary rows list fluid only):
        f_j = sum_i m_i m_j ([max(p_i / rho_i^2, wall_floor) + p_j / rho_j^2] + Pi*_ij) F_ij (x_i - x_j)
    with_pressure: the pressure pairs (the bracket). Over a body's particles they are the load that
    conserves momentum with the fluid; the body is loaded by its surface pressure instead (the
    paper's method), so the two compare a load with what the fluid gave.
    wall_damping > 0: the wall dissipation Pi*_ij of fluid_rates' wall_damping (1: mirrored, with the
    fluid particle's n_i of that evaluation, fluid_rates' wall_normal; 2: on the wall's velocity). A
    body adds this part to its surface-pressure load, so that the fluid and the body exchange its
    momentum."""
    r2max = 4.0 * h * h
    inv_h = 1.0 / h
    visc = alpha * c0 * h
    mirrored = wall_damping == 1
    for j in prange(start, stop):
        fx = 0.0
        fz = 0.0
        pr_j = p[j] / (rho[j] * rho[j])
        for k in range(n_nbr[j]):
            i = nbr[j, k]
            dx = x[i, 0] - x[j, 0]
            dz = x[i, 1] - x[j, 1]
            r2 = dx * dx + dz * dz
            if r2 >= r2max:
                continue
            coef = 0.0
            if with_pressure:
                coef += max(p[i] / (rho[i] * rho[i]), wall_floor) + pr_j
            if wall_damping > 0:
                nx = wall_normal[i, 0] if mirrored else 0.0  # wall_normal is (nf, 2) only when mirrored
                nz = wall_normal[i, 1] if mirrored else 0.0
                coef += _wall_dissipation(v[i, 0] - v[j, 0], v[i, 1] - v[j, 1], nx, nz, dx, dz, r2, rho[i], rho[j], h,
                                          visc, eta, c0, mirrored)
            cf = m[i] * coef * kernel_gradient_factor(np.sqrt(r2), inv_h, kernel)
            fx += cf * dx
            fz += cf * dz
        out[j - start, 0] = m[j] * fx
        out[j - start, 1] = m[j] * fz
