#!/usr/bin/env python
"""Side-by-side benchmark: the same 2D dam break in sphfloat and in PySPH 1.0b2.

A 1 m x 2 m water column at the left of a 4 m x 4 m tank (dx = 0.01 m, c0 = 62.64 m/s, artificial
viscosity alpha = 0.1, g = 9.81) runs in both codes to --t-end. The table gives particles, wall time
of the time loop (setup and compilation excluded), steps, particle-steps/s, and the surge-front RMS
error of each against Martin & Moyce (1952), n^2 = 2, and against Koshizuka & Oka (1996), the
data issue 13 names, with the same front definition (sph_floating.validation.references.surge_front;
a second table gives the errors with the 99.5th percentile of x as the front too). sphfloat runs
twice: with PySPH's walls (the artificial viscosity on fluid-wall pairs too, on the wall's
velocity: numerics.wall_dissipation: wall_velocity), the like-for-like row, and with its own
free-slip walls. Then sphfloat on
the column DualSPHysics 5.4 was timed on (4 x 3 m tank, c0 = 88.6 m/s, delta-SPH, to 0.06 s) next to its quoted 26-31 s.

PySPH goes in a virtual environment of its own (--peers-venv, default .venv-peers/), created on the
first run: `pip install pysph==1.0b2` compiles it with Cython (minutes). It is never a dependency of
sphfloat. Run this script from sphfloat's own environment:

    . .venv/bin/activate
    python scripts/bench_peers.py                              # the full benchmark (dx = 0.01)
    python scripts/bench_peers.py --dx 0.04 --t-end 0.2        # a quick check
    python scripts/bench_peers.py --only pysph --threads 1
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

import h5py
import numpy as np

from sph_floating.validation.references import KOSHIZUKA_OKA, MARTIN_MOYCE_N2_2, front_error_within, surge_front

ROOT = Path(__file__).resolve().parents[1]
PYSPH_REQUIREMENT = "pysph==1.0b2"

TANK = (4.0, 4.0)
COLUMN = (1.0, 2.0)          # width a, height 2a
C0 = 62.64                   # 10 sqrt(2 g H), as in PySPH's dam_break_2d example
ALPHA = 0.1
GRAVITY = 9.81
RHO0 = 1000.0
HDX = 1.3                    # h / dx of PySPH's dam break example (and sphfloat's default)
OUTPUT_EVERY = 0.02          # snapshot interval for the surge front [s]

# DualSPHysics 5.4 CPU (Verlet, Wendland, density diffusion), 1 x 2 m column in a 4 x 3 m tank,
# dp = 0.01, c0 = 88.6 m/s, 21 001 particles, 0.06 s simulated on 2 threads: quoted, not rerun.
DSPH_TANK = (4.0, 3.0)
DSPH_C0 = 88.6
DSPH_T_END = 0.06
DSPH_DX = 0.01
DSPH_WALL_S = (26.0, 31.0)

# The PySPH side, written with PySPH's own API. Run by the peers venv's python; it writes
# timing.json (wall time against simulated time, every step) and fronts.npz (fluid positions at the
# output times, read back from PySPH's own output files).
PYSPH_APP = r'''
"""Dam break for bench_peers.py: PySPH's WCSPH scheme, h and m from the dx passed."""
import json, os, sys, time
import numpy as np
from compyle.config import get_config
from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.solver.utils import get_files, load
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

RHO0, GAMMA, HDX, WALL_LAYERS = 1000.0, 7.0, 1.3, 4


def lattice(i, j, dx):
    return (i + 0.5) * dx, (j + 0.5) * dx


