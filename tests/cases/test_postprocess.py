"""`sphfloat postprocess` figures and `sphfloat export --vtu` on short runs."""

import shutil

import h5py
import meshio
import numpy as np
import pytest

from sph_floating.case.loading import validate_case
from sph_floating.cli import main
from sph_floating.run import execute

from ..conftest import CASES

TINY = ["--set", "numerics.dx=0.02", "--set", "time.t_end=0.01", "--set", "time.output_every=0.005"]


def _box_run(path, dx):
    case = validate_case({
        "name": "box", "tank": {"length": 1.0, "height": 0.5},
        "fluid": {"sound_speed": 15.0, "blocks": [{"x": [0.0, 1.0], "z": [0.0, 0.2]}]},
        "bodies": {"box": {"shape": {"kind": "box", "width": 0.2, "height": 0.1}, "density": 500.0,
                           "position": [0.5, 0.24]}},
        "numerics": {"dx": dx}, "time": {"t_end": 0.03, "output_every": 0.01}, "output": {"vtu": False}})
    execute(case, path, quiet=True, progress=False)
    return path


@pytest.fixture(scope="module")
def box_runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("box")
    return _box_run(root / "coarse", 0.025), _box_run(root / "fine", 0.02)


def test_postprocess_body_runs_with_compare_and_filter(box_runs, tmp_path, capsys):
    coarse, fine = box_runs
    ref = tmp_path / "theory.csv"
    t = np.linspace(0.0, 0.03, 7)
    ref.write_text("time,az,z:box,fz\n" + "".join(f"{a},{-9.81},{0.24 - 4.9 * a * a},0\n" for a in t))
    assert main(["postprocess", str(coarse), str(fine), "--compare", str(ref), "--filter", "0.004", "--pdf"]) == 0
    printed = capsys.readouterr().out.split()
    expected = [f"box_{k}" for k in ("acceleration", "motion", "loads")] + ["diagnostics"]
    assert printed == [str(coarse / "plots" / f"{n}.{e}") for n in expected for e in ("png", "pdf")]
    for p in printed:
        assert (coarse / "plots" / p.rsplit("/", 1)[1]).stat().st_size > 1000
    assert not (fine / "plots").exists()


def test_postprocess_plain_run_and_gauges(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["run", str(CASES / "dam_break.yaml"), "--out", str(run), "--quiet", *TINY]) == 0
    capsys.readouterr()
    assert main(["postprocess", str(run), "--out", str(tmp_path / "figs")]) == 0
    assert capsys.readouterr().out.split() == [str(tmp_path / "figs" / "diagnostics.png")]
    with h5py.File(run / "run.h5", "a") as f:  # gauges as a wave case records them
        t = np.linspace(0.0, 0.01, 11)
        f["gauges/g1/time"], f["gauges/g1/eta"] = t, 0.01 * np.sin(600 * t)
        f["gauges/p1/time"], f["gauges/p1/p"] = t, 1000.0 + t
    assert main(["postprocess", str(run)]) == 0
    assert str(run / "plots" / "gauges.png") in capsys.readouterr().out.split()
    with h5py.File(run / "run.h5", "a") as f:  # an absorbing paddle's record
        for key in ("displacement", "correction", "sensor_eta"):
            f[f"wavemaker/{key}"] = 0.01 * np.sin(600 * t)
        f["wavemaker/time"] = t
    assert main(["postprocess", str(run)]) == 0
    assert str(run / "plots" / "wavemaker.png") in capsys.readouterr().out.split()


def test_export_reproduces_the_vtu_files(tmp_path, capsys):
    ref = tmp_path / "ref"
    assert main(["run", str(CASES / "dam_break.yaml"), "--out", str(ref), "--quiet", *TINY]) == 0
    late = tmp_path / "late"
    late.mkdir()
    shutil.copy(ref / "run.h5", late / "run.h5")
    (late / "vtu").mkdir()
    (late / "vtu" / "fluid_00099.vtu").write_text("stale")  # left over from a longer run
    capsys.readouterr()
    assert main(["export", str(late), "--vtu"]) == 0
    assert capsys.readouterr().out.split() == [str(late / "fluid.pvd"), str(late / "walls.pvd")]
    names = sorted(p.name for p in (ref / "vtu").iterdir())
    assert sorted(p.name for p in (late / "vtu").iterdir()) == names and len(names) == 6
    for name in names:
        a, b = meshio.read(ref / "vtu" / name), meshio.read(late / "vtu" / name)
        assert np.array_equal(a.points, b.points)
        for key in ("pressure", "density", "velocity"):
            assert np.array_equal(a.point_data[key], b.point_data[key])
    for pvd in ("fluid.pvd", "walls.pvd"):
        assert (late / pvd).read_text() == (ref / pvd).read_text()
    assert main(["export", str(late)]) == 2


def test_water_inside_a_pierced_box_is_the_cavity_below_the_level(tmp_path, capsys):
    """A fixed pierced box half under water keeps the water in its cavity (the build removes
    fluid only inside the solid walls): the count equals rho x the wetted cavity area, less the
    clearance the build leaves along the wetted inner walls (at most one spacing wide)."""
    box = {"kind": "pierced_box", "outer_width": 0.6, "outer_height": 0.6, "inner_width": 0.4,
           "inner_height": 0.4, "openings": [{"wall": "left", "center": 0.0, "width": 0.1},
                                             {"wall": "right", "center": 0.0, "width": 0.1}]}
    dx, level, floor = 0.02, 0.5, 0.4 - 0.2  # symmetric: the centre of gravity is the centre, 0.4
    data = {"name": "cavity", "tank": {"length": 1.5, "height": 1.0},
            "fluid": {"sound_speed": 20.0, "blocks": [{"x": [0.0, 1.5], "z": [0.0, level]}]},
            "bodies": {"p": {"shape": box, "density": 500.0, "position": [0.75, 0.4], "motion": "fixed"}},
            "numerics": {"dx": dx}, "time": {"t_end": 0.004, "output_every": 0.002}, "output": {"vtu": False}}
    run = tmp_path / "run"
    execute(validate_case(data), run, quiet=True, progress=False)
    assert main(["postprocess", str(run)]) == 0
    assert str(run / "plots" / "p_water_inside.csv") in capsys.readouterr().out.split()
    table = np.loadtxt(run / "plots" / "p_water_inside.csv", delimiter=",", skiprows=1)
    cavity = 1000.0 * 0.4 * (level - floor)
    wetted = 0.4 + 2 * (level - floor)
    assert len(table) == 3
    assert np.all(table[:, 1] <= cavity * 1.01)
    assert np.all(table[:, 1] >= cavity - 1000.0 * wetted * dx)
