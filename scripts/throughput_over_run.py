#!/usr/bin/env python
"""Throughput over a whole run: the dam break of scripts/bench_peers.py (23 618 particles) to 0.7 s,
printed every 300 steps (ms per step, neighbour-list rebuilds, largest speed), then the mean
throughput over the run against that of its first 300 steps.

    python scripts/throughput_over_run.py [--t-end 0.7] [--chunk 300]
Time loop only (compilation excluded). Run it alone on the machine.
"""

import argparse
import time
from pathlib import Path

from sph_floating.build import build_scene
from sph_floating.case.loading import load_case
from sph_floating.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
DAM_BREAK = ["tank.length=4.0", "tank.height=4.0", "fluid.blocks=[{x: [0.0, 1.0], z: [0.0, 2.0]}]",
             "fluid.sound_speed=62.64", "numerics.dx=0.01", "numerics.viscosity_alpha=0.1", "time.output_every=0.02"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-end", type=float, default=0.7)
    ap.add_argument("--chunk", type=int, default=300)
    args = ap.parse_args()
    case = load_case(ROOT / "cases" / "dam_break.yaml", DAM_BREAK + [f"time.t_end={args.t_end + 0.1}"])
    sim = Simulation(build_scene(case))
    system, n = sim.system, sim.scene.n_particles
    system.evaluate(sim.t)  # compiles or loads the kernels before the clock starts
    steps, wall, first = 0, 0.0, None
    print("| t [s] | ms per step | rebuilds | max speed [m/s] |")
    print("|---|---|---|---|")
    while sim.t < args.t_end:
        builds, t0 = system.neighbours.n_builds, time.perf_counter()
        for _ in range(args.chunk):
            sim.advance()
        dt = time.perf_counter() - t0
        steps, wall = steps + args.chunk, wall + dt
        first = first or args.chunk / dt
        print(f"| {sim.t:.3f} | {dt / args.chunk * 1e3:.2f} | {system.neighbours.n_builds - builds} | {system.max_speed():.2f} |",
              flush=True)
    print(f"\nfirst {args.chunk} steps: {first * n:.3g} particle-steps/s; all {steps}: {steps / wall * n:.3g}; "
          f"ratio {steps / wall / first:.3f}")


if __name__ == "__main__":
    main()
