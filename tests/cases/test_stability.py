"""The stiff and extreme suite: each case runs stably or is stopped/warned with the expected cause."""

import pytest

from sph_floating.studies import stability
from sph_floating.studies.stability import SUITE


@pytest.mark.parametrize("name", list(SUITE))
def test_extreme_case(name):
    [(_, expected, summary)] = stability.run_suite(only=[name])
    assert stability.outcome_matches(summary, expected), (summary["status"], summary["exit_reason"], summary["warnings"])
    if summary["status"] == "completed":
        assert summary["max_density_deviation"] < 0.2
        if summary["energy_drift"] is not None:
            assert summary["energy_drift"] < 0.05
