"""`sphfloat convergence` and the reference metrics on tiny runs."""

import math

import pytest

from sph_floating.case.loading import validate_case
from sph_floating.cli import main
from sph_floating.run import execute
from sph_floating.validation import metrics

from ..conftest import CASES, small_tank

TINY = ["--set", "time.t_end=0.01", "--set", "time.output_every=0.005"]


def _base(**kw):
    return small_tank(**{"numerics": {"dx": 0.05}, "time": {"t_end": 0.02, "output_every": 0.01}, **kw})


def test_body_metrics_on_tiny_runs(tmp_path):
    box = validate_case(_base(bodies={"box": {"shape": {"kind": "box", "width": 0.4, "height": 0.2},
                                              "density": 500.0, "position": [1.0, 0.4]}},
                              reference={"metric": "archimedes_draft"}))
    execute(box, tmp_path / "box", quiet=True, progress=False)
    res = metrics.evaluate(box, tmp_path / "box")
    assert math.isfinite(res.error) and res.unit == "dx"
    height = 0.3 * math.tan(math.radians(30))  # the fit window (half-width >= 10 dx) ends before the chine
    wedge = validate_case(_base(
        tank={"length": 1.0, "height": 0.8}, numerics={"dx": 0.02},
        fluid={"gravity": 0.0, "sound_speed": 30.0, "blocks": [{"x": [0.0, 1.0], "z": [0.0, 0.4]}]},
        bodies={"wedge": {"shape": {"kind": "wedge", "deadrise_deg": 30.0, "breadth": 0.6}, "mass": 10.0,
                          "position": [0.5, 0.4 + 2 * height / 3], "motion": "prescribed",
                          "prescribed": {"velocity": [0.0, -1.0]}}},
        time={"t_end": 0.09, "output_every": 0.03}, reference={"metric": "wedge_force_zhao_faltinsen"}))
    execute(wedge, tmp_path / "wedge", quiet=True, progress=False)
    res = metrics.evaluate(wedge, tmp_path / "wedge")
    assert math.isfinite(res.error) and 0 < res.value < 100, res


@pytest.mark.parametrize("case, dxs, extra", [
    ("dam_break.yaml", ["0.02", "0.01"], []),
    ("still_water.yaml", ["0.05", "0.03"], []),
    ("dam_break.yaml", ["0.04", "0.02", "0.01"],
     ["--set", "reference.metric=richardson", "--set", "reference.quantity=series.max_kinetic_energy"]),
])
def test_convergence_command_writes_table_and_plot(tmp_path, capsys, case, dxs, extra):
    out = tmp_path / "study"
    assert main(["convergence", str(CASES / case), "--dx", *dxs, "--out", str(out), *TINY, *extra]) == 0
    printed = capsys.readouterr().out
    assert "| dx [m] | particles | steps | wall time [s] |" in printed
    for name in ("convergence.csv", "convergence.md", "convergence.png"):
        assert (out / name).stat().st_size > 0
    lines = (out / "convergence.csv").read_text().splitlines()
    assert lines[0] == "dx,particles,steps,wall_time_s,status,value,error,observed_order"
    rows = [line.split(",") for line in lines[1:]]
    assert [float(r[0]) for r in rows] == sorted(map(float, dxs), reverse=True)
    assert all(r[4] == "completed" and math.isfinite(float(r[6])) for r in rows)
    assert all((out / f"dx-{float(d):g}" / "summary.json").exists() for d in dxs)
    assert not any((out / f"dx-{float(d):g}" / "vtu").exists() for d in dxs)
