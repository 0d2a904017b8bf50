"""`sphfloat` command line: run, validate, schema; postprocess, export, convergence, sweep.

Exit codes: 0 success; 1 the run failed (instability) or an output could not be written, and any
bug (with its traceback); 2 bad command line or case, or a run directory already in use;
130 interrupted. The error classes are in sph_floating.errors.
"""

from __future__ import annotations

import argparse
import sys
import traceback
from pathlib import Path

from . import __version__
from .errors import CaseError, OutputError, SphFloatError, UsageError, describe_os_error


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse exits 2 already; keep its message short
        self.print_usage(sys.stderr)
        print(f"sphfloat: error: {message}", file=sys.stderr)
        sys.exit(2)


def _verbose_flag() -> argparse.ArgumentParser:
    """`-v` for the top level and every subcommand: `sphfloat -v run X` and `sphfloat run X -v`.
    SUPPRESS as default, so a subcommand that is not given -v leaves the top level's value alone."""
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("-v", "--verbose", action="store_true", default=argparse.SUPPRESS,
                   help="show tracebacks on errors")
    return p


def _parser() -> argparse.ArgumentParser:
    verbose = _verbose_flag()
    p = _Parser(prog="sphfloat", description="2D SPH of free-surface water with floating rigid bodies.",
                parents=[verbose])
    p.add_argument("--version", action="version", version=f"sphfloat {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def command(name: str, help: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help, parents=[verbose])

    def case_args(sp):
        sp.add_argument("case", help="case file (YAML)")
        sp.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                        help="override a case field before validation, e.g. --set numerics.dx=0.01 (repeatable)")

    r = command("run", "run a case, or continue one with --resume RUN_DIR")
    r.add_argument("case", nargs="?", help="case file (YAML); not with --resume")
    r.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                   help="override a case field before validation, e.g. --set numerics.dx=0.01 (repeatable)")
    r.add_argument("--resume", type=Path, metavar="RUN_DIR",
                   help="continue RUN_DIR from its checkpoint (its case.resolved.yaml; --set time.t_end=... extends it)")
    r.add_argument("--out", type=Path,
                   help="run directory (default runs/<case>-<timestamp>); refused if it holds a run already")
    r.add_argument("--quiet", action="store_true", help="no progress display, only the final line")
    r.add_argument("--threads", type=int, help="numba threads (default: all cores)")

    case_args(command("validate", "validate a case, build its particles and print a summary"))

    s = command("schema", "write the JSON Schema of the case format")
    s.add_argument("-o", "--output", type=Path, help="file to write (default: standard output)")
    _post_parsers(command)
    return p


def _post_parsers(command) -> None:
    """Post-processing (sph_floating.postprocess) and study commands (sph_floating.studies)."""
    pp = command("postprocess", "plot body motions and loads, gauges and diagnostics of runs")
    pp.add_argument("run_dirs", nargs="+", type=Path, metavar="RUN_DIR", help="run directories; several overlay")
    pp.add_argument("--compare", action="append", default=[], type=Path, metavar="FILE.csv",
                    help="reference data to overlay (columns: time, then az, alpha, eta:<gauge>, ...; repeatable)")
    pp.add_argument("--filter", type=float, metavar="SECONDS",
                    help="low-pass the accelerations with a centred moving average of this width")
    pp.add_argument("--pdf", action="store_true", help="also write PDF figures")
    pp.add_argument("--out", type=Path, help="folder for the figures (default RUN_DIR/plots of the first run)")

    ex = command("export", "regenerate outputs of a run from its run.h5")
    ex.add_argument("run_dir", type=Path, metavar="RUN_DIR")
    ex.add_argument("--vtu", action="store_true", help="VTU snapshots and <group>.pvd (as output.vtu = true writes)")

    cv = command("convergence", "run a case at several dx and tabulate its reference error")
    cv.add_argument("case", help="case file (YAML) with a `reference:` section")
    cv.add_argument("--dx", type=float, nargs="+", required=True, metavar="DX", help="particle spacings [m]")
    cv.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                    help="override a case field of every run (repeatable)")
    cv.add_argument("--out", type=Path, help="study folder (default runs/convergence-<case>-<timestamp>)")

    sw = command("sweep", "run a case over a grid of overrides; summaries into sweep.csv")
    sw.add_argument("sweep_file", type=Path, metavar="SWEEP.yaml")
    sw.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler, e.g. tcp://host:8786 (needs dask.distributed)")
    sw.add_argument("--workers", type=int, default=1,
                    help="local processes at once (default 1: each run already uses every numba thread)")
    sw.add_argument("--out", type=Path, help="sweep folder (default: `out` of the sweep file, or runs/sweep-<name>-<timestamp>)")


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    verbose = getattr(args, "verbose", False)
    try:
        return _dispatch(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except SphFloatError as exc:
        if verbose:
            traceback.print_exc()
        print(_error_message(args, exc), file=sys.stderr)
        return exc.exit_code
    except OSError as exc:  # the system refused a read or write (permissions, full disk): not a bug
        if verbose:
            traceback.print_exc()
        print(f"sphfloat: error: {describe_os_error(exc)}", file=sys.stderr)
        return 1
    # any other exception is a bug: Python prints its traceback and exits 1


def _error_message(args, exc: SphFloatError) -> str:
    text = str(exc)
    if isinstance(exc, CaseError):
        where = getattr(args, "case", None) or getattr(args, "sweep_file", None)
        return f"sphfloat: error in {where or 'the case'}:\n" + _indent(text)
    first, _, rest = text.partition("\n")
    return f"sphfloat: error: {first}" + ("\n" + _indent(rest) if rest else "")


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.splitlines())


