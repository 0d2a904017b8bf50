"""Post-processing of run directories: figures, VTU export, convergence studies and sweeps.

rundata      read run.h5 (+ summary.json) into arrays
compare      reference data files for `sphfloat postprocess --compare`
figures      matplotlib figures (Agg, no display needed)
export       VTU + .pvd regenerated from run.h5
convergence  a case at several dx, error against wall time
sweep        a grid of overrides, run by local processes or a Dask cluster
"""
