"""Numba kernels: pure functions over flat float64 arrays, parallel and cached."""
