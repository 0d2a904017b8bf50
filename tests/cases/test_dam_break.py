"""Dam break against Martin & Moyce (1952), n^2 = 2: RMS relative error of the surge front <= 10 %.

a / dx = 25 here; the note on the core issue gives the error at finer resolutions.
"""

import h5py
import numpy as np

from sph_floating.validation.references import martin_moyce_error, surge_front

from ..conftest import CASES, run_case


def test_surge_front_against_martin_moyce(tmp_path):
    a, g, dx = 0.1, 9.81, 0.004
    t_end = 3.4 / np.sqrt(2 * g / a)
    summary, run_dir = run_case(CASES / "dam_break.yaml", tmp_path,
                                [f"time.t_end={t_end}", "time.output_every=0.005", "output.vtu=false",
                                 f"numerics.dx={dx}"])
    assert summary["status"] == "completed"
    with h5py.File(run_dir / "run.h5") as f:
        t = f["snapshots/time"][:]
        fronts = np.array([surge_front(x, dx) for x in f["particles/fluid/x"][:]])
    err, _ = martin_moyce_error(t, fronts, a, g)
    assert err <= 0.10, err
    # the front moves monotonically forward
    assert np.all(np.diff(fronts) > -dx)
