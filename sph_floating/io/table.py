"""Plain CSV copies of run.h5 series: a header line, then one row per sample."""

from pathlib import Path

import numpy as np


def write_table(path: Path, header: list[str], columns: list[np.ndarray]) -> None:
    """Columns side by side, %.9g (round-trips float32, enough for float64 series)."""
    with open(path, "w") as fh:
        fh.write(",".join(header) + "\n")
        for row in np.column_stack(columns):
            fh.write(",".join("%.9g" % v for v in row) + "\n")
