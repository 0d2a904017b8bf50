"""Neighbour lists: a cell grid sorted by counting sort, and per-particle Verlet lists built on it.

The one cell walk of the code is in `fill_neighbour_list`. Every pair kernel walks the
lists it builds: row i holds, in increasing index order, the particles j that were within
2h + m_i + m_j of particle i when the list was built, m the particles' margins. While no
particle has moved further than its margin since then, every pair now closer than 2h is in the
list (|x_ij| < 2h implies |x_ij(built)| < 2h + m_i + m_j), so a list serves several RK stages
and steps; kernels still test r < 2h. Margins follow the speed at the build, m_i =
clip(m_fast |v_i| / |v|max, m_rest, m_fast): every particle then takes at least m_fast / |v|max
to use its margin up, where one margin for all would last m_rest / |v|max, set by the fastest few
(a jet, a splash) while the slow bulk pays for long rows. Rows are sorted so that sums run in
index order whenever the list was built: results do not depend on when it was rebuilt
(bit-for-bit resume), nor on the margins.

Who sees whom: a fluid particle i lists the fluid particles j > i and every boundary particle
(the pair kernels take each fluid pair once, from its lower index: the other half of a row would
only be skipped); a boundary particle and an outside point (body surface points, gauges) list
every fluid particle.

The grid spans a fixed box; a particle outside it is clipped into the border cell (the distance
test stays exact, such particles only miss neighbours beyond the box; the escape diagnostic
reports them).
"""

import numpy as np
from numba import njit, prange

# pair margins m_i + m_j in units of h: two particles at rest, two at the largest speed
# (scripts/skin_scan.py, docs/performance.md)
SKIN = 0.2
FAST_SKIN = 0.5


@njit(cache=True)
def sort_into_cells(x, nf, origin_x, origin_z, cell_size, ncx, ncz, cell_of, cell_start, cursor, sorted_index, sorted_x):
    """cell_start[c]:cell_start[c+1] indexes sorted_index (and sorted_x, the positions in that
    order, so that a walk reads memory in sequence) for the fluid particles (index < nf) of cell c,
    cell_start[ncell + c]:cell_start[ncell + c + 1] for its boundary particles: a walk meets the
    fluid first and the boundary last, as rows list them. Stable: a cell lists by index."""
    n = x.shape[0]
    ncell = ncx * ncz
    for c in range(2 * ncell + 1):
        cell_start[c] = 0
    for i in range(n):
        cx = min(max(int(np.floor((x[i, 0] - origin_x) / cell_size)), 0), ncx - 1)
        cz = min(max(int(np.floor((x[i, 1] - origin_z) / cell_size)), 0), ncz - 1)
        c = cz * ncx + cx + (ncell if i >= nf else 0)
        cell_of[i] = c
        cell_start[c + 1] += 1
    for c in range(2 * ncell):
        cell_start[c + 1] += cell_start[c]
        cursor[c] = cell_start[c]
    for i in range(n):
        c = cell_of[i]
        k = cursor[c]
        sorted_index[k] = i
        sorted_x[k, 0] = x[i, 0]
        sorted_x[k, 1] = x[i, 1]
        cursor[c] += 1


