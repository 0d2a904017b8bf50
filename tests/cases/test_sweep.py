"""Batch runs: scripts/sweep.sh and `sphfloat sweep` (local processes; Dask if installed)."""

import csv
import os
import subprocess
import sys

import pytest

from sph_floating.cli import main
from sph_floating.studies.sweep import run_sweep

from ..conftest import CASES, ROOT

BASE = "{time.t_end: 0.004, time.output_every: 0.002, numerics.dx: 0.02, output.vtu: false}"


def _sweep_file(tmp_path, body=None):
    path = tmp_path / "sweep.yaml"
    path.write_text(body or f"case: {CASES / 'dam_break.yaml'}\nset: {BASE}\ngrid:\n  fluid.sound_speed: [20, 30]\n")
    return path


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def test_sweep_script_collects_summaries(tmp_path):
    out = tmp_path / "sweep"
    env = dict(os.environ, CASE=str(CASES / "dam_break.yaml"), PARAM="fluid.sound_speed", VALUES="20 30",
               SETS="time.t_end=0.004 time.output_every=0.002 numerics.dx=0.02 output.vtu=false", OUT=str(out),
               SPHFLOAT=f"{sys.executable} -m sph_floating.cli", PYTHON=sys.executable)
    r = subprocess.run(["bash", str(ROOT / "scripts" / "sweep.sh")], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    rows = _rows(out / "summary.csv")
    assert [row["fluid.sound_speed"] for row in rows] == ["20", "30"]
    assert all(row["status"] == "completed" and int(row["steps"]) > 0 for row in rows)
    assert [float(row["sound_speed"]) for row in rows] == [20.0, 30.0]
    assert {"wall_time_s", "particles", "dt_limiter_steps.cfl", "max_mach"} <= set(rows[0])


def test_sweep_command_local_processes(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["sweep", str(_sweep_file(tmp_path)), "--workers", "2", "--out", str(out)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == str(out / "sweep.csv")
    rows = _rows(out / "sweep.csv")
    assert list(rows[0])[:4] == ["point", "fluid.sound_speed", "status", "exit_code"]
    assert [(r["point"], r["fluid.sound_speed"], r["status"]) for r in rows] == [
        ("p000", "20", "completed"), ("p001", "30", "completed")]
    assert all((out / r["point"] / "summary.json").exists() for r in rows)


def test_sweep_on_a_local_dask_cluster(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        rows, path = run_sweep(_sweep_file(tmp_path), tmp_path / "out", scheduler=cluster.scheduler_address)
    assert [r["status"] for r in rows] == ["completed", "completed"] and path.exists()
