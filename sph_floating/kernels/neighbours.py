"""Cell-linked list by counting sort: cells of size 2h, neighbours are in the 3x3 block.

The grid spans a fixed box; a particle outside it is clipped into the border cell (the
distance test stays exact, such particles only miss neighbours beyond the box; the
escape diagnostic reports them).
"""

import numpy as np
from numba import njit


@njit(cache=True)
def build_cell_list(x, origin_x, origin_z, cell_size, ncx, ncz, cell_of, cell_start, cursor, sorted_index):
    """cell_start[c]:cell_start[c+1] indexes sorted_index for the particles of cell c."""
    n = x.shape[0]
    ncell = ncx * ncz
    for c in range(ncell + 1):
        cell_start[c] = 0
    for i in range(n):
        cx = min(max(int(np.floor((x[i, 0] - origin_x) / cell_size)), 0), ncx - 1)
        cz = min(max(int(np.floor((x[i, 1] - origin_z) / cell_size)), 0), ncz - 1)
        c = cz * ncx + cx
        cell_of[i] = c
        cell_start[c + 1] += 1
    for c in range(ncell):
        cell_start[c + 1] += cell_start[c]
        cursor[c] = cell_start[c]
    for i in range(n):
        c = cell_of[i]
        sorted_index[cursor[c]] = i
        cursor[c] += 1


class CellGrid:
    """A fixed grid over the scene's box with preallocated cell-list arrays."""

    def __init__(self, lower, upper, cell_size, n_particles):
        self.origin = (float(lower[0]), float(lower[1]))
        self.cell_size = float(cell_size)
        self.ncx = max(1, int(np.ceil((upper[0] - lower[0]) / cell_size)))
        self.ncz = max(1, int(np.ceil((upper[1] - lower[1]) / cell_size)))
        self.cell_of = np.empty(n_particles, np.int64)
        self.cell_start = np.zeros(self.ncx * self.ncz + 1, np.int64)
        self.cursor = np.zeros(self.ncx * self.ncz, np.int64)
        self.sorted_index = np.empty(n_particles, np.int64)

    def update(self, x):
        build_cell_list(x, self.origin[0], self.origin[1], self.cell_size, self.ncx, self.ncz,
                        self.cell_of, self.cell_start, self.cursor, self.sorted_index)

    @property
    def args(self):
        """The arrays and sizes a neighbour loop needs, in kernel-argument order."""
        return (self.origin[0], self.origin[1], self.cell_size, self.ncx, self.ncz,
                self.cell_start, self.sorted_index)


@njit(cache=True)
def neighbour_pairs_count(x, h, origin_x, origin_z, cell_size, ncx, ncz, cell_start, sorted_index):
    """Number of ordered pairs (i, j), i != j, closer than 2h (for tests and statistics)."""
    n = x.shape[0]
    total = 0
    r2max = 4.0 * h * h
    for i in range(n):
        cx = min(max(int(np.floor((x[i, 0] - origin_x) / cell_size)), 0), ncx - 1)
        cz = min(max(int(np.floor((x[i, 1] - origin_z) / cell_size)), 0), ncz - 1)
        for gz in range(max(cz - 1, 0), min(cz + 2, ncz)):
            for gx in range(max(cx - 1, 0), min(cx + 2, ncx)):
                c = gz * ncx + gx
                for k in range(cell_start[c], cell_start[c + 1]):
                    j = sorted_index[k]
                    if j == i:
                        continue
                    dx = x[i, 0] - x[j, 0]
                    dz = x[i, 1] - x[j, 1]
                    if dx * dx + dz * dz < r2max:
                        total += 1
    return total