def _dispatch(args) -> int:
    if args.command == "schema":
        from .case.loading import json_schema

        text = json_schema()
        if args.output:
            args.output.parent.mkdir(parents=True, exist_ok=True)
            args.output.write_text(text + "\n")
            print(f"wrote {args.output}")
        else:
            print(text)
        return 0
    if args.command in ("postprocess", "export", "convergence", "sweep"):
        return _dispatch_post(args)

    from .case.loading import load_case

    if args.command == "run" and args.resume is not None:
        if args.case is not None or args.out is not None:
            raise UsageError("--resume RUN_DIR takes neither a case file nor --out: the run directory has both")
        if not (args.resume / "checkpoint.h5").exists():
            raise UsageError(f"--resume {args.resume}: no checkpoint.h5 there (is it a run directory?)")
        args.case, args.out = args.resume / "case.resolved.yaml", args.resume
    elif args.command == "run" and args.case is None:
        raise UsageError("run: give a case file, or --resume RUN_DIR")
    if args.command == "run" and args.resume is not None:
        from .case.loading import load_run_case

        case, notes = load_run_case(args.resume, args.set)
        for note in notes:
            print(f"note: {note}", file=sys.stderr)
    else:
        case = load_case(args.case, args.set)
    if args.command == "validate":
        from .report import validate_report

        print(validate_report(case))
        return 0
    if args.command == "run":
        if args.threads:
            import numba

            if not 1 <= args.threads <= numba.config.NUMBA_NUM_THREADS:
                raise UsageError(f"--threads: {args.threads} is not between 1 and {numba.config.NUMBA_NUM_THREADS}")
            numba.set_num_threads(args.threads)
        from .build import build_scene
        from .run import default_run_dir, execute

        scene = build_scene(case)  # geometry errors surface before a run directory exists
        out = args.out if args.out is not None else default_run_dir(case)
        try:
            summary = execute(case, out, quiet=args.quiet, scene=scene, resume=args.resume is not None)
        except OSError as exc:  # a write failed mid-run: a full disk, the directory removed, ...
            raise OutputError(f"{out}: the run stopped, an output could not be written "
                              f"({describe_os_error(exc)})") from exc
        print(f"{summary['status']}: {summary['exit_reason']}; t = {summary['final_time']:.6g} s, "
              f"{summary['steps']} steps, {summary['wall_time_s']:.1f} s wall, "
              f"{summary['particle_steps_per_s']:.3g} particle-steps/s -> {summary['run_dir']}")
        return summary["exit_code"]
    raise UsageError(f"unknown command {args.command}")


def _dispatch_post(args) -> int:
    if args.command == "postprocess":
        from .postprocess.compare import read_compare
        from .postprocess.figures import postprocess
        from .postprocess.rundata import load_run

        if args.filter is not None and not args.filter > 0:
            raise UsageError(f"--filter: the window must be a positive number of seconds, got {args.filter}")
        runs = [load_run(d) for d in args.run_dirs]
        compares = [read_compare(c) for c in args.compare]
        for path in postprocess(runs, args.out or args.run_dirs[0] / "plots", compares, args.filter, args.pdf):
            print(path)
        return 0
    if args.command == "export":
        from .postprocess.export import export_vtu

        if not args.vtu:
            raise UsageError("export: name what to export: --vtu")
        for path in export_vtu(args.run_dir):
            print(path)
        return 0
    if args.command == "convergence":
        from .studies.convergence import markdown_table, run_study

        study = run_study(args.case, args.dx, args.set, args.out)
        print(markdown_table(study))
        for path in study.files:
            print(path)
        return 0
    from .studies.sweep import run_sweep

    rows, path = run_sweep(args.sweep_file, args.out, args.scheduler, args.workers)
    print(path)
    return 0 if all(r["status"] == "completed" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
