#!/usr/bin/env python
"""Neighbour-list skin against wall time: the dam break of scripts/bench_peers.py (to 0.365 s) and
the main job (cases/wedge.yaml), each skin in turn, in this process (numba cache warm).

    python scripts/skin_scan.py [--skins 0.1 0.2 0.3 0.4] [--fast-skins 0.5] [--cases dam_break wedge]
Prints, per case and skin pair (in units of h: the pair margin of two particles at rest, and of
two at the largest speed, kernels/neighbours.py): wall time of the time loop, steps, list rebuilds
and particle-steps per second. A larger skin rebuilds less often but walks longer lists. Run it alone:
on 2 cores any other process slows numba's parallel loops many times over.
"""

import argparse
import time
from pathlib import Path

from sph_floating.build import build_scene
from sph_floating.case.loading import load_case
from sph_floating.kernels import neighbours
from sph_floating.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
CASES = {
    # the peer benchmark's dam break: 1 x 2 m column, 4 x 4 m tank, dx 0.01, c0 62.64, alpha 0.1
    "dam_break": (ROOT / "cases" / "dam_break.yaml",
                  ["tank.length=4.0", "tank.height=4.0", "fluid.blocks=[{x: [0.0, 1.0], z: [0.0, 2.0]}]",
                   "fluid.sound_speed=62.64", "numerics.dx=0.01", "numerics.viscosity_alpha=0.1",
                   "time.t_end=0.365", "time.output_every=0.02"]),
    "wedge": (ROOT / "cases" / "wedge.yaml", []),
}


def time_loop(case_file: Path, overrides: list[str]) -> dict:
    case = load_case(case_file, overrides)
    sim = Simulation(build_scene(case))
    sim.system.evaluate(sim.t)  # compiles or loads every kernel before the clock starts
    t0 = time.perf_counter()
    steps = 0
    while sim.t < case.time.t_end - 1e-12:
        sim.advance()
        steps += 1
    wall = time.perf_counter() - t0
    return {"wall": wall, "steps": steps, "builds": sim.system.neighbours.n_builds,
            "pss": sim.scene.n_particles * steps / wall}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--skins", nargs="+", type=float, default=[0.1, 0.2, 0.3, 0.4])
    ap.add_argument("--fast-skins", nargs="+", type=float, default=[neighbours.FAST_SKIN])
    ap.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES))
    args = ap.parse_args()
    print("| case | skin [h] | fast skin [h] | wall [s] | steps | rebuilds | particle-steps/s |")
    print("|---|---|---|---|---|---|---|")
    for name in args.cases:
        for skin in args.skins:
            for fast in args.fast_skins:
                neighbours.SKIN, neighbours.FAST_SKIN = skin, fast
                r = time_loop(*CASES[name])
                print(f"| {name} | {skin:g} | {max(fast, skin):g} | {r['wall']:.1f} | {r['steps']} | {r['builds']} "
                      f"| {r['pss']:.3g} |", flush=True)


if __name__ == "__main__":
    main()
