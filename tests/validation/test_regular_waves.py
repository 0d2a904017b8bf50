"""Regular waves at the case's own resolution against linear theory (slow: `pytest -m slow`)."""

import numpy as np
import pytest

from sph_floating.validation.waves import run_wave_report

from ..conftest import CASES, run_case


@pytest.mark.slow
def test_regular_waves_against_linear_theory(tmp_path):
    """cases/regular_waves.yaml at its default resolution (dx = 0.01, to t = 9 s, about 95 s on
    2 cores): first-harmonic height at g1-g4 within 5 % of Biesel's and of linear theory for
    the paddle's own ramped motion (the two agree where the start-up transient has passed; at g4
    the transient still adds 3 % over 3-5 s), wavelength within 3 % of linear dispersion over
    3-5 s (whole periods of incident waves, before the beach's reflection), and the run reaches
    its end with the waves breaking on the beach. Measured on the default, wendland_hydrostatic
    (docs/validation.md, "Regular waves against Biésel"): H -3.8 % to -0.4 % (against the ramped
    paddle's linear record -4.3 % to -0.2 %), L +2.4 %; on wendland_delta -1.7 % to +1.6 %, +1.6 %."""
    summary, run = run_case(CASES / "regular_waves.yaml", tmp_path)
    assert summary["status"] == "completed"
    report, _, _ = run_wave_report(run, (3.0, 5.0), (7.0, 9.0))
    assert np.all(np.abs(report["height_error"]) < 0.05), report["height_error"]
    assert np.all(np.abs(report["height_error_linear"]) < 0.05), report["height_error_linear"]
    assert abs(report["wavelength_error"]) < 0.03, report["wavelength_error"]
