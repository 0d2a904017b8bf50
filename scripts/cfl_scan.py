#!/usr/bin/env python
"""Largest stable acoustic CFL number of the SSP-RK3 stepper on the dam break and the still tank.

    python scripts/cfl_scan.py [--cfl 0.5 0.75 1.0 1.25 1.5 1.75]
A run counts as stable when it completes with no diagnostic stop, does not gain mechanical energy
(drift < 1 % of the initial potential energy), keeps its density within 10 % and (still tank)
its largest speed below 5 % of sqrt(g H).
"""

import argparse
import math
import tempfile
from pathlib import Path

from sph_floating.case.loading import load_case
from sph_floating.run import execute

ROOT = Path(__file__).resolve().parents[1]
RUNS = {
    "dam break (a/dx = 10)": ("dam_break.yaml", ["numerics.dx=0.01", "time.t_end=0.3", "time.output_every=0.1"]),
    "still tank (H/dx = 15)": ("still_water.yaml", ["numerics.dx=0.02", "time.t_end=2.0", "time.output_every=1.0"]),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cfl", nargs="+", type=float, default=[0.5, 1.0, 1.5, 2.0, 2.5, 3.0])
    args = ap.parse_args()
    print("| scene | cfl | outcome | max Mach | max dev rho | energy drift | steps | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, (case_file, sets) in RUNS.items():
            for cfl in args.cfl:
                case = load_case(ROOT / "cases" / case_file, sets + [f"numerics.cfl={cfl}", "output.vtu=false"])
                s = execute(case, Path(tmp) / f"{case_file}-{cfl}", quiet=True, progress=False)
                ok = (s["status"] == "completed" and s["max_density_deviation"] < 0.10
                      and (s["energy_drift"] is None or s["energy_drift"] < 0.01))
                if "still" in name:
                    ok = ok and s["max_mach"] * s["sound_speed"] < 0.05 * math.sqrt(9.81 * 0.3)
                drift = "-" if s["energy_drift"] is None else f"{s['energy_drift']:+.1e}"
                verdict = "stable" if ok else "UNSTABLE: " + s["exit_reason"][:60]
                print(f"| {name} | {cfl} | {verdict} | {s['max_mach']:.3f} | {s['max_density_deviation']:.2%} | {drift} | "
                      f"{s['steps']} | {s['wall_time_s']:.1f} |")


if __name__ == "__main__":
    main()
