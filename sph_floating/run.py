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
from .io.checkpoint import read_checkpoint, write_checkpoint
from .io.record import RunRecord
from .io.rundir import claim_run_dir
from .io.vtu import VTUSeries
from .schedules import IterationInterval, TimeInterval, WallTimeInterval
from .diagnostics import Diagnostics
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

    def state(self) -> dict:
        return {"max_mach": self.max_mach, "max_density_deviation": self.max_density_deviation,
                "mach_warned": self.mach_warned}

    def restore(self, state: dict) -> None:
        self.max_mach, self.max_density_deviation = state["max_mach"], state["max_density_deviation"]
        self.mach_warned = state["mach_warned"]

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

    def __call__(self, sim: Simulation) -> None:
        sim.system.ensure_fresh(sim.t)  # the next step's first stage reuses this evaluation
        bc = self.bodies
        for k in range(len(bc.bodies)):
            row = (sim.t, *bc.q[k], *bc.qdot[k], *bc.qddot[k], *bc.force[k], bc.moment[k])
            self.rows[k].append(row)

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

    def write_csv(self, run_dir: Path, record: RunRecord) -> None:
        """bodies/<name>.csv from run.h5 (the whole history, also across a resume)."""
        (run_dir / "bodies").mkdir(exist_ok=True)
        for body in self.bodies.bodies:
            g = record.f[f"bodies/{body.name}"]
            cols = np.column_stack([g["time"][:], g["position"][:], g["angle"][:], g["velocity"][:], g["omega"][:],
                                    g["acceleration"][:], g["angular_acceleration"][:], g["force"][:], g["moment"][:]])
            with open(run_dir / "bodies" / f"{body.name}.csv", "w", newline="") as fh:
                w = csv.writer(fh)
                w.writerow([f"{n} [{u}]" for n, u in zip(BODY_FIELDS, BODY_UNITS)])
                w.writerows(("%.9g" % v for v in row) for row in cols)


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


