"""Restart: a run resumed from its checkpoint gives the uninterrupted result, bit for bit."""

import json

import h5py
import numpy as np
import pytest

from sph_floating.cli import main
from sph_floating.simulation import REORDER_EVERY

from ..conftest import CASES

BASE = ["--quiet", "--set", "numerics.dx=0.01", "--set", "time.output_every=0.01", "--set", "output.vtu=false"]


def _final(run_dir):
    with h5py.File(run_dir / "run.h5") as f:
        out = {k: f[f"particles/{g}/{k}"][-1] for g in f["particles"] for k in ("x", "v", "rho")}
        out["times"] = f["snapshots/time"][:]
        out["series"] = f["series/time"][:]
        if "bodies" in f:
            out["body"] = f["bodies/box/position"][:]
        return out, dict(f.attrs)


def _compare(tmp_path, case, extra=(), after_part=None):
    full, part = tmp_path / "full", tmp_path / "part"
    assert main(["run", str(case), "--out", str(full), *BASE, *extra, "--set", "time.t_end=0.04"]) == 0
    assert main(["run", str(case), "--out", str(part), *BASE, *extra, "--set", "time.t_end=0.02"]) == 0
    assert (part / "checkpoint.h5").exists()
    if after_part is not None:
        after_part(part)
    steps_before = json.loads((part / "summary.json").read_text())["steps"]
    assert main(["run", "--resume", str(part), "--quiet", "--set", "time.t_end=0.04"]) == 0
    resumed = json.loads((part / "summary.json").read_text())
    # the resumed process's throughput counts its own steps over its own loop time
    assert resumed["particle_steps_per_s"] == pytest.approx(
        resumed["particles"] * (resumed["steps"] - steps_before) / resumed["loop_wall_time_s"], rel=1e-9)
    a, _ = _final(full)
    b, attrs = _final(part)
    assert attrs["completed"]
    for key in a:
        assert np.array_equal(a[key], b[key]), key


def test_resume_is_bit_for_bit(tmp_path):
    """Also across the solver's reorderings of its fluid slots: the checkpoint holds a reordered
    state, and the resumed part reorders again."""
    def reordered_before_and_after(part):
        with h5py.File(part / "checkpoint.h5") as f:
            slots, step = f["fluid_id"][:], int(f.attrs["step"])
        assert not np.array_equal(slots, np.arange(len(slots)))
        resumed_to = json.loads((tmp_path / "full" / "summary.json").read_text())["steps"]
        assert step // REORDER_EVERY < resumed_to // REORDER_EVERY

    _compare(tmp_path, CASES / "dam_break.yaml", after_part=reordered_before_and_after)


def test_resume_with_a_body_is_bit_for_bit(tmp_path):
    case = tmp_path / "box.yaml"
    case.write_text("""
name: box
tank: {length: 1.0, height: 0.6}
fluid: {sound_speed: 15.0, blocks: [{x: [0.0, 1.0], z: [0.0, 0.3]}]}
bodies:
  box: {shape: {kind: box, width: 0.3, height: 0.1}, density: 500.0, position: [0.5, 0.34]}
numerics: {dx: 0.02}
time: {t_end: 0.04, output_every: 0.01}
""")
    _compare(tmp_path, case)


def test_resume_with_an_absorbing_paddle_is_bit_for_bit(tmp_path):
    """The paddle's correction and level (its ODE state) come back from the checkpoint."""
    case = tmp_path / "paddle.yaml"
    case.write_text("""
name: paddle
tank: {length: 1.5, height: 0.5}
fluid: {sound_speed: 15.0, blocks: [{x: [0.1, 1.5], z: [0.0, 0.3]}]}
wavemaker: {kind: piston, x: 0.1, amplitude: 0.02, omega: 6.0, absorption: true}
numerics: {dx: 0.02}
time: {t_end: 0.04, output_every: 0.01}
""")

    def written_after_the_checkpoint(part):
        # as a run killed after a flush that no checkpoint followed: the resume must drop the row
        with h5py.File(part / "run.h5", "a") as f:
            for ds in f["wavemaker"].values():
                ds.resize(len(ds) + 1, axis=0)
                ds[-1] = 0.03

    _compare(tmp_path, case, after_part=written_after_the_checkpoint)
    with h5py.File(tmp_path / "full" / "run.h5") as f, h5py.File(tmp_path / "part" / "run.h5") as g:
        for key in ("time", "displacement", "correction"):
            assert np.array_equal(f[f"wavemaker/{key}"][:], g[f"wavemaker/{key}"][:]), key
        assert np.abs(f["wavemaker/correction"][:]).max() > 0.0  # the correction is not idle
