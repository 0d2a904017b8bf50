"""`sphfloat export RUN_DIR --vtu`: VTU snapshots and .pvd collections regenerated from run.h5,
the same files a run with output.vtu = true writes (sph_floating.io.vtu.VTUSeries). Works on a
run still going: it exports the snapshots recorded when it starts."""

from __future__ import annotations

import re
from pathlib import Path

from ..io.vtu import VTUSeries
from .rundata import read_record

FIELDS = ("x", "v", "rho", "p")


def export_vtu(run_dir: Path) -> list[Path]:
    """Write vtu/<group>_<n>.vtu and <group>.pvd for every group and snapshot; returns the .pvd paths."""
    run_dir = Path(run_dir)
    groups, times, running = read_record(
        run_dir, lambda f: (list(f["particles"]), f["snapshots/time"][:], f.attrs.get("status") == "running"))
    if not running:  # a running run's later snapshots are its own, not stale
        _remove_stale(run_dir / "vtu", groups, len(times))
    series = VTUSeries(run_dir, groups)
    for i, t in enumerate(times):
        # one snapshot per read: the whole record may not fit in memory, and a short read of a
        # growing file sees it consistent
        fields = read_record(run_dir, lambda f, i=i: _snapshot(f, groups, i))
        series.write(float(t), fields)
    return [run_dir / f"{g}.pvd" for g in groups]


def _snapshot(f, groups: list[str], i: int) -> dict[str, dict]:
    return {g: {k: f["particles"][g][k][i] for k in FIELDS} for g in groups}


def _remove_stale(vtu_dir: Path, groups: list[str], n_snapshots: int) -> None:
    """Snapshots of these groups beyond the record's would otherwise outlive a shorter record
    (a resumed run cut back to its checkpoint) and confuse a reader."""
    if not vtu_dir.is_dir():
        return
    pattern = re.compile(rf"^({'|'.join(map(re.escape, groups))})_(\d{{5}})\.vtu$")
    for p in vtu_dir.iterdir():
        m = pattern.match(p.name)
        if m and int(m.group(2)) >= n_snapshots:
            p.unlink()