@njit(parallel=True, cache=True)
def fill_neighbour_list(xq, particles, nf, reach, margin, origin_x, origin_z, cell_size, ncx, ncz,
                        cell_start, sorted_index, sorted_x, nbr, n_nbr):
    """Row q of nbr: the sources j within reach + margin[q] + margin[j] of xq[q] (an outside point
    has no margin of its own), ascending; n_nbr[q] their number.
    particles: xq are the particles themselves (q = particle index; fluid rows list the fluid
    above q and every boundary particle, boundary rows the fluid); else outside points (rows list
    the fluid). Cells are half the largest such distance wide, so the sources are in the 5 x 5 cells
    around q (fewer candidates than 3 x 3 cells of that distance: 25/4 against 9 d^2); cells c and c+1 are
    adjacent in sorted order, so each of the 5 cell rows is one range.
    Stops a row at the array's width: the caller checks n_nbr against it."""
    cap = nbr.shape[1]
    ncell = ncx * ncz
    for kq in prange(xq.shape[0]):
        # particles are visited in cell order: neighbouring queries read the same cells
        q = np.int64(kq)
        if particles:
            q = sorted_index[kq]
        px = xq[q, 0]
        pz = xq[q, 1]
        above = q if (particles and q < nf) else -1  # sources j > above
        reach_q = reach + (margin[q] if particles else 0.0)
        cx = min(max(int(np.floor((px - origin_x) / cell_size)), 0), ncx - 1)
        cz = min(max(int(np.floor((pz - origin_z) / cell_size)), 0), ncz - 1)
        # the fluid's cells, then (fluid rows only) the boundary's: rows come out nearly sorted
        # where the fluid is stored in cell order (solver.FluidSystem.reorder_fluid)
        w = 0
        for part in range(1 + int(particles and q < nf)):
            for gz in range(max(cz - 2, 0), min(cz + 3, ncz)):
                if w == cap:
                    break
                row = gz * ncx + part * ncell
                for k in range(cell_start[row + max(cx - 2, 0)], cell_start[row + min(cx + 3, ncx)]):
                    dx = px - sorted_x[k, 0]
                    dz = pz - sorted_x[k, 1]
                    j = sorted_index[k]
                    r = reach_q + margin[j]
                    # branch-free append: always write, advance only on a hit
                    nbr[q, w] = j
                    w += int(dx * dx + dz * dz < r * r and j > above)
                    if w == cap:
                        break
        n_nbr[q] = w
        # insertion sort (rows are short): the summation order is the index order
        for a in range(1, w):
            v = nbr[q, a]
            b = a - 1
            while b >= 0 and nbr[q, b] > v:
                nbr[q, b + 1] = nbr[q, b]
                b -= 1
            nbr[q, b + 1] = v


@njit(parallel=True, cache=True)
def margins_used_up(x, x_ref, margin):
    """Whether some particle has moved further than its margin: |x_i - x_ref_i| > margin_i."""
    worst = -1.0
    for i in prange(x.shape[0]):
        dx = x[i, 0] - x_ref[i, 0]
        dz = x[i, 1] - x_ref[i, 1]
        worst = max(worst, dx * dx + dz * dz - margin[i] * margin[i])
    return worst > 0.0


@njit(parallel=True, cache=True)
def speed_margins(v, rest, fast, margin):
    """margin_i = clip(fast |v_i| / |v|max, rest, fast) (module docstring); rest where a speed is
    not finite (the health checks stop such a run)."""
    vmax2 = 0.0
    for i in prange(v.shape[0]):
        vmax2 = max(vmax2, v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1])
    scale = fast / np.sqrt(vmax2) if 0.0 < vmax2 < np.inf else 0.0
    for i in prange(v.shape[0]):
        m = scale * np.sqrt(v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1])
        margin[i] = min(m, fast) if m > rest else rest


class CellGrid:
    """A fixed grid over the scene's box with preallocated cell-list arrays (fluid particles are
    0..n_fluid-1, the boundary's after them)."""

    def __init__(self, lower, upper, cell_size, n_particles, n_fluid):
        self.origin = (float(lower[0]), float(lower[1]))
        self.cell_size = float(cell_size)
        self.nf = int(n_fluid)
        self.ncx = max(1, int(np.ceil((upper[0] - lower[0]) / cell_size)))
        self.ncz = max(1, int(np.ceil((upper[1] - lower[1]) / cell_size)))
        self.cell_of = np.empty(n_particles, np.int64)
        self.cell_start = np.zeros(2 * self.ncx * self.ncz + 1, np.int64)
        self.cursor = np.zeros(2 * self.ncx * self.ncz, np.int64)
        self.sorted_index = np.empty(n_particles, np.int64)
        self.sorted_x = np.empty((n_particles, 2))

    def update(self, x):
        sort_into_cells(x, self.nf, self.origin[0], self.origin[1], self.cell_size, self.ncx, self.ncz,
                        self.cell_of, self.cell_start, self.cursor, self.sorted_index, self.sorted_x)

    def order(self, x) -> np.ndarray:
        """The permutation that lists points x cell by cell (row-major cells, stably), with
        buffers of its own: the grid's sort is left as it is."""
        n = len(x)
        order = np.empty(n, np.int64)
        sort_into_cells(x, n, self.origin[0], self.origin[1], self.cell_size, self.ncx, self.ncz, np.empty(n, np.int64),
                        np.zeros_like(self.cell_start), np.zeros_like(self.cursor), order, np.empty((n, 2)))
        return order

    @property
    def args(self):
        """The grid in fill_neighbour_list's argument order."""
        return (self.origin[0], self.origin[1], self.cell_size, self.ncx, self.ncz,
                self.cell_start, self.sorted_index, self.sorted_x)


