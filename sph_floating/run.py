"""One run: the run directory, its outputs and the callbacks that write them.

Run directory: case.resolved.yaml, run.log, run.h5, summary.json, bodies/<name>.csv,
vtu/<group>_<n>.vtu and <group>.pvd (if output.vtu).
Exit codes: 0 completed, 1 unstable, 130 interrupted.
"""

from __future__ import annotations

import csv
import datetime
import json
import logging
import math
import os
import time
from pathlib import Path

import numpy as np

from .build import Scene, build_scene
from .case.loading import case_to_yaml
from .case.models import Case
from .io.record import RunRecord
from .io.vtu import VTUSeries
from .schedules import IterationInterval, TimeInterval, WallTimeInterval
from .simulation import InstabilityError, Simulation

MACH_LIMIT = 0.1
BODY_FIELDS = ("time", "x", "z", "angle", "u", "w", "omega", "ax", "az", "alpha", "fx", "fz", "moment")
BODY_UNITS = ("s", "m", "m", "rad", "m/s", "m/s", "rad/s", "m/s2", "m/s2", "rad/s2", "N/m", "N/m", "N m/m")


def default_run_dir(case: Case) -> Path:
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"{case.name}-{stamp}"


def group_fields(sim: Simulation) -> dict[str, dict[str, np.ndarray]]:
    sys = sim.system
    out = {}
    for g in sim.scene.groups:
        sl = slice(g.start, g.stop)
        out[g.name] = {"x": sys.x[sl], "v": sys.v[sl], "rho": sys.rho[sl], "p": sys.p[sl]}
    return out


class SeriesRecorder:
    """Global diagnostics every `time.series_every` steps: /series in run.h5."""

    NAMES = ("time", "step", "dt", "kinetic_energy", "max_speed", "max_mach", "max_density_deviation")

    def __init__(self, log: logging.Logger):
        self.rows: list[tuple] = []
        self.log = log
        self.max_mach = 0.0
        self.max_density_deviation = 0.0
        self.mach_warned = False

    def __call__(self, sim: Simulation) -> None:
        sys = sim.system
        sys.ensure_fresh(sim.t)
        vmax = float(np.sqrt((sys.v[: sys.nf] ** 2).sum(1).max()))
        mach = vmax / sim.scene.c0
        dev = sys.max_density_deviation()
        self.max_mach = max(self.max_mach, mach)
        self.max_density_deviation = max(self.max_density_deviation, dev)
        if mach > MACH_LIMIT and not self.mach_warned:
            self.mach_warned = True
            self.log.warning(f"t = {sim.t:.4g} s: Mach number {mach:.3f} exceeds {MACH_LIMIT}; "
                             f"raise fluid.sound_speed (now {sim.scene.c0:.3g} m/s) for a weakly-compressible flow")
        self.rows.append((sim.t, sim.step, sim.dt, sys.kinetic_energy(), vmax, mach, dev))

    def flush(self, record: RunRecord) -> None:
        if self.rows:
            cols = np.array(self.rows, float)
            record.append_series("series", {k: cols[:, i] for i, k in enumerate(self.NAMES)})
            self.rows = []


