"""Outputs: run.h5 (native record), VTU + .pvd for ParaView, CSV series, summary.json."""
