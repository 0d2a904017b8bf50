#!/usr/bin/env python
"""Convergence of the free-fall wedge entry (cases/wedge.yaml): the peak vertical acceleration,
bodies.wedge.max_acceleration_z, against its Richardson extrapolation from the three finest runs,
with the observed order, against wall time.

    python scripts/convergence_wedge.py                 # dx 0.02, 0.01, 0.005: a few minutes on one core
    python scripts/convergence_wedge.py --set reference.params.filter=0.002   # peak of the 2 ms average

The raw peak carries the acoustic noise of the loads; the filtered one converges more smoothly.
Arguments are passed to `sphfloat convergence`; --dx and --out replace the defaults below.
"""

import sys
from pathlib import Path

from sph_floating.cli import main

CASE = Path(__file__).resolve().parents[1] / "cases" / "wedge.yaml"
DX = ["0.02", "0.01", "0.005"]

if __name__ == "__main__":
    args = sys.argv[1:]
    if "--dx" not in args:
        args += ["--dx", *DX]
    sys.exit(main(["convergence", str(CASE), *args]))
