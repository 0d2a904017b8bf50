"""The errors sph_floating raises on purpose, each with the exit code `sphfloat` gives it.

Anything else that escapes a command is a bug: the command line shows its traceback (exit 1).
This module imports nothing of the package, so every layer can raise these.
"""

from __future__ import annotations


class SphFloatError(Exception):
    """An expected failure whose message says what went wrong and what to do; no traceback."""

    exit_code = 1


class UserError(SphFloatError):
    """Input the user can fix (exit 2): the message names the field or argument, the bad value and
    what is allowed."""

    exit_code = 2


class CaseError(UserError):
    """A bad case file, `--set` override or reference section."""


class UsageError(UserError):
    """A bad command line, or a bad argument file of postprocess, export, sweep or convergence."""


class RunDirectoryBusy(UsageError):
    """The run directory already holds a run, or a run is writing it now."""


class RunError(SphFloatError):
    """A run that failed for physical reasons (exit 1), e.g. an instability."""


class OutputError(SphFloatError):
    """The run directory or an output cannot be written (exit 1): permissions, a full disk."""


def describe_os_error(exc: OSError) -> str:
    """One line: the file and the system's reason (h5py's errors carry no errno, only a message)."""
    reason = exc.strerror or str(exc)
    return f"{exc.filename}: {reason}" if exc.filename else reason