def write_diagnostic(run_dir: Path, record: RunRecord, sim: Simulation, flagged: np.ndarray) -> None:
    """The state at failure, with the offending fluid particles marked: /diagnostic in run.h5 and
    diagnostic_fluid.vtu (point data `flagged`) for ParaView."""
    from .io.vtu import write_vtu

    sys = sim.system
    nf = sys.nf
    g = record.f.require_group("diagnostic")
    g.attrs["time"] = sim.t
    g.attrs["step"] = sim.step
    for key, arr in (("x", sys.x[:nf]), ("v", sys.v[:nf]), ("rho", sys.rho[:nf]), ("p", sys.p[:nf]),
                     ("flagged", flagged.astype(np.int8))):
        g.create_dataset(key, data=arr)
    record.flush()
    write_vtu(run_dir / "diagnostic_fluid.vtu", np.nan_to_num(sys.x[:nf]),
              {"pressure": np.nan_to_num(sys.p[:nf]), "density": np.nan_to_num(sys.rho[:nf]),
               "velocity": np.nan_to_num(sys.v[:nf]), "flagged": flagged.astype(np.int8)})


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
            scene: Scene | None = None, resume: bool = False) -> dict:
    """Run a case to its end (or failure) and return the summary (also written to summary.json).
    With resume, continue the run in run_dir from its checkpoint (case as given, e.g. a later t_end)."""
    scene = scene if scene is not None else build_scene(case)
    run_dir = Path(run_dir) if run_dir is not None else default_run_dir(case)
    run_dir_lock = claim_run_dir(run_dir, resume)  # refuses a directory another run holds or wrote
    case_yaml = case_to_yaml(case)
    (run_dir / "case.resolved.yaml").write_text(case_yaml)
    log = _logger(run_dir, console=not quiet)
    for w in scene.warnings:
        log.warning(w)
    log.info(f"sph_floating {'resumed' if resume else 'run'} of '{case.name}': {scene.n_particles} particles "
             f"({scene.n_fluid} fluid), c0 = {scene.c0:.4g} m/s, h = {scene.h:.4g} m; components: "
             f"{', '.join(scene.components)}")

    sim = Simulation(scene)
    series = SeriesRecorder(log)
    bodies = BodyRecorder(sim) if sim.bodies else None
    gauges = None
    if case.gauges is not None:
        from .components.gauges import GaugeRecorder

        gauges = GaugeRecorder(scene)
    diagnostics = Diagnostics(scene, log)
    schedules = {"snapshots": TimeInterval(case.time.output_every, case.time.start)}
    if gauges:
        schedules["gauges"] = TimeInterval(case.gauges.every, case.time.start)
    if resume:
        extra = read_checkpoint(run_dir, sim, schedules)
        series.restore(extra["series"])
        diagnostics.restore(extra["diagnostics"])
        record = RunRecord.reopen(run_dir / "run.h5", sim.t)
        record.f["case"][()] = case_yaml
        log.info(f"resumed at t = {sim.t:.6g} s, step {sim.step}")
    else:
        record = RunRecord(run_dir / "run.h5", case_yaml, [(g.name, g.size) for g in scene.groups])
    vtu = VTUSeries(run_dir, [g.name for g in scene.groups], record.f["snapshots/time"][:]) if case.output.vtu else None
    last_snapshot = [sim.step if resume else None]

    def flush_series() -> None:
        series.flush(record)
        if bodies:
            bodies.flush(record)
        if gauges:
            gauges.flush(record)

    def snapshot(s: Simulation) -> None:
        s.system.ensure_fresh(s.t)
        fields = group_fields(s)
        record.snapshot(s.t, s.step, fields)
        flush_series()
        if vtu:
            vtu.write(s.t, fields)
        last_snapshot[0] = s.step

    def checkpoint(s: Simulation) -> None:
        flush_series()
        record.flush()
        write_checkpoint(run_dir, s, schedules, {"series": series.state(), "diagnostics": diagnostics.state()})

    if bodies:
        sim.add_callback(IterationInterval(1), bodies)
    if gauges:
        sim.add_callback(schedules["gauges"], gauges)
    sim.add_callback(IterationInterval(case.time.series_every), series)
    sim.add_callback(IterationInterval(10), diagnostics)
    sim.add_callback(schedules["snapshots"], snapshot)
    sim.add_callback(WallTimeInterval(case.output.checkpoint_every), checkpoint)
    show = (not quiet and os.isatty(1)) if progress is None else progress
    prog = Progress(sim.t, case.time.t_end, show)
    sim.add_callback(WallTimeInterval(0.25), prog)

    if not resume:
        if bodies:
            bodies(sim)
        if gauges:
            gauges(sim)
        series(sim)
        snapshot(sim)
    wall0 = time.perf_counter()
    status, reason, exit_code = "completed", "reached t_end", 0
    try:
        sim.run()
    except InstabilityError as exc:
        status, reason, exit_code = "unstable", str(exc), 1
        log.error(reason)
        write_diagnostic(run_dir, record, sim, diagnostics.flagged)
    except KeyboardInterrupt:
        status, reason, exit_code = "interrupted", "interrupted by the user (Ctrl-C)", 130
        log.warning(reason)
    finally:
        prog.stop()
        wall = time.perf_counter() - wall0
        if status != "unstable":
            if last_snapshot[0] != sim.step and status == "completed":
                snapshot(sim)
            checkpoint(sim)  # the last consistent state: `--resume` continues from here
        else:
            flush_series()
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
            "warnings": list(scene.warnings) + (["Mach number exceeded 0.1"] if series.mach_warned else [])
            + diagnostics.warnings,
            "energy_drift": diagnostics.energy_drift,
            "fluid_in_bodies": diagnostics.fluid_in_bodies,
            "resumed": resume,
            "run_dir": str(run_dir),
        }
        if diagnostics.fluid_in_beach is not None:
            summary["fluid_in_beach"] = diagnostics.fluid_in_beach
        if bodies:
            bodies.write_csv(run_dir, record)
        if gauges:
            gauges.write_csv(run_dir / "gauges.csv", record)
        record.close(status, summary)
        tmp = run_dir / "summary.json.tmp"
        tmp.write_text(json.dumps(summary, indent=2))
        os.replace(tmp, run_dir / "summary.json")
        log.info(f"{status}: {reason}; {sim.step} steps in {wall:.1f} s")
        for hnd in list(log.handlers):
            hnd.close()
            log.removeHandler(hnd)
        run_dir_lock.release()
    return summary
