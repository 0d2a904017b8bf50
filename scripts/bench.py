#!/usr/bin/env python
"""Benchmark: the dam break at about 1e4, 1e5 and 4e5 particles on 1 and 2 threads.

Prints particles, RK3 steps, wall time of the time loop (compilation excluded), particle-steps
per second, particle-RHS evaluations per second, simulated seconds per wall second, compile time
(cold: empty numba cache; cached: second process) and peak memory per particle.

    python scripts/bench.py                 # full table (a few minutes on 2 cores)
    python scripts/bench.py --sizes 1e4 --steps 50
Each configuration runs in its own process so peak memory and compile times are its own.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CHILD = r"""
import json, resource, sys, time
t0 = time.perf_counter()
import numba
numba.set_num_threads(int(sys.argv[3]))
from sph_floating.case.loading import load_case
from sph_floating.build import build_scene
from sph_floating.simulation import Simulation
case = load_case(sys.argv[1], [f"numerics.dx={sys.argv[2]}", "time.t_end=10.0", "time.output_every=10.0"])
scene = build_scene(case)
sim = Simulation(scene)
t1 = time.perf_counter()
sim.system.evaluate(sim.t)           # compiles (or loads from the cache) every kernel used
sim.stepper.step(sim.t, sim._choose_dt)
t2 = time.perf_counter()
steps = int(sys.argv[4])
t_sim0, ev0 = sim.t, sim.system.n_evaluations
t3 = time.perf_counter()
for _ in range(steps):
    sim.advance()                    # a step and the callbacks due, as in `sphfloat run`
t4 = time.perf_counter()
n = scene.n_particles
loop = t4 - t3
print(json.dumps({
    "particles": n, "fluid": scene.n_fluid, "threads": numba.get_num_threads(), "steps": steps,
    "loop_s": loop, "particle_steps_per_s": n * steps / loop,
    "rhs_per_s": n * (sim.system.n_evaluations - ev0) / loop,
    "sim_s_per_wall_s": (sim.t - t_sim0) / loop, "compile_s": t2 - t1, "import_build_s": t1 - t0,
    "peak_rss_bytes_per_particle": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / n,
}))
"""


def run_child(case: str, dx: float, threads: int, steps: int, cache_dir: str) -> dict:
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, "-c", CHILD, case, repr(dx), str(threads), str(steps)],
                         capture_output=True, text=True, env=env, cwd=ROOT, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default=str(ROOT / "cases" / "dam_break.yaml"))
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e4, 1e5, 4e5], help="target fluid particle counts")
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--steps", type=int, default=0, help="RK3 steps per configuration (default: by size)")
    ap.add_argument("--json", type=Path, help="also write the rows as JSON")
    args = ap.parse_args()

    from sph_floating.case.loading import load_case

    case = load_case(args.case)
    fluid_area = sum((b.x[1] - b.x[0]) * (b.z[1] - b.z[0]) for b in case.fluid.blocks)
    rows = []
    with tempfile.TemporaryDirectory() as cold_cache:
        # compile time: cold (empty cache) then cached, measured at the smallest size on 2 threads
        dx0 = (fluid_area / args.sizes[0]) ** 0.5
        cold = run_child(args.case, dx0, max(args.threads), 2, cold_cache)["compile_s"]
        warm = run_child(args.case, dx0, max(args.threads), 2, cold_cache)["compile_s"]
        for size in args.sizes:
            dx = (fluid_area / size) ** 0.5
            steps = args.steps or max(10, int(3e6 / size))
            for threads in args.threads:
                row = run_child(args.case, dx, threads, steps, cold_cache)
                rows.append(row)
                print(json.dumps(row), file=sys.stderr)
    print(f"compile time: cold {cold:.1f} s, cached {warm:.1f} s")
    head = ("particles", "threads", "steps", "loop [s]", "particle-steps/s", "particle-RHS/s", "sim s / wall s",
            "peak B/particle")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print(f"| {r['particles']} | {r['threads']} | {r['steps']} | {r['loop_s']:.2f} | {r['particle_steps_per_s']:.3g} | "
              f"{r['rhs_per_s']:.3g} | {r['sim_s_per_wall_s']:.3g} | {r['peak_rss_bytes_per_particle']:.0f} |")
    by = {(r["particles"], r["threads"]): r for r in rows}
    for n in sorted({r["particles"] for r in rows}):
        if (n, 1) in by and (n, 2) in by:
            speed_up = by[(n, 2)]["particle_steps_per_s"] / by[(n, 1)]["particle_steps_per_s"]
            print(f"{n} particles: 2-thread speed-up {speed_up:.2f}")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
