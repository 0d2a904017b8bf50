from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"


@pytest.fixture
def cases_dir() -> Path:
    return CASES


def run_case(path_or_case, tmp_path, overrides=(), **kw):
    """Run a case file with overrides into tmp_path/run; returns (summary, run_dir)."""
    from sph_floating.case.loading import load_case
    from sph_floating.run import execute

    case = load_case(path_or_case, list(overrides))
    run_dir = tmp_path / "run"
    summary = execute(case, run_dir, quiet=True, progress=False, **kw)
    return summary, run_dir


def small_tank(**sections) -> dict:
    """Case data for a 2 m x 0.6 m tank with 0.3 m of water at dx = 0.02 (sections replace whole)."""
    base = {
        "name": "t",
        "tank": {"length": 2.0, "height": 0.6},
        "fluid": {"sound_speed": 15.0, "blocks": [{"x": [0.0, 2.0], "z": [0.0, 0.3]}]},
        "numerics": {"dx": 0.02},
        "time": {"t_end": 1.0, "output_every": 0.5},
        "output": {"vtu": False},
    }
    base.update(sections)
    return base
