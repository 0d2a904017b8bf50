#!/usr/bin/env python
"""Convergence of the hydrostatic tank (cases/still_water.yaml): relative L2 error of the particle
pressure against rho0 g (H - z) after 0.5 s, at H / dx = 10, 20, 40.

    python scripts/convergence_still_water.py

Arguments are passed to `sphfloat convergence`; --dx and --out replace the defaults below.
"""

import sys
from pathlib import Path

from sph_floating.cli import main

CASE = Path(__file__).resolve().parents[1] / "cases" / "still_water.yaml"
DX = ["0.03", "0.015", "0.0075"]
SETS = ["time.t_end=0.5", "time.output_every=0.25"]

if __name__ == "__main__":
    args = sys.argv[1:]
    if "--dx" not in args:
        args += ["--dx", *DX]
    sys.exit(main(["convergence", str(CASE), *args, *[a for s in SETS for a in ("--set", s)]]))
