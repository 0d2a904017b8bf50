"""`sphfloat convergence` and the reference metrics on tiny runs."""

import math

import h5py
import numpy as np
import pytest

from sph_floating.case.loading import validate_case
from sph_floating.cli import main
from sph_floating.run import execute
from sph_floating.validation import metrics
from sph_floating.validation.references import ZHAO_FALTINSEN_30DEG

from ..conftest import CASES, small_tank

TINY = ["--set", "time.t_end=0.01", "--set", "time.output_every=0.005"]


def _base(**kw):
    return small_tank(**{"numerics": {"dx": 0.05}, "time": {"t_end": 0.02, "output_every": 0.01}, **kw})


def test_body_metrics_on_tiny_runs(tmp_path):
    """The body metrics read real runs: a box released with its bottom on the surface, 0.02 s, and
    the first 0.09 s of a prescribed wedge entry at dx = 0.02."""
    box = validate_case(_base(bodies={"box": {"shape": {"kind": "box", "width": 0.4, "height": 0.2},
                                              "density": 500.0, "position": [1.0, 0.4]}},
                              reference={"metric": "archimedes_draft"}))
    execute(box, tmp_path / "box", quiet=True, progress=False)
    res = metrics.evaluate(box, tmp_path / "box")
    # Archimedes: the level rises by the displaced 0.04 m^2 over 2 m to 0.32 m, the draft is
    # 0.1 m, so the centre settles at 0.32 m; in 0.02 s the box has fallen at most g t^2 / 2 = 2 mm
    # from 0.4 m (measured z = 0.3992, error 1.584 dx).
    assert res.unit == "dx" and 0.4 - 0.5 * 9.81 * 0.02**2 <= res.value <= 0.4
    assert res.error == pytest.approx((res.value - 0.32) / 0.05, rel=1e-9)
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
    # the keel starts on the surface (t_entry = 0): the fit of the run's own force record
    with h5py.File(tmp_path / "wedge" / "run.h5") as f:
        t, fz = f["bodies/wedge/time"][:], f["bodies/wedge/force"][:, 1]
    coef, n = metrics.wedge_force_coefficient(t, fz, 1.0, 1000.0, 30.0, 0.02)
    assert n > 10 and res.value == pytest.approx(coef, rel=1e-12)
    assert res.error == pytest.approx(abs(coef / ZHAO_FALTINSEN_30DEG - 1), rel=1e-12)
    # the fit spans a wetted half-width of 10 to 12 particles, right after the acoustic start-up:
    # coarse, measured C = 37.7 (doring) and 18.7 (doring_delta) against 14.1, so only a factor 3
    # either way (docs/schemes.md: no set-up here resolves C to a few per cent)
    assert ZHAO_FALTINSEN_30DEG / 3 < coef < 3 * ZHAO_FALTINSEN_30DEG, coef


def _csv_number(text):
    return float(text) if text else math.nan


@pytest.mark.parametrize("case, dxs, extra", [
    ("dam_break.yaml", ["0.02", "0.01"], []),
    ("still_water.yaml", ["0.05", "0.03"], []),
    ("dam_break.yaml", ["0.04", "0.02", "0.01"],
     ["--set", "reference.metric=richardson", "--set", "reference.quantity=series.max_kinetic_energy",
      "--set", "time.series_every=1"]),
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
    assert all(r[4] == "completed" for r in rows)
    dx, value, error, order = (np.array([_csv_number(r[k]) for r in rows]) for k in (0, 5, 6, 7))
    assert np.all(np.isfinite(error)) and math.isnan(order[0])
    # each order is between a run and the next coarser one, from the table's errors (CSV: 9 digits)
    assert order[1:] == pytest.approx(metrics.observed_orders(dx, error)[1:], rel=1e-6, nan_ok=True)
    if "reference.metric=richardson" in extra:
        # the errors are against Richardson's extrapolation, whose order the table then shows;
        # where the values do not converge monotonically (no order) against the finest run
        _, p, rel = metrics.richardson(dx, value)
        assert error == pytest.approx(rel, rel=1e-6, abs=1e-9)
        if math.isfinite(p):
            assert order[1:] == pytest.approx(p, rel=1e-6)
        # the peak kinetic energy to t = 0.01 s at dx = 0.02 and 0.01 (5 and 10 particles across
        # the column), sampled every step: the energy still rises at t_end, so a series every 10
        # steps (2-4 samples here) takes its maximum up to 2 ms early (0.050 against 0.072 J/m at
        # dx = 0.01). Measured 0.0702 / 0.0724 J/m on doring_delta, 0.0698 / 0.0724 on
        # wendland_hydrostatic (0.072 at dx = 0.0025); within 25 %
        assert abs(value[1] / value[2] - 1) < 0.25, value
    if case == "dam_break.yaml" and not extra:
        # at t = 0.01 s (T = 0.14) the surge front has moved about 1 % of the column width: it is
        # found within one spacing of the start (measured front / a = 0.910 and 0.963)
        assert np.all(np.abs(value - 1.0) < dx / 0.1), value
    if case == "still_water.yaml":
        # relative L2 error of the hydrostatic pressure with 6 and 10 particles across the depth,
        # in the acoustic start-up: measured 3.0 % and 3.9 %; twice that
        assert np.all(error < 0.08), error
    assert all((out / f"dx-{float(d):g}" / "summary.json").exists() for d in dxs)
    assert not any((out / f"dx-{float(d):g}" / "vtu").exists() for d in dxs)
