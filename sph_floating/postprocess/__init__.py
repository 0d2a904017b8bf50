"""Post-processing of run directories: figures and VTU export (studies that run many
simulations live in sph_floating.studies).

rundata      read run.h5 (+ summary.json) into arrays
compare      reference data files for `sphfloat postprocess --compare`
overlays     the references a run's case declares (wedge free fall, waves, box angle, hydrostatics)
figures      matplotlib figures (Agg, no display needed)
export       VTU + .pvd regenerated from run.h5
"""
