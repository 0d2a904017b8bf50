"""`sphfloat` command line: run, validate, schema.

Exit codes: 0 success, 1 the run failed (instability), 2 bad command line or case, 130 interrupted.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import __version__


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse exits 2 already; keep its message short
        self.print_usage(sys.stderr)
        print(f"sphfloat: error: {message}", file=sys.stderr)
        sys.exit(2)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="sphfloat", description="2D SPH of free-surface water with floating rigid bodies.")
    p.add_argument("--version", action="version", version=f"sphfloat {__version__}")
    p.add_argument("-v", "--verbose", action="store_true", help="show tracebacks on errors")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def case_args(sp):
        sp.add_argument("case", help="case file (YAML)")
        sp.add_argument("--set", action="append", default=[], metavar="PATH=VALUE",
                        help="override a case field before validation, e.g. --set numerics.dx=0.01 (repeatable)")
        sp.add_argument("-v", "--verbose", action="store_true", help="show tracebacks on errors")

    r = sub.add_parser("run", help="run a case")
    case_args(r)
    r.add_argument("--out", type=Path, help="run directory (default runs/<case>-<timestamp>)")
    r.add_argument("--quiet", action="store_true", help="no progress display, only the final line")
    r.add_argument("--threads", type=int, help="numba threads (default: all cores)")

    v = sub.add_parser("validate", help="validate a case, build its particles and print a summary")
    case_args(v)

    s = sub.add_parser("schema", help="write the JSON Schema of the case format")
    s.add_argument("-o", "--output", type=Path, help="file to write (default: standard output)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return _dispatch(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001
        from .case.loading import CaseError

        if isinstance(exc, (CaseError, UsageError, ValueError)):
            if args.verbose:
                raise
            print(f"sphfloat: error in {getattr(args, 'case', 'arguments')}:\n" + _indent(str(exc)), file=sys.stderr)
            return 2
        raise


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

    from .case.loading import load_case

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
        from .run import execute

        scene = build_scene(case)  # geometry errors surface before a run directory exists
        summary = execute(case, args.out, quiet=args.quiet, scene=scene)
        print(f"{summary['status']}: {summary['exit_reason']}; t = {summary['final_time']:.6g} s, "
              f"{summary['steps']} steps, {summary['wall_time_s']:.1f} s wall, "
              f"{summary['particle_steps_per_s']:.3g} particle-steps/s -> {summary['run_dir']}")
        return summary["exit_code"]
    raise UsageError(f"unknown command {args.command}")


if __name__ == "__main__":
    sys.exit(main())
