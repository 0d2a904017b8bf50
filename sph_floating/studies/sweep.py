"""`sphfloat sweep SWEEP.yaml`: one case over a grid (or list) of overrides, each point a run in
its own process: local processes by default, a Dask cluster with --scheduler. sweep.csv collects
the summaries.

SWEEP.yaml:
  case: cases/dam_break.yaml          # relative to the sweep file (or else to the working directory)
  set: {time.t_end: 0.05, output.vtu: false}      # overrides of every point
  grid: {fluid.sound_speed: [20, 30], numerics.dx: [0.01, 0.005]}   # every combination, or
  points: [{fluid.sound_speed: 20}, {fluid.sound_speed: 30, numerics.dx: 0.005}]
  out: runs/my-sweep                  # optional; default runs/sweep-<name>-<timestamp>
"""

from __future__ import annotations

import copy
import csv
import datetime
import itertools
import json
import sys
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..case.loading import apply_overrides, format_validation_error, load_case_data, validate_case
from ..errors import CaseError, SphFloatError, UsageError

# summary.json keys first in sweep.csv, in this order; the rest follow sorted
LEADING = ("status", "exit_code", "wall_time_s", "steps", "particles", "fluid_particles", "final_time", "dx",
           "sound_speed", "min_dt", "max_mach", "max_density_deviation", "particle_steps_per_s", "exit_reason")


class SweepSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)

    case: str = Field(min_length=1, description="Case file, relative to the sweep file.")
    base: dict[str, Any] = Field(default_factory=dict, alias="set", description="Overrides of every point.")
    grid: dict[str, list[Any]] | None = Field(None, description="PATH: [values]; every combination is a point.")
    points: list[dict[str, Any]] | None = Field(None, description="Points, each a mapping PATH: value.")
    out: str | None = Field(None, description="Sweep directory.")


def load_spec(path: Path) -> SweepSpec:
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise UsageError(f"{path}: cannot read the sweep file ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        raise UsageError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise UsageError(f"{path}: a sweep file must be a YAML mapping with case, set and grid or points")
    try:
        spec = SweepSpec.model_validate(data)
    except ValidationError as exc:
        raise UsageError(f"{path}:\n" + format_validation_error(exc)) from None
    if (spec.grid is None) == (spec.points is None):
        raise UsageError(f"{path}: give exactly one of grid (every combination) or points (a list)")
    if spec.grid is not None and any(not v for v in spec.grid.values()):
        raise UsageError(f"{path}: grid: every parameter needs at least one value")
    return spec


def expand(spec: SweepSpec) -> list[dict[str, Any]]:
    if spec.points is not None:
        return [dict(p) for p in spec.points]
    keys = list(spec.grid)
    return [dict(zip(keys, combo)) for combo in itertools.product(*(spec.grid[k] for k in keys))]


def describe(point: dict[str, Any]) -> str:
    return " ".join(f"{k}={json.dumps(v)}" for k, v in point.items())


def resolve_case(spec: SweepSpec, sweep_file: Path) -> Path:
    for candidate in (Path(sweep_file).parent / spec.case, Path(spec.case)):
        if candidate.is_file():
            return candidate
    raise UsageError(f"{sweep_file}: case {spec.case!r} not found next to the sweep file nor in the working directory")


def prepare(sweep_file: Path, out: Path | None = None) -> tuple[list[dict], list[dict], Path]:
    """Validate every point (before anything runs); returns (points, case data per point, sweep dir)."""
    spec = load_spec(sweep_file)
    data = load_case_data(resolve_case(spec, sweep_file))
    points = expand(spec)
    cases = []
    for i, point in enumerate(points):
        d = apply_overrides(copy.deepcopy(data), [*spec.base.items(), *point.items()])
        try:
            validate_case(d)
        except CaseError as exc:
            raise CaseError(f"sweep point {i} ({describe(point)}):\n{exc}") from None
        cases.append(d)
    if out is None and spec.out:
        out = Path(spec.out)
    if out is None:
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        out = Path("runs") / f"sweep-{Path(sweep_file).stem}-{stamp}"
    return points, cases, Path(out).resolve()  # absolute: Dask workers have their own working directory


def run_point(case_data: dict, run_dir: str) -> dict:
    """One point, in a worker process. Never raises: a failure is a row of the CSV."""
    from ..run import execute

    try:
        return execute(validate_case(case_data), Path(run_dir), quiet=True, progress=False)
    except Exception as exc:  # noqa: BLE001  (geometry errors surface only when the scene is built)
        code = exc.exit_code if isinstance(exc, SphFloatError) else 1  # anything else is a bug
        return {"status": "error", "exit_code": code, "exit_reason": f"{type(exc).__name__}: {exc}", "run_dir": run_dir}


def _local(jobs: list[tuple[dict, str]], workers: int):
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    # spawn, not fork: the parent may already run numba's thread pool, which does not survive a fork
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
    try:
        futures = {pool.submit(run_point, *job): i for i, job in enumerate(jobs)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _dask(jobs: list[tuple[dict, str]], address: str):
    try:
        from dask.distributed import Client, as_completed
    except ImportError:
        raise UsageError("--scheduler needs dask.distributed: pip install 'sph_floating[dask]' "
                         "(or leave out --scheduler to use local processes)") from None
    try:
        client = Client(address, timeout="20s")
    except (OSError, TimeoutError) as exc:
        raise UsageError(f"--scheduler {address}: cannot connect ({exc})") from None
    with client:
        futures = {client.submit(run_point, *job, pure=False): i for i, job in enumerate(jobs)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()


def flatten(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        elif isinstance(v, (list, tuple)):
            out[key] = "; ".join(map(str, v))
        else:
            out[key] = v
    return out


def write_csv(rows: list[dict], path: Path, first: list[str]) -> Path:
    keys = list(dict.fromkeys(first + [k for k in LEADING if any(k in r for r in rows)]))
    keys += sorted({k for r in rows for k in r} - set(keys))
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys, restval="")
        w.writeheader()
        w.writerows(rows)
    return path


def _warn_oversubscription(workers: int) -> None:
    """More numba threads than cores makes every parallel loop wait for a core: runs slow down many times."""
    import os

    import numba

    threads, cores = numba.config.NUMBA_NUM_THREADS, os.cpu_count() or 1
    if workers > 1 and workers * threads > cores:
        print(f"warning: {workers} workers x {threads} numba threads each > {cores} cores; set "
              f"NUMBA_NUM_THREADS={max(1, cores // workers)} for this sweep", file=sys.stderr)


def run_sweep(sweep_file: Path, out: Path | None = None, scheduler: str | None = None,
              workers: int = 1) -> tuple[list[dict], Path]:
    if workers < 1:
        raise UsageError(f"--workers: {workers} is not a positive number of processes")
    points, cases, out = prepare(sweep_file, out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(c, str(out / f"p{i:03d}")) for i, c in enumerate(cases)]
    if not scheduler:
        _warn_oversubscription(workers)
    results = _dask(jobs, scheduler) if scheduler else _local(jobs, workers)
    rows: list[dict | None] = [None] * len(jobs)
    for i, summary in results:
        print(f"p{i:03d} {describe(points[i])}: {summary['status']}"
              + (f", {summary['steps']} steps, {summary['wall_time_s']:.1f} s" if "steps" in summary else
                 f": {summary['exit_reason']}"), flush=True)
        rows[i] = {"point": f"p{i:03d}", **points[i], **flatten(summary), "run_dir": jobs[i][1]}
    params = list(dict.fromkeys(k for p in points for k in p))
    path = write_csv(rows, out / "sweep.csv", ["point", *params])
    return rows, path