class BodyRecorder:
    """Every step: each body's state, accelerations and fluid loads (time t, rates fresh at t)."""

    def __init__(self, sim: Simulation):
        self.bodies = sim.bodies
        self.rows = [[] for _ in sim.bodies.bodies]
        self.all_rows = [[] for _ in sim.bodies.bodies]

    def __call__(self, sim: Simulation) -> None:
        sim.system.ensure_fresh(sim.t)  # the next step's first stage reuses this evaluation
        bc = self.bodies
        for k in range(len(bc.bodies)):
            row = (sim.t, *bc.q[k], *bc.qdot[k], *bc.qddot[k], *bc.force[k], bc.moment[k])
            self.rows[k].append(row)
            self.all_rows[k].append(row)

    def flush(self, record: RunRecord) -> None:
        for k, body in enumerate(self.bodies.bodies):
            if not self.rows[k]:
                continue
            a = np.array(self.rows[k], float)
            record.append_series(f"bodies/{body.name}", {
                "time": a[:, 0], "position": a[:, 1:3], "angle": a[:, 3], "velocity": a[:, 4:6],
                "omega": a[:, 6], "acceleration": a[:, 7:9], "angular_acceleration": a[:, 9],
                "force": a[:, 10:12], "moment": a[:, 12]})
            self.rows[k] = []

    def write_csv(self, run_dir: Path) -> None:
        (run_dir / "bodies").mkdir(exist_ok=True)
        for k, body in enumerate(self.bodies.bodies):
            with open(run_dir / "bodies" / f"{body.name}.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow([f"{n} [{u}]" for n, u in zip(BODY_FIELDS, BODY_UNITS)])
                w.writerows(("%.9g" % v for v in row) for row in self.all_rows[k])


class StabilityCheck:
    """Fatal conditions, checked every few steps: non-finite fields, fluid leaving the domain."""

    def __init__(self, scene: Scene):
        self.lower = np.array(scene.grid_lower)
        self.upper = np.array(scene.grid_upper)

    def __call__(self, sim: Simulation) -> None:
        from .kernels.fluid import count_nonfinite

        sys = sim.system
        nf = sys.nf
        bad = count_nonfinite(sys.rho[:nf]) + count_nonfinite(sys.v[:nf].reshape(-1))
        if bad:
            raise InstabilityError(
                f"non-finite density or velocity in {bad} values at t = {sim.t:.6g} s (step {sim.step}). "
                "Likely cause: time step too large or sound speed too low; lower numerics.cfl or raise fluid.sound_speed")
        x = sys.x[:nf]
        out = np.count_nonzero((x < self.lower).any(1) | (x > self.upper).any(1))
        if out:
            raise InstabilityError(
                f"{out} fluid particles left the domain at t = {sim.t:.6g} s. Likely cause: particles "
                "crossed a wall (refine numerics.dx, lower numerics.cfl) or the tank is too low for the splash")


class Progress:
    """Rich progress bar on a terminal; nothing (a final line only) when quiet or piped."""

    def __init__(self, t0: float, t_end: float, enabled: bool):
        self.t0, self.t_end = t0, t_end
        self.bar = None
        if enabled:
            from rich.progress import BarColumn, Progress as RichProgress, TextColumn, TimeRemainingColumn

            self.bar = RichProgress(TextColumn("[bold]t = {task.fields[t]:.4f} s"), BarColumn(),
                                    TextColumn("step {task.fields[step]}  dt {task.fields[dt]:.2e}  {task.fields[rate]:.0f} steps/s"),
                                    TimeRemainingColumn(), transient=True)
            self.task = self.bar.add_task("run", total=t_end - t0, t=t0, step=0, dt=0.0, rate=0.0)
            self.bar.start()
        self.wall0 = time.perf_counter()

    def __call__(self, sim: Simulation) -> None:
        if self.bar is not None:
            rate = sim.step / max(time.perf_counter() - self.wall0, 1e-9)
            self.bar.update(self.task, completed=sim.t - self.t0, t=sim.t, step=sim.step, dt=sim.dt, rate=rate)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


def _logger(run_dir: Path, console: bool) -> logging.Logger:
    log = logging.getLogger(f"sphfloat.{run_dir}")
    log.setLevel(logging.INFO)
    log.propagate = False
    fh = logging.FileHandler(run_dir / "run.log")
    fh.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    log.addHandler(fh)
    if console:
        sh = logging.StreamHandler()
        sh.setLevel(logging.WARNING)
        sh.setFormatter(logging.Formatter("warning: %(message)s"))
        log.addHandler(sh)
    return log


def execute(case: Case, run_dir: Path | None = None, quiet: bool = False, progress: bool | None = None,
            scene: Scene | None = None) -> dict:
    """Run a case to its end (or failure) and return the summary (also written to summary.json)."""
    scene = scene if scene is not None else build_scene(case)
    run_dir = Path(run_dir) if run_dir is not None else default_run_dir(case)
    run_dir.mkdir(parents=True, exist_ok=True)
    case_yaml = case_to_yaml(case)
    (run_dir / "case.resolved.yaml").write_text(case_yaml)
    log = _logger(run_dir, console=not quiet)
    for w in scene.warnings:
        log.warning(w)
    log.info(f"sph_floating run of '{case.name}': {scene.n_particles} particles ({scene.n_fluid} fluid), "
             f"c0 = {scene.c0:.4g} m/s, h = {scene.h:.4g} m; components: {', '.join(scene.components)}")

    sim = Simulation(scene)
    record = RunRecord(run_dir / "run.h5", case_yaml, [(g.name, g.size) for g in scene.groups])
    vtu = VTUSeries(run_dir, [g.name for g in scene.groups]) if case.output.vtu else None
    series = SeriesRecorder(log)
    bodies = BodyRecorder(sim) if sim.bodies else None
    last_snapshot = [None]

    def snapshot(s: Simulation) -> None:
        s.system.ensure_fresh(s.t)
        fields = group_fields(s)
        record.snapshot(s.t, s.step, fields)
        series.flush(record)
        if bodies:
            bodies.flush(record)
        if vtu:
            vtu.write(s.t, fields)
        last_snapshot[0] = s.step

    if bodies:
        sim.add_callback(IterationInterval(1), bodies)
    sim.add_callback(IterationInterval(case.time.series_every), series)
    sim.add_callback(IterationInterval(10), StabilityCheck(scene))
    sim.add_callback(TimeInterval(case.time.output_every, case.time.start), snapshot)
    show = (not quiet and os.isatty(1)) if progress is None else progress
    prog = Progress(case.time.start, case.time.t_end, show)
    sim.add_callback(WallTimeInterval(0.25), prog)

    if bodies:
        bodies(sim)
    series(sim)
    snapshot(sim)
    wall0 = time.perf_counter()
    status, reason, exit_code = "completed", "reached t_end", 0
    try:
        sim.run()
    except InstabilityError as exc:
        status, reason, exit_code = "unstable", str(exc), 1
        log.error(reason)
    except KeyboardInterrupt:
        status, reason, exit_code = "interrupted", "interrupted by the user (Ctrl-C)", 130
        log.warning(reason)
    finally:
        prog.stop()
        wall = time.perf_counter() - wall0
        if last_snapshot[0] != sim.step:
            try:
                snapshot(sim)
            except Exception:  # a non-finite state still gets its series written
                series.flush(record)
        summary = {
            "case": case.name, "status": status, "exit_reason": reason, "exit_code": exit_code,
            "wall_time_s": wall, "loop_wall_time_s": sim.loop_wall, "steps": sim.step,
            "rhs_evaluations": sim.system.n_evaluations,
            "particles": scene.n_particles, "fluid_particles": scene.n_fluid,
            "final_time": sim.t, "start_time": case.time.start, "t_end": case.time.t_end,
            "dx": scene.dx, "h": scene.h, "sound_speed": scene.c0,
            "min_dt": sim.min_dt if math.isfinite(sim.min_dt) else None,
            "dt_limiter_steps": sim.limiter_steps,
            "max_mach": series.max_mach, "max_density_deviation": series.max_density_deviation,
            "particle_steps_per_s": scene.n_particles * sim.step / max(sim.loop_wall, 1e-9),
            "warnings": list(scene.warnings) + (["Mach number exceeded 0.1"] if series.mach_warned else []),
            "run_dir": str(run_dir),
        }
        record.close(status, summary)
        if bodies:
            bodies.write_csv(run_dir)
        tmp = run_dir / "summary.json.tmp"
        tmp.write_text(json.dumps(summary, indent=2))
        os.replace(tmp, run_dir / "summary.json")
        log.info(f"{status}: {reason}; {sim.step} steps in {wall:.1f} s")
        for hnd in list(log.handlers):
            hnd.close()
            log.removeHandler(hnd)
    return summary
