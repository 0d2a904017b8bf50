"""The run directory contract: run.h5 layout and provenance, VTU + .pvd, summary.json, CLI."""

import json

import h5py
import meshio
import numpy as np
import pytest

from sph_floating.case.loading import load_case
from sph_floating.cli import main

from ..conftest import CASES

SHORT = ["--set", "time.t_end=0.004", "--set", "time.output_every=0.002", "--set", "numerics.dx=0.01"]


def test_run_directory_contract(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", str(CASES / "dam_break.yaml"), "--out", str(out), "--quiet", *SHORT]) == 0
    line = capsys.readouterr().out.strip().splitlines()
    assert len(line) == 1 and line[0].startswith("completed")
    for name in ("case.resolved.yaml", "run.log", "run.h5", "summary.json", "fluid.pvd", "walls.pvd"):
        assert (out / name).exists(), name
    with h5py.File(out / "run.h5") as f:
        a = f.attrs
        assert a["completed"] and a["format_version"] == 1 and a["creator"].startswith("sph_floating")
        for key in ("case_sha256", "created_utc", "numpy", "numba", "threads"):
            assert key in a
        assert "dam_break" in f["case"][()].decode()
        assert sorted(f["particles"]) == ["fluid", "walls"]  # only groups that exist
        n_out = f["snapshots/time"].shape[0]
        assert n_out == 3 and np.allclose(f["snapshots/time"][:], [0, 0.002, 0.004])
        nf = f["particles/fluid/x"].shape[1]
        assert f["particles/fluid/x"].shape == (n_out, nf, 2)
        assert f["particles/fluid/p"].shape == (n_out, nf)
        for key in ("time", "dt", "kinetic_energy", "max_speed", "max_mach", "max_density_deviation"):
            assert key in f["series"]
        assert "bodies" not in f and "gauges" not in f
    s = json.loads((out / "summary.json").read_text())
    for key in ("status", "exit_reason", "wall_time_s", "steps", "particles", "final_time", "max_mach",
                "max_density_deviation"):
        assert key in s
    assert s["status"] == "completed" and s["final_time"] == 0.004
    assert "fluid_in_beach" not in s  # no beach, no beach check
    mesh = meshio.read(out / "vtu" / "fluid_00002.vtu")
    assert {"pressure", "density", "velocity"} <= set(mesh.point_data)
    assert len(mesh.points) == nf
    assert "fluid_00002.vtu" in (out / "fluid.pvd").read_text()


def test_vtu_can_be_skipped(tmp_path):
    out = tmp_path / "run"
    assert main(["run", str(CASES / "dam_break.yaml"), "--out", str(out), "--quiet", *SHORT,
                 "--set", "output.vtu=false"]) == 0
    assert not (out / "vtu").exists() and not (out / "fluid.pvd").exists()


CASE_FILES = sorted(CASES.glob("*.yaml"))


@pytest.mark.parametrize("path", CASE_FILES, ids=[p.stem for p in CASE_FILES])
def test_smoke_every_case(tmp_path, path):
    """Five steps of 1e-5 s from each shipped case's own start time."""
    start = load_case(path).time.start
    out = tmp_path / path.stem
    assert main(["run", str(path), "--out", str(out), "--quiet", "--set", "output.vtu=false",
                 "--set", "time.series_every=1", "--set", "time.dt_max=1e-5",
                 "--set", f"time.t_end={start + 5e-5}", "--set", "time.output_every=1e-5"]) == 0