class PeerDamBreak(Application):
    def add_user_options(self, group):
        group.add_argument("--dx", type=float, required=True)
        group.add_argument("--c0", type=float, required=True)
        group.add_argument("--gravity", type=float, required=True)
        group.add_argument("--t-end", type=float, required=True)
        group.add_argument("--output-every", type=float, required=True)
        group.add_argument("--tank", type=float, nargs=2, required=True)
        group.add_argument("--column", type=float, nargs=2, required=True)

    def consume_user_options(self):
        o = self.options
        self.dx, self.h = o.dx, HDX * o.dx
        self.mass = RHO0 * o.dx**2
        self.history = []          # (wall s since solve start, t, step)
        self.t_solve0 = None

    def create_scheme(self):
        # h0 and c0 are placeholders here: configure_scheme sets them from the options
        return WCSPHScheme(["fluid"], ["boundary"], dim=2, rho0=RHO0, c0=1.0, h0=1.0, hdx=HDX,
                           gamma=GAMMA, alpha=0.1, beta=0.0, hg_correction=True, update_h=True)

    def configure_scheme(self):
        o = self.options
        # alpha comes through the scheme's own --alpha option
        self.scheme.configure(h0=self.h, hdx=HDX, c0=o.c0, gy=-o.gravity)
        self.dt0 = 0.125 * self.h / o.c0
        times = np.arange(1, int(np.floor(o.t_end / o.output_every + 1e-9)) + 1) * o.output_every
        times = np.unique(np.append(times, o.t_end))
        self.scheme.configure_solver(kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator,
                                     tf=o.t_end, dt=self.dt0, adaptive_timestep=True, n_damp=50,
                                     fixed_h=False, pfreq=10**9, output_at_times=times)

    def create_particles(self):
        o, dx = self.options, self.dx
        nx, nz = round(o.tank[0] / dx), round(o.tank[1] / dx)
        # solid walls: WALL_LAYERS layers outside the inner tank [0, L] x [0, H] (open top),
        # on the same lattice as the fluid, so the wall surface lies at x = 0, x = L and z = 0
        i, j = np.meshgrid(np.arange(-WALL_LAYERS, nx + WALL_LAYERS), np.arange(-WALL_LAYERS, nz), indexing="ij")
        outside = (i < 0) | (i >= nx) | (j < 0)
        xw, yw = lattice(i[outside], j[outside], dx)
        i, j = np.meshgrid(np.arange(round(o.column[0] / dx)), np.arange(round(o.column[1] / dx)), indexing="ij")
        xf, yf = lattice(i.ravel(), j.ravel(), dx)
        fluid = get_particle_array(name="fluid", x=xf, y=yf, h=self.h, m=self.mass, rho=RHO0)
        boundary = get_particle_array(name="boundary", x=xw, y=yw, h=self.h, m=self.mass, rho=RHO0)
        self.scheme.setup_properties([fluid, boundary])
        self.fluid = fluid
        return [fluid, boundary]

    def post_step(self, solver):
        # called before the solver advances t and count past the step just taken
        self.history.append((time.perf_counter() - self.t_solve0, solver.t + solver.dt, solver.count + 1))
        if not np.isfinite(solver.dt) or solver.dt < 1e-4 * self.dt0:
            raise RuntimeError(f"time step collapsed to {solver.dt:.3g} s at t = {solver.t:.4f} s")
        if solver.count % 20 == 0 and not np.all(np.isfinite(self.fluid.x)):
            raise RuntimeError(f"non-finite fluid positions at t = {solver.t:.4f} s")


def main():
    threads = int(os.environ.get("OMP_NUM_THREADS", "1"))
    app = PeerDamBreak()
    t0 = time.perf_counter()
    app.setup()
    setup_s = time.perf_counter() - t0
    status = "completed"
    app.t_solve0 = time.perf_counter()
    try:
        app.solve()
    except Exception as exc:                      # a crash is a result: record how far it got
        status = f"crashed: {exc}"
    hist = np.array(app.history) if app.history else np.zeros((0, 3))
    fluid = app.fluid
    json.dump({"status": status, "setup_s": setup_s, "threads": threads, "openmp": get_config().use_openmp,
               "fluid": int(fluid.get_number_of_particles()),
               "particles": int(sum(pa.get_number_of_particles() for pa in app.particles)),
               "h": app.h, "dx": app.dx, "c0": app.scheme.c0, "alpha": app.scheme.alpha,
               "wall_layers": WALL_LAYERS, "history": hist.tolist()},
              open(os.path.join(app.output_dir, "timing.json"), "w"))
    times, xs = [], []
    for fname in get_files(app.output_dir):
        data = load(fname)
        pa = data["arrays"]["fluid"]
        times.append(data["solver_data"]["t"])
        xs.append(np.column_stack([pa.get("x"), pa.get("y")]))
    np.savez(os.path.join(app.output_dir, "fronts.npz"), t=np.array(times), x=np.array(xs))


