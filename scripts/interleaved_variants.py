#!/usr/bin/env python
"""Neighbour-list and storage-order variants timed against each other in one process, in turns.

    python scripts/interleaved_variants.py --case dam_break --variants 0:0.2 1:0.2 1:0.5
    python scripts/interleaved_variants.py --case wedge --variants 0:0.2 1:0.5
    python scripts/interleaved_variants.py --case dam_break --at 0.5 --steps 240 --variants 0:0.2 1:0.5
A variant is REORDER:FAST_SKIN: REORDER 1 stores the fluid in cell order every
simulation.REORDER_EVERY steps (solver.FluidSystem.reorder_fluid), 0 keeps the build's order;
FAST_SKIN is the list margin pair of two particles at the largest speed, in h
(kernels/neighbours.py; the fast skin of the rest skin gives one margin for all). Results do not
depend on either beyond round-off, so only time is compared. The variants take chunks of
--chunk steps in turn, so the machine's swings in speed (2x over minutes on this virtual machine)
fall on all of them. Without --at each runs the whole case (the dam break: scripts/bench_peers.py's,
to 0.7 s); with --at each first steps to that time untimed, then --steps steps are timed. Prints
wall time, list builds and the ratio to the first variant. Run it alone on the machine.
"""

import argparse
import time
from collections import Counter
from pathlib import Path

from throughput_over_run import DAM_BREAK as DAM_BREAK_OVERRIDES  # scripts/, beside this one

from sph_floating import simulation
from sph_floating.build import build_scene
from sph_floating.case.loading import load_case
from sph_floating.kernels.neighbours import NeighbourList

ROOT = Path(__file__).resolve().parents[1]
DAM_BREAK = DAM_BREAK_OVERRIDES + ["time.t_end=0.7"]


def variant(case, spec: str) -> simulation.Simulation:
    reorder, fast_skin = spec.split(":")
    sim = simulation.Simulation(build_scene(case))
    s = sim.scene
    sim.system.neighbours = NeighbourList(s.grid_lower, s.grid_upper, s.h, s.n_particles, s.n_fluid,
                                          fast_skin=float(fast_skin))
    if reorder == "0":
        sim.system.reorder_fluid = lambda: None
    sim.system.evaluate(sim.t)  # compiles or loads the kernels before the clock starts
    return sim


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=["dam_break", "wedge"], default="dam_break")
    ap.add_argument("--variants", nargs="+", required=True, help="REORDER:FAST_SKIN, e.g. 1:0.5")
    ap.add_argument("--chunk", type=int, default=50, help="steps a variant takes in its turn")
    ap.add_argument("--at", type=float, help="time the variants at this state instead of over the whole run")
    ap.add_argument("--steps", type=int, default=240, help="with --at: steps timed")
    args = ap.parse_args()
    overrides = DAM_BREAK if args.case == "dam_break" else []
    case = load_case(ROOT / "cases" / f"{args.case}.yaml", overrides + ([f"time.t_end={args.at + 1.0}"] if args.at else []))
    sims = {spec: variant(case, spec) for spec in args.variants}
    if args.at is not None:
        for sim in sims.values():
            while sim.t < args.at:
                sim.advance()
    start = {spec: (sim.step, sim.system.neighbours.n_builds) for spec, sim in sims.items()}
    stop = {spec: (sim.step + args.steps if args.at is not None else None) for spec, sim in sims.items()}

    def running(spec: str, sim: simulation.Simulation) -> bool:
        if stop[spec] is not None:
            return sim.step < stop[spec]
        return sim.t < sim.t_end - 1e-12 * max(1.0, sim.t_end)

    wall = Counter()
    while any(running(spec, sim) for spec, sim in sims.items()):
        for spec, sim in sims.items():
            t0 = time.perf_counter()
            for _ in range(args.chunk):
                if not running(spec, sim):
                    break
                sim.advance()
            wall[spec] += time.perf_counter() - t0
    first = args.variants[0]
    print(f"| {args.case} variant | wall [s] | steps | list builds | ms per step | ratio to {first} |")
    print("|---|---|---|---|---|---|")
    for spec, sim in sims.items():
        steps, builds = sim.step - start[spec][0], sim.system.neighbours.n_builds - start[spec][1]
        ms = wall[spec] / steps * 1e3
        print(f"| {spec} | {wall[spec]:.1f} | {steps} | {builds} | {ms:.2f} | {wall[spec] / wall[first]:.3f} |")


if __name__ == "__main__":
    main()