class NeighbourList:
    """Verlet lists of all particles with margins by speed (module docstring), rebuilt when a
    particle has moved further than its margin since the last build."""

    def __init__(self, lower, upper, h, n_particles, n_fluid, skin=None, fast_skin=None):
        self.h, self.nf = float(h), int(n_fluid)
        self.rest_margin = 0.5 * (SKIN if skin is None else skin) * self.h
        self.fast_margin = max(self.rest_margin, 0.5 * (FAST_SKIN if fast_skin is None else fast_skin) * self.h)
        self.radius = 2.0 * self.h + 2.0 * self.rest_margin  # the list radius of two particles at rest
        # 5 x 5 cells of half the largest list radius reach it (and an outside point, listing the
        # sources within 2h + m_j of their built positions, finds every source now within 2h)
        self.grid = CellGrid(lower, upper, self.h + self.fast_margin, n_particles, n_fluid)
        self.x_built = np.empty((n_particles, 2))
        self.margin = np.full(n_particles, self.rest_margin)
        self.nbr = np.empty((n_particles, 32), np.int32)
        self.n_nbr = np.zeros(n_particles, np.int64)
        self.valid = False
        self.n_builds = 0

    def update(self, x, v=None) -> bool:
        """Rebuild if the lists may miss a pair, with margins by the speeds v (none: at rest); True if rebuilt."""
        if self.valid and not margins_used_up(x, self.x_built, self.margin):
            return False
        if v is None:
            self.margin[:] = self.rest_margin
        else:
            speed_margins(v, self.rest_margin, self.fast_margin, self.margin)
        self.grid.update(x)
        self.nbr, self.n_nbr = self._fill(x, True, self.nbr, self.n_nbr)
        self.x_built[...] = x
        self.valid = True
        self.n_builds += 1
        return True

    def for_points(self, x, points, v=None):
        """(nbr, n_nbr) of outside points against the fluid of particles at x (moving at v)."""
        self.update(x, v)
        points = np.ascontiguousarray(points, dtype=np.float64)
        return self._fill(points, False, np.empty((len(points), self.nbr.shape[1]), np.int32),
                          np.zeros(len(points), np.int64))

    def _fill(self, xq, particles, nbr, n_nbr):
        while True:
            fill_neighbour_list(xq, particles, self.nf, 2.0 * self.h, self.margin, *self.grid.args, nbr, n_nbr)
            if len(n_nbr) == 0 or n_nbr.max() < nbr.shape[1]:
                return nbr, n_nbr
            nbr = np.empty((len(xq), 2 * nbr.shape[1]), np.int32)  # a row was full: widen, refill

    @property
    def args(self):
        """The lists in pair-kernel argument order."""
        return self.nbr, self.n_nbr


@njit(parallel=True, cache=True)
def neighbour_pairs_count(x, h, nbr, n_nbr):
    """Number of listed pairs (i, j) closer than 2h (for tests and statistics)."""
    total = 0
    r2max = 4.0 * h * h
    for i in prange(n_nbr.shape[0]):
        c = 0
        for k in range(n_nbr[i]):
            j = nbr[i, k]
            dx = x[i, 0] - x[j, 0]
            dz = x[i, 1] - x[j, 1]
            if dx * dx + dz * dz < r2max:
                c += 1
        total += c
    return total
