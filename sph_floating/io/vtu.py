"""VTU snapshots (one per group and output time) and a .pvd collection per group for ParaView."""

from __future__ import annotations

import os
from pathlib import Path

import meshio
import numpy as np


def write_vtu(path: Path, x: np.ndarray, point_data: dict[str, np.ndarray]) -> None:
    n = len(x)
    points = np.column_stack([x, np.zeros(n)])
    data = {}
    for k, v in point_data.items():
        data[k] = np.column_stack([v, np.zeros(n)]) if v.ndim == 2 else v
    cells = [("vertex", np.arange(n, dtype=np.int64).reshape(-1, 1))]
    meshio.write(str(path), meshio.Mesh(points, cells, point_data=data), binary=True)


def write_pvd(path: Path, entries: list[tuple[float, str]]) -> None:
    """A ParaView collection; rewritten whole, atomically, after each snapshot."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">', "  <Collection>"]
    lines += [f'    <DataSet timestep="{t:.9g}" group="" part="0" file="{f}"/>' for t, f in entries]
    lines += ["  </Collection>", "</VTKFile>", ""]
    tmp = path.with_suffix(".pvd.tmp")
    tmp.write_text("\n".join(lines))
    os.replace(tmp, path)


class VTUSeries:
    def __init__(self, run_dir: Path, groups: list[str], existing_times=()):
        """existing_times: snapshot times already written (a resumed run continues the series)."""
        self.dir = run_dir / "vtu"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.run_dir = run_dir
        self.entries = {g: [(float(t), f"vtu/{g}_{n:05d}.vtu") for n, t in enumerate(existing_times)] for g in groups}
        self.count = len(existing_times)

    def write(self, t: float, fields: dict[str, dict[str, np.ndarray]]) -> None:
        for name, d in fields.items():
            fname = f"{name}_{self.count:05d}.vtu"
            write_vtu(self.dir / fname, d["x"], {"pressure": d["p"], "density": d["rho"], "velocity": d["v"]})
            self.entries[name].append((t, f"vtu/{fname}"))
            write_pvd(self.run_dir / f"{name}.pvd", self.entries[name])
        self.count += 1
