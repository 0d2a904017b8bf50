#!/usr/bin/env python
"""The stiff and extreme suite (sph_floating/validation/stability.py): run every case and print a
table of outcome, max Mach, max density deviation, energy drift, smallest dt and wall time.

    python scripts/stability.py            # CI-length runs (about 5 minutes on 2 cores)
    python scripts/stability.py --long     # the long cases run many wave periods
"""

import argparse
import tempfile
from pathlib import Path

from sph_floating.case.loading import validate_case
from sph_floating.run import execute
from sph_floating.validation.stability import LONG, SUITE


def outcome_matches(summary: dict, expected: str) -> bool:
    kind, _, text = expected.partition(":")
    if kind == "stable":
        return summary["status"] == "completed"
    if kind == "warn":
        return summary["status"] == "completed" and any(text in w for w in summary["warnings"])
    return summary["status"] == "unstable" and text in summary["exit_reason"]


def run_suite(long: bool = False, only: list[str] | None = None):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, (data, expected)) in enumerate(SUITE.items()):
            if only and name not in only:
                continue
            data = dict(data)
            if long and name in LONG:
                data["time"] = {**data["time"], "t_end": LONG[name], "output_every": LONG[name] / 4}
            summary = execute(validate_case(data), Path(tmp) / f"c{k}", quiet=True, progress=False)
            rows.append((name, expected, summary))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--long", action="store_true")
    args = ap.parse_args()
    rows = run_suite(args.long)
    print("| case | expected | outcome | as expected | max Mach | max dev rho | energy drift | min dt [s] | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, expected, s in rows:
        outcome = s["status"] if s["status"] != "unstable" else "stopped: " + s["exit_reason"].split(". ")[0][:70]
        if s["warnings"] and s["status"] == "completed":
            outcome += " (warned: " + "; ".join(w.split(":")[0] if len(w) > 60 else w for w in s["warnings"])[:80] + ")"
        drift = "-" if s["energy_drift"] is None else f"{s['energy_drift']:+.2e}"
        print(f"| {name} | {expected} | {outcome} | {'yes' if outcome_matches(s, expected) else 'NO'} | "
              f"{s['max_mach']:.3f} | {s['max_density_deviation']:.2%} | {drift} | {s['min_dt']:.2e} | {s['wall_time_s']:.1f} |")


if __name__ == "__main__":
    main()
