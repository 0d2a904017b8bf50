"""Commands given what they cannot use exit 2 with a message, before anything runs."""

import subprocess
import sys

from sph_floating.cli import main

from ..conftest import CASES

BASE = "{time.t_end: 0.004, time.output_every: 0.002, numerics.dx: 0.02, output.vtu: false}"


def _sweep_file(tmp_path, body):
    path = tmp_path / "sweep.yaml"
    path.write_text(body)
    return path


def test_version_and_console_script():
    r = subprocess.run([sys.executable, "-m", "sph_floating.cli", "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("sphfloat ")


def test_resume_needs_a_checkpoint(tmp_path, capsys):
    assert main(["run", "--resume", str(tmp_path)]) == 2
    assert "no checkpoint.h5" in capsys.readouterr().err


def test_postprocess_bad_input_exits_2(tmp_path, capsys):
    assert main(["postprocess", str(tmp_path / "missing")]) == 2
    assert main(["postprocess", str(tmp_path), "--filter", "-1"]) == 2
    assert main(["postprocess", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "not a directory" in err and "--filter" in err and "no run.h5" in err


def test_sweep_spec_errors_exit_2_before_running(tmp_path, capsys):
    case = CASES / "dam_break.yaml"
    bad = {
        "both": f"case: {case}\ngrid: {{numerics.dx: [0.02]}}\npoints: [{{numerics.dx: 0.02}}]\n",
        "unknown key": f"case: {case}\ngird: {{numerics.dx: [0.02]}}\n",
        "bad value": f"case: {case}\nset: {BASE}\npoints: [{{numerics.dx: 0.02}}, {{numerics.cfl: -1}}]\n",
        "no case": "case: nowhere.yaml\npoints: [{numerics.dx: 0.02}]\n",
    }
    for why, text in bad.items():
        assert main(["sweep", str(_sweep_file(tmp_path, text)), "--out", str(tmp_path / "out")]) == 2, why
    err = capsys.readouterr().err
    assert "exactly one of grid" in err and "gird" in err and "sweep point 1" in err and "not found" in err
    assert not (tmp_path / "out").exists()
