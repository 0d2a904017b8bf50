"""Reference data for `sphfloat postprocess --compare FILE.csv`.

Format: comma-separated text; lines starting with '#' are comments; the first other line is the
header. The first column is time [s] (any name). Every other column is named QUANTITY or
QUANTITY:NAME, optionally followed by a unit in brackets, which is ignored (values are SI, as in
bodies/<name>.csv: angles in rad):
  body quantities  x z angle u w omega ax az alpha fx fz moment   (NAME: the body; none = every body)
  gauge quantities eta [m] (elevation gauges), p [Pa] (pressure probes)  (NAME: the gauge; none = every gauge)
Empty cells and 'nan' are missing values. A run's own bodies/<name>.csv is a valid compare file.
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import UsageError

BODY_QUANTITIES = ("x", "z", "angle", "u", "w", "omega", "ax", "az", "alpha", "fx", "fz", "moment")
GAUGE_QUANTITIES = ("eta", "p")


@dataclass
class Column:
    quantity: str
    target: str | None  # body or gauge name; None applies to all
    time: np.ndarray
    values: np.ndarray


@dataclass
class CompareData:
    label: str
    columns: list[Column]

    def find(self, quantity: str, target: str) -> list[Column]:
        return [c for c in self.columns if c.quantity == quantity and c.target in (None, target)]


def _parse_name(raw: str, path: Path) -> tuple[str, str | None]:
    name = re.sub(r"\[.*?\]", "", raw).strip()
    quantity, _, target = name.partition(":")
    quantity, target = quantity.strip(), target.strip() or None
    if quantity not in BODY_QUANTITIES + GAUGE_QUANTITIES:
        raise UsageError(f"{path}: column {raw!r}: unknown quantity {quantity!r}; allowed: "
                         f"{', '.join(BODY_QUANTITIES + GAUGE_QUANTITIES)} (optionally QUANTITY:NAME)")
    return quantity, target


def _number(cell: str, path: Path, line: int) -> float:
    cell = cell.strip()
    if not cell:
        return np.nan
    try:
        return float(cell)
    except ValueError:
        raise UsageError(f"{path}: line {line}: {cell!r} is not a number") from None


def read_compare(path: Path) -> CompareData:
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise UsageError(f"--compare {path}: cannot read it ({exc.strerror})") from None
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(text.splitlines()))
            if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise UsageError(f"--compare {path}: needs a header line and at least one data line")
    header = rows[0][1]
    if len(header) < 2:
        raise UsageError(f"--compare {path}: needs a time column and at least one data column")
    names = [_parse_name(h, path) for h in header[1:]]
    data = np.full((len(rows) - 1, len(header)), np.nan)
    for k, (line, r) in enumerate(rows[1:]):
        if len(r) > len(header):
            raise UsageError(f"{path}: line {line}: {len(r)} cells, the header has {len(header)}")
        data[k, : len(r)] = [_number(c, path, line) for c in r]
    columns = []
    for j, (quantity, target) in enumerate(names, start=1):
        ok = np.isfinite(data[:, 0]) & np.isfinite(data[:, j])
        columns.append(Column(quantity, target, data[ok, 0], data[ok, j]))
    return CompareData(path.stem, columns)
