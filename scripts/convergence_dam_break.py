#!/usr/bin/env python
"""Convergence of the dam break (cases/dam_break.yaml) against Martin & Moyce (1952): RMS relative
error of the surge front at a / dx = 10, 20, 40, against wall time.

    python scripts/convergence_dam_break.py                  # about a minute on one core
    python scripts/convergence_dam_break.py --dx 0.01 0.005 0.0025 0.00125 --out runs/cv-db

Arguments are passed to `sphfloat convergence`; --dx and --out replace the defaults below.
"""

import sys
from pathlib import Path

from sph_floating.cli import main

CASE = Path(__file__).resolve().parents[1] / "cases" / "dam_break.yaml"
DX = ["0.01", "0.005", "0.0025"]
SETS = ["time.output_every=0.005"]  # front sampled every 5 ms; t_end 0.3 s covers T = 4.2

if __name__ == "__main__":
    args = sys.argv[1:]
    if "--dx" not in args:
        args += ["--dx", *DX]
    sys.exit(main(["convergence", str(CASE), *args, *[a for s in SETS for a in ("--set", s)]]))
