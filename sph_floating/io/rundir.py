"""The run directory: created, checked writable, and held by one run at a time.

A run holds an exclusive flock on RUN_DIR/run.lock while it writes. The kernel drops the lock
when the process ends in any way (SIGKILL included), so a killed run leaves no stale lock and
`--resume` can continue it. A new run also refuses a directory that already has a run.h5:
it would overwrite that run.
"""

from __future__ import annotations

import datetime
import os
import socket
from pathlib import Path

from ..errors import OutputError, RunDirectoryBusy, describe_os_error

try:
    import fcntl
except ImportError:  # not POSIX: runs go unlocked, only the run.h5 check guards the directory
    fcntl = None

LOCK_NAME = "run.lock"
RECORD_NAME = "run.h5"


class RunDirectoryLock:
    """Held while a run writes its directory; release() when the run has closed its outputs."""

    def __init__(self, run_dir: Path, handle):
        self.run_dir = run_dir
        self.handle = handle

    def release(self) -> None:
        if self.handle is None:
            return
        try:
            # unlink before unlocking: a run waiting for the lock then finds a fresh file
            (self.run_dir / LOCK_NAME).unlink(missing_ok=True)
        except OSError:
            pass  # the lock file is harmless once unlocked
        self.handle.close()
        self.handle = None


def claim_run_dir(run_dir: Path, resume: bool = False) -> RunDirectoryLock:
    """Create run_dir if needed and lock it for this run.

    Raises OutputError (exit 1) if the directory cannot be created or written, RunDirectoryBusy
    (exit 2) if another run holds it, or, unless resuming, if a run already wrote its run.h5 there.
    """
    run_dir = Path(run_dir)
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{run_dir}: cannot create the run directory ({_reason(exc, run_dir)})") from None
    handle = _lock(run_dir)
    if not resume and (run_dir / RECORD_NAME).exists():
        RunDirectoryLock(run_dir, handle).release()
        raise RunDirectoryBusy(f"{run_dir}: a run is already there ({RECORD_NAME}); choose another --out, "
                               f"or continue that run with `sphfloat run --resume {run_dir}`")
    if handle is not None:
        handle.seek(0)
        handle.truncate()
        handle.write(_holder_line())
        handle.flush()
    return RunDirectoryLock(run_dir, handle)


def _lock(run_dir: Path):
    """The open, exclusively locked run.lock (None where file locks are not available)."""
    path = run_dir / LOCK_NAME
    while True:
        try:
            handle = open(path, "a+")  # noqa: SIM115  (held open for the whole run: the lock lives with it)
        except OSError as exc:
            raise OutputError(f"{run_dir}: cannot write in the run directory ({_reason(exc, run_dir)})") from None
        if fcntl is None:
            handle.close()
            return None
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip()
            handle.close()
            raise RunDirectoryBusy(f"{run_dir}: a run is in progress there ({holder or 'it holds ' + LOCK_NAME}); "
                                   "choose another --out, or wait until it ends") from None
        except OSError:  # a file system without locks (some network mounts): go on unlocked
            handle.close()
            return None
        try:
            same_file = os.fstat(handle.fileno()).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same_file = False
        if same_file:
            return handle
        handle.close()  # the previous holder released and removed it in between: lock the new one


def _reason(exc: OSError, run_dir: Path) -> str:
    """The system's reason, with the file only where it is not the run directory itself."""
    if exc.filename is not None and Path(exc.filename) == run_dir:
        return exc.strerror or str(exc)
    return describe_os_error(exc)


def _holder_line() -> str:
    stamp = datetime.datetime.now().isoformat(timespec="seconds")
    return f"pid {os.getpid()} on {socket.gethostname()} since {stamp}\n"
