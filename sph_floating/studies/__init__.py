"""Studies: what runs many simulations and collects their summaries.

convergence  a case at several dx, its reference error against wall time (`sphfloat convergence`)
sweep        a grid of overrides, run by local processes or a Dask cluster (`sphfloat sweep`)
stability    the stiff and extreme suite and its runner (tests, scripts/stability.py)
regression   the small body-free run the regression test compares bit for bit
"""