if __name__ == "__main__":
    main()
'''


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


# --- the peer environment -------------------------------------------------------------------------

def peers_python(venv: Path) -> Path:
    return venv / "bin" / "python"


def pysph_installed(venv: Path) -> bool:
    py = peers_python(venv)
    if not py.exists():
        return False
    probe = subprocess.run([str(py), "-c", "import pysph, sys; sys.exit(pysph.__version__ != '1.0b2')"],
                           capture_output=True)
    return probe.returncode == 0


def ensure_pysph(venv: Path) -> float | None:
    """Create the peers venv and install PySPH into it, once; returns the seconds it took (None if
    it was there). pip builds PySPH in isolation with the build requirements PySPH declares
    (setuptools, Cython, numpy, mako, cyarray), then installs its run-time ones (compyle, cyarray,
    Cython, mako, pytools, Beaker, numpy): the generated kernels are compiled at run time."""
    if pysph_installed(venv):
        return None
    t0 = time.perf_counter()
    if not peers_python(venv).exists():
        log(f"creating {venv}")
        base = getattr(sys, "_base_executable", sys.executable)
        subprocess.run([base, "-m", "venv", str(venv)], check=True)
        subprocess.run([str(peers_python(venv)), "-m", "pip", "install", "-q", "--upgrade", "pip", "setuptools", "wheel"],
                       check=True)
    log(f"installing {PYSPH_REQUIREMENT} into {venv} (compiles with Cython: a few minutes the first time)")
    subprocess.run([str(peers_python(venv)), "-m", "pip", "install", "-q", PYSPH_REQUIREMENT], check=True)
    if not pysph_installed(venv):
        sys.exit(f"error: {PYSPH_REQUIREMENT} did not import from {venv}")
    elapsed = time.perf_counter() - t0
    log(f"PySPH installed in {elapsed:.0f} s")
    return elapsed


# --- the runs -------------------------------------------------------------------------------------

def sphfloat_case(name: str, tank: tuple, dx: float, c0: float, t_end: float, extra_numerics: dict) -> dict:
    return {
        "name": name,
        "tank": {"length": tank[0], "height": tank[1]},
        "fluid": {"density": RHO0, "sound_speed": c0, "gravity": GRAVITY,
                  "blocks": [{"x": [0.0, COLUMN[0]], "z": [0.0, COLUMN[1]]}]},
        "numerics": {"dx": dx, **extra_numerics},
        "time": {"t_end": t_end, "output_every": min(OUTPUT_EVERY, t_end)},
        "output": {"vtu": False},
    }


def sphfloat_executable() -> str:
    beside = Path(sys.executable).parent / "sphfloat"
    found = str(beside) if beside.exists() else shutil.which("sphfloat")
    if not found:
        sys.exit("error: no `sphfloat` beside this python nor on PATH: run from sphfloat's venv (. .venv/bin/activate)")
    return found


def run_sphfloat(case: dict, work: Path, threads: int) -> dict:
    """Warm-up run first (loads or compiles the numba kernels), then the timed one."""
    import yaml

    work.mkdir(parents=True, exist_ok=True)
    case_file = work / f"{case['name']}.yaml"
    case_file.write_text(yaml.safe_dump(case, sort_keys=False))
    exe = sphfloat_executable()
    common = [exe, "run", "--quiet", "--threads", str(threads)]
    subprocess.run(common + ["--set", "time.t_end=0.002", "--set", "time.output_every=0.002",
                             "--out", str(work / "warmup"), str(case_file)], check=True, capture_output=True)
    run_dir = work / "run"
    log(f"sphfloat: {case['name']}, dx = {case['numerics']['dx']}, to t = {case['time']['t_end']} s, {threads} thread(s)")
    t0 = time.perf_counter()
    proc = subprocess.run(common + ["--out", str(run_dir), str(case_file)], text=True, capture_output=True)
    process_s = time.perf_counter() - t0
    if proc.returncode != 0:
        log(f"sphfloat exited {proc.returncode}: {proc.stdout.strip()} {proc.stderr.strip()[-2000:]}")
    summary = json.loads((run_dir / "summary.json").read_text())
    with h5py.File(run_dir / "run.h5", "r") as f:
        snap_t = f["snapshots/time"][:]
        fluid_x = f["particles/fluid/x"][:]
        series_t, series_step = f["series/time"][:], f["series/step"][:]
    with open(run_dir / "case.resolved.yaml") as f:
        numerics = yaml.safe_load(f)["numerics"]
    alpha = numerics["viscosity_alpha"]
    wall = summary["loop_wall_time_s"]
    steps = summary["steps"]
    return {
        "code": "sphfloat", "status": summary["status"], "particles": summary["particles"],
        "fluid": summary["fluid_particles"], "dx": summary["dx"], "h": summary["h"], "c0": summary["sound_speed"],
        "alpha": alpha, "t_reached": summary["final_time"], "wall_s": wall, "steps": steps, "process_s": process_s,
        "scheme": f"scheme {numerics['scheme']}, {numerics['kernel']} kernel, h/dx {numerics['h_over_dx']}",
        "snap_t": snap_t, "fluid_x": fluid_x,
        # wall time at a simulated time t, from the step count at t (cost per step taken as even)
        "wall_at": lambda t: wall * float(np.interp(t, series_t, series_step)) / steps,
    }


def run_pysph(venv: Path, work: Path, dx: float, c0: float, t_end: float, threads: int) -> dict:
    work.mkdir(parents=True, exist_ok=True)
    app = work / "peer_dam_break.py"
    app.write_text(PYSPH_APP)
    out_dir = work / "output"
    cmd = [str(peers_python(venv)), str(app), "-d", str(out_dir), "-q",
           "--dx", repr(dx), "--c0", repr(c0), "--alpha", repr(ALPHA), "--gravity", repr(GRAVITY),
           "--t-end", repr(t_end), "--output-every", repr(OUTPUT_EVERY),
           "--tank", *map(repr, TANK), "--column", *map(repr, COLUMN)]
    if threads > 1:
        cmd.append("--openmp")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    log(f"PySPH: dx = {dx}, to t = {t_end} s, {threads} thread(s){' (OpenMP)' if threads > 1 else ''}")
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, cwd=work, text=True, capture_output=True)
    process_s = time.perf_counter() - t0
    (work / "pysph.stdout").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0 or not (out_dir / "timing.json").exists():
        sys.exit(f"error: the PySPH run failed (exit {proc.returncode}); see {work / 'pysph.stdout'}:\n"
                 f"{proc.stderr.strip()[-3000:]}")
    timing = json.loads((out_dir / "timing.json").read_text())
    fronts = np.load(out_dir / "fronts.npz")
    hist = np.array(timing["history"]).reshape(-1, 3)
    wall_hist, t_hist, step_hist = hist.T
    t_reached = float(t_hist[-1]) if len(hist) else 0.0
    return {
        "code": "PySPH 1.0b2", "status": timing["status"], "particles": timing["particles"],
        "fluid": timing["fluid"], "dx": timing["dx"], "h": timing["h"], "c0": timing["c0"], "alpha": timing["alpha"],
        "scheme": f"WCSPHScheme, Wendland quintic kernel, PEC integrator, h/dx {timing['h'] / timing['dx']:g}, "
                  f"{timing['wall_layers']} wall layers, OpenMP {'on' if timing['openmp'] else 'off'}",
        "t_reached": t_reached, "wall_s": float(wall_hist[-1]) if len(hist) else 0.0,
        "steps": int(step_hist[-1]) if len(hist) else 0, "process_s": process_s, "setup_s": timing["setup_s"],
        "snap_t": fronts["t"], "fluid_x": fronts["x"],
        "wall_at": lambda t: float(np.interp(t, t_hist, wall_hist)),
    }


# --- the comparison -------------------------------------------------------------------------------

FRONT_DATA = (("Martin & Moyce", MARTIN_MOYCE_N2_2), ("Koshizuka & Oka", KOSHIZUKA_OKA))
FRONTS = {
    "gap": lambda x, dx: surge_front(x, dx),  # the table's: the last particle before a 2.5 dx gap
    # issue 13 was filed with this one; it ignores spray, but trails the tip by the last 0.5 % of the water
    "99.5th percentile": lambda x, dx: float(np.percentile(x[:, 0], 99.5)),
}


def front_errors(r: dict, a: float, front: str = "gap") -> list[tuple[float, int]]:
    """(RMS relative error, points used) of the run's surge front against each of FRONT_DATA."""
    fronts = np.array([FRONTS[front](x, r["dx"]) for x in r["fluid_x"]])
    return [front_error_within(r["snap_t"], fronts, a, GRAVITY, data) for _, data in FRONT_DATA]


def error_cell(rms: float, points: int) -> str:
    return f"{100 * rms:.1f} % ({points})" if points else "n/a"


def table(rows: list[dict], a: float) -> list[str]:
    lines = ["| code | particles (fluid) | dx [m] | h [m] | c0 [m/s] | alpha | t reached [s] | wall [s] | steps "
             "| particle-steps/s | front RMS error vs Martin & Moyce (points) | vs Koshizuka & Oka (points) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        pss = r["particles"] * r["steps"] / r["wall_s"] if r["wall_s"] > 0 else float("nan")
        status = "" if r["status"] == "completed" else f" ({r['status']})"
        errors = " | ".join(error_cell(*e) for e in front_errors(r, a))
        lines.append(f"| {r['code']}{status} | {r['particles']} ({r['fluid']}) | {r['dx']:g} | {r['h']:.4g} | {r['c0']:g} "
                     f"| {r['alpha']:g} | {r['t_reached']:.4f} | {r['wall_s']:.1f} | {r['steps']} | {pss:.3g} | {errors} |")
    return lines


def front_definition_table(rows: list[dict], a: float) -> list[str]:
    """The same errors with each front definition: the front a code is judged by should not decide
    which code wins."""
    names = [name for name, _ in FRONT_DATA]
    lines = ["| code | front | " + " | ".join(f"vs {n}" for n in names) + " |", "|---|---|" + "---|" * len(names)]
    for r in rows:
        for front in FRONTS:
            lines.append(f"| {r['code']} | {front} | " + " | ".join(error_cell(*e) for e in front_errors(r, a, front)) + " |")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=0.01, help="particle spacing [m] (default 0.01)")
    ap.add_argument("--t-end", type=float, default=0.365,
                    help="simulated time of the dam break [s] (default 0.365; PySPH has been seen to crash at 0.41)")
    ap.add_argument("--only", choices=["sphfloat", "pysph"], help="run one code only")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1,
                    help="threads for both codes (sphfloat --threads; PySPH OpenMP with OMP_NUM_THREADS)")
    ap.add_argument("--peers-venv", type=Path, default=ROOT / ".venv-peers",
                    help="virtual environment for PySPH (created on first use; default .venv-peers/)")
    ap.add_argument("--work", type=Path, help="directory for the runs (default runs/bench_peers-<time>)")
    args = ap.parse_args()
    if args.dx <= 0 or args.t_end <= 0 or args.threads < 1:
        ap.error("--dx and --t-end must be > 0 and --threads >= 1")

    work = args.work or ROOT / "runs" / f"bench_peers-{datetime.now():%Y%m%d-%H%M%S}"
    work.mkdir(parents=True, exist_ok=True)
    rows = []
    if args.only != "sphfloat":
        install_s = ensure_pysph(args.peers_venv.resolve())
        rows.append(run_pysph(args.peers_venv.resolve(), work / "pysph", args.dx, C0, args.t_end, args.threads))
    if args.only != "pysph":
        # the same physics as PySPH's WCSPH: the paper's scheme, no density diffusion, and (first row)
        # PySPH's walls, whose fluid-wall pairs take the artificial viscosity on the wall's velocity;
        # then sphfloat's own free-slip walls
        for label, walls in (("PySPH's walls", "wall_velocity"), ("free-slip walls", "none")):
            case = sphfloat_case("peers_dam_break", TANK, args.dx, C0, args.t_end,
                                 {"scheme": "doring", "viscosity_alpha": ALPHA, "wall_dissipation": walls})
            row = run_sphfloat(case, work / f"sphfloat-{walls}", args.threads)
            row["code"] = f"sphfloat ({label})"
            row["scheme"] += f", wall_dissipation {walls}"
            rows.append(row)

    a = COLUMN[0]
    out = [f"## Dam break, {COLUMN[0]:g} x {COLUMN[1]:g} m column in a {TANK[0]:g} x {TANK[1]:g} m tank, "
           f"g = {GRAVITY}, to t = {args.t_end} s, {args.threads} thread(s)", ""]
    out += table(rows, a)
    out += ["", "wall: the time loop only (setup, particle generation and compilation excluded; sphfloat after a "
            "warm-up run that loads its numba cache). particle-steps/s counts wall particles too. Front: "
            "surge_front (last fluid particle before a gap of 2.5 dx) against Martin & Moyce (1952) n^2 = 2 and "
            "Koshizuka & Oka (1996), each over its points up to the time reached (x / a against t sqrt(2 g / a), "
            "a = 1 m).", "", "Front error by front definition:", ""]
    out += front_definition_table(rows, a)
    out += [""]
    for r in rows:
        extra = f", setup {r['setup_s']:.1f} s" if "setup_s" in r else ""
        out.append(f"- {r['code']}: {r['scheme']}; whole process {r['process_s']:.1f} s{extra}")
    pysph = [r for r in rows if r["code"].startswith("PySPH")]
    for sph in (r for r in rows if pysph and r["code"].startswith("sphfloat")):
        t_common = min(pysph[0]["t_reached"], sph["t_reached"])
        w_pysph, w_sph = pysph[0]["wall_at"](t_common), sph["wall_at"](t_common)
        estimated = " (sphfloat's wall time at that t estimated from its step count)" if t_common < sph["t_reached"] else ""
        out += ["", f"**{sph['code']} / PySPH wall time to t = {t_common:.4f} s: {w_sph:.1f} s / {w_pysph:.1f} s = "
                f"{w_sph / w_pysph:.2f}**{estimated}"]
    if args.only != "sphfloat" and install_s is not None:
        out.append(f"- PySPH installed this run (venv + `pip install {PYSPH_REQUIREMENT}`): {install_s:.0f} s")
    print("\n".join(out), flush=True)

    if args.only != "pysph":
        case = sphfloat_case("dualsphysics_column", DSPH_TANK, args.dx, DSPH_C0, DSPH_T_END,
                             {"density_diffusion": {"delta": 0.1, "form": "hydrostatic"}})
        r = run_sphfloat(case, work / "dualsphysics_column", args.threads)
        ratio = (f"{r['wall_s'] / DSPH_WALL_S[0]:.2f}" if abs(args.dx - DSPH_DX) < 1e-12
                 else f"n/a (the quote is at dx = {DSPH_DX})")
        print("\n".join([
            "", f"## sphfloat on the DualSPHysics column ({COLUMN[0]:g} x {COLUMN[1]:g} m in a {DSPH_TANK[0]:g} x "
            f"{DSPH_TANK[1]:g} m tank, c0 = {DSPH_C0}, delta-SPH 0.1, to t = {DSPH_T_END} s)", "",
            "| code | particles | dx [m] | t reached [s] | wall [s] | steps | ratio to DualSPHysics's 26 s |",
            "|---|---|---|---|---|---|---|",
            f"| sphfloat, {args.threads} thread(s) | {r['particles']} | {r['dx']:g} | {r['t_reached']:.4f} "
            f"| {r['wall_s']:.1f} | {r['steps']} | {ratio} |",
            f"| DualSPHysics 5.4 CPU, 2 threads (quoted, not rerun) | 21001 | 0.01 | 0.06 "
            f"| {DSPH_WALL_S[0]:g}-{DSPH_WALL_S[1]:g} | | 1 |",
        ]), flush=True)
    log(f"runs in {work}")


if __name__ == "__main__":
    main()
