#!/usr/bin/env python
"""Regenerate the regression reference of a small body-free run (tests/data/dam_break_reference.npz).

    python scripts/make_reference.py
Only do this after a deliberate change of the numerics; the regression test compares bit for bit
on one thread, so that changes that should not touch body-free scenes (bodies, wavemakers,
outputs) are seen not to. The run itself is sph_floating.studies.regression.run_reference.
"""

from pathlib import Path

import numpy as np

from sph_floating.studies import regression

ROOT = Path(__file__).resolve().parents[1]


def run_reference() -> dict:
    """The reference run of this checkout's cases/dam_break.yaml."""
    return regression.run_reference(ROOT / "cases" / "dam_break.yaml")


if __name__ == "__main__":
    out = ROOT / "tests" / "data" / "dam_break_reference.npz"
    np.savez_compressed(out, **run_reference())
    print(f"wrote {out}")
