"""`sphfloat export RUN_DIR --vtu`: VTU snapshots and .pvd collections regenerated from run.h5,
the same files a run with output.vtu = true writes (sph_floating.io.vtu.VTUSeries)."""

from __future__ import annotations

import re
from pathlib import Path

from ..io.vtu import VTUSeries
from .rundata import open_record


def export_vtu(run_dir: Path) -> list[Path]:
    """Write vtu/<group>_<n>.vtu and <group>.pvd for every group and snapshot; returns the .pvd paths."""
    run_dir = Path(run_dir)
    with open_record(run_dir) as f:
        groups = list(f["particles"])
        times = f["snapshots/time"][:]
        _remove_stale(run_dir / "vtu", groups)
        series = VTUSeries(run_dir, groups)
        for i, t in enumerate(times):
            # one snapshot at a time: the whole record may not fit in memory
            fields = {g: {k: f["particles"][g][k][i] for k in ("x", "v", "rho", "p")} for g in groups}
            series.write(float(t), fields)
    return [run_dir / f"{g}.pvd" for g in groups]


def _remove_stale(vtu_dir: Path, groups: list[str]) -> None:
    """Old snapshots of these groups would otherwise outlive a shorter record and confuse a reader."""
    if not vtu_dir.is_dir():
        return
    pattern = re.compile(rf"^({'|'.join(map(re.escape, groups))})_\d{{5}}\.vtu$")
    for p in vtu_dir.iterdir():
        if pattern.match(p.name):
            p.unlink()
