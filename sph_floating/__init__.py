"""sph_floating: 2D WCSPH of free-surface water with floating rigid bodies."""

import os

# numba's kernels own the cores. OpenBLAS worker threads, woken by a BLAS call in the time loop,
# busy-wait afterwards and take cores from them: `sphfloat run` of a dam break was 54 % slower
# than the same steps without such calls (scripts/bench.py). Set before numpy loads its BLAS;
# a user's own setting wins.
for _var in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

__version__ = "0.1.0"
