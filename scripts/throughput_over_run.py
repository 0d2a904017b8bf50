#!/usr/bin/env python
"""Throughput over a whole run: the dam break of scripts/bench_peers.py (23 618 particles) to 0.7 s,
printed every 100 steps (ms per step, neighbour-list rebuilds, largest speed), then the mean
throughput over the run against that of its first 300 steps: as timed at the start, and as timed
in slices of 5 steps after every 100 of the run (a second copy of the case stepping through its
first 300 steps again and again), which the machine's swings in speed cancel out of.

    python scripts/throughput_over_run.py [--t-end 0.7] [--chunk 100] [--first 300] [--slice 5]
    python scripts/throughput_over_run.py --rates-at 0 0.3 0.55 0.7 [--against OLD/fluid.py]
Time loop only (compilation excluded). Run it alone on the machine. With --rates-at, instead:
`fluid_rates` (the pair loop alone) timed on the run's state at each of those times, 40 calls;
with --against, alternately with the fluid_rates of another copy of sph_floating/kernels/fluid.py
(e.g. `git show HEAD~1:sph_floating/kernels/fluid.py > /tmp/fluid.py`) on the same arguments, and
the median of the new / old ratios of the pairs of calls, which the machine's slow swings in
speed (2x over minutes on this virtual machine) cancel out of.
"""

import argparse
import re
import statistics
import time
import types
from pathlib import Path

import sph_floating.kernels.fluid as fluid_kernels
from sph_floating.build import build_scene
from sph_floating.case.loading import load_case
from sph_floating.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
DAM_BREAK = ["tank.length=4.0", "tank.height=4.0", "fluid.blocks=[{x: [0.0, 1.0], z: [0.0, 2.0]}]",
             "fluid.sound_speed=62.64", "numerics.dx=0.01", "numerics.viscosity_alpha=0.1", "time.output_every=0.02"]


def load_kernels(path: Path) -> types.ModuleType:
    """A copy of kernels/fluid.py as a module of its own (its relative imports made absolute)."""
    source = re.sub(r"^from \.(\w*) import", r"from sph_floating.kernels.\1 import", path.read_text(), flags=re.M)
    source = re.sub(r"^from \.\.(\w*) import", r"from sph_floating.\1 import", source, flags=re.M)
    module = types.ModuleType("fluid_against")
    exec(compile(source, str(path), "exec"), module.__dict__)
    return module


def time_fluid_rates(sim: Simulation, times: list[float], against: types.ModuleType | None, calls: int = 40) -> None:
    """fluid_rates on the arguments the solver passes it, on the states at `times`."""
    compiled, captured = fluid_kernels.fluid_rates, []

    def capture(*args):
        captured[:] = [args]
        compiled(*args)

    def timed(fn, args) -> float:
        t0 = time.perf_counter()
        fn(*args)
        return time.perf_counter() - t0

    print("| t [s] | fluid_rates best / median [ms] | --against best / median [ms] | median ratio of pairs |")
    print("|---|---|---|---|")
    for t in times:
        while sim.t < t:
            sim.advance()
        fluid_kernels.fluid_rates = capture  # the solver calls it through the module
        sim.system.evaluate(sim.t)
        fluid_kernels.fluid_rates = compiled
        args = captured[0]
        new, old = [], []
        for _ in range(calls):
            new.append(timed(compiled, args))
            if against is not None:
                old.append(timed(against.fluid_rates, args))
        row = f"| {sim.t:.3f} | {min(new) * 1e3:.3f} / {statistics.median(new) * 1e3:.3f} |"
        if against is not None:
            ratio = statistics.median(a / b for a, b in zip(new, old))
            row += f" {min(old) * 1e3:.3f} / {statistics.median(old) * 1e3:.3f} | {ratio:.3f} |"
        else:
            row += " | |"
        print(row, flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--t-end", type=float, default=0.7)
    ap.add_argument("--chunk", type=int, default=100, help="steps between printed rows")
    ap.add_argument("--first", type=int, default=300, help="the first steps, whose throughput the run's is compared with")
    ap.add_argument("--slice", type=int, default=5, help="steps of the interleaved first steps after each chunk")
    ap.add_argument("--rates-at", nargs="+", type=float, help="time fluid_rates on the states at these times [s]")
    ap.add_argument("--against", type=Path, help="another fluid.py whose fluid_rates to time alternately")
    args = ap.parse_args()
    if args.rates_at:
        args.t_end = max(args.rates_at)
    case = load_case(ROOT / "cases" / "dam_break.yaml", DAM_BREAK + [f"time.t_end={args.t_end + 0.1}"])
    sim = Simulation(build_scene(case))
    system, n = sim.system, sim.scene.n_particles
    system.evaluate(sim.t)  # compiles or loads the kernels before the clock starts
    if args.rates_at:
        time_fluid_rates(sim, sorted(args.rates_at), load_kernels(args.against) if args.against else None)
        return
    # the first `first` steps again, in slices between the run's chunks, from a second copy of the case
    # (rebuilt when it gets past them): both rates are then taken over the same minutes, so the
    # machine's slow swings in speed cancel out of their ratio
    early, early_steps, early_wall = Simulation(build_scene(case)), 0, 0.0
    steps, wall, first = 0, 0.0, None
    print("| t [s] | ms per step | rebuilds | max speed [m/s] | first steps, interleaved [ms per step] |")
    print("|---|---|---|---|---|")
    while sim.t < args.t_end:
        builds, t0 = system.neighbours.n_builds, time.perf_counter()
        for _ in range(args.chunk):
            sim.advance()
        dt = time.perf_counter() - t0
        steps, wall = steps + args.chunk, wall + dt
        if first is None and steps >= args.first:
            first = steps / wall
        if early.step + args.slice > args.first:
            early = Simulation(build_scene(case))
        t0 = time.perf_counter()
        for _ in range(args.slice):
            early.advance()
        de = time.perf_counter() - t0
        early_steps, early_wall = early_steps + args.slice, early_wall + de
        print(f"| {sim.t:.3f} | {dt / args.chunk * 1e3:.2f} | {system.neighbours.n_builds - builds} | {system.max_speed():.2f} "
              f"| {de / args.slice * 1e3:.2f} |", flush=True)
    print(f"\nfirst {args.first} steps: {first * n:.3g} particle-steps/s; all {steps}: {steps / wall * n:.3g}; "
          f"ratio {steps / wall / first:.3f}")
    print(f"first {args.first} steps interleaved with the run ({early_steps} steps in slices of {args.slice}): "
          f"{early_steps / early_wall * n:.3g} particle-steps/s; ratio {steps / wall / (early_steps / early_wall):.3f}")

if __name__ == "__main__":
    main()
