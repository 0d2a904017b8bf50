"""Error classes, exit codes and -v: exit 2 only for what the user can fix, a traceback for bugs,
and no module but the command line imports the command line."""

import ast
import errno
from pathlib import Path

import pytest

import sph_floating
from sph_floating import errors
from sph_floating.cli import _parser, main
from sph_floating.simulation import InstabilityError

PACKAGE = Path(sph_floating.__file__).parent

CASE = """
name: t
tank: {length: 1.0, height: 0.5}
fluid: {blocks: [{x: [0.0, 0.5], z: [0.0, 0.2]}]}
numerics: {dx: 0.02}
time: {t_end: 0.01, output_every: 0.005}
"""


@pytest.fixture
def case_file(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(CASE)
    return str(path)


@pytest.mark.parametrize("cls, code", [
    (errors.CaseError, 2), (errors.UsageError, 2), (errors.RunDirectoryBusy, 2),
    (errors.RunError, 1), (errors.OutputError, 1), (InstabilityError, 1),
])
def test_exit_code_of_each_error_class(cls, code):
    assert cls.exit_code == code


def test_only_user_errors_exit_2():
    user = {errors.CaseError, errors.UsageError, errors.RunDirectoryBusy}
    assert all(issubclass(c, errors.UserError) for c in user)
    assert not issubclass(errors.RunError, errors.UserError)
    assert not issubclass(errors.OutputError, errors.UserError)
    assert issubclass(InstabilityError, errors.RunError)


def _imported_modules(path: Path) -> set[str]:
    """Absolute names of the sph_floating modules a file imports (relative imports resolved)."""
    package = ".".join(("sph_floating", *path.relative_to(PACKAGE).parent.parts))
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            module = ".".join([*base, node.module] if node.module else base)
            names.add(module)
            names.update(f"{module}.{a.name}" for a in node.names)
    return names


def test_no_module_imports_the_command_line():
    importers = [p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py")
                 if p.name != "cli.py" and "sph_floating.cli" in _imported_modules(p)]
    assert importers == []


def test_import_scan_sees_relative_imports():
    """The scan above would miss nothing: it resolves `from ..errors import X` to sph_floating.errors."""
    assert "sph_floating.errors" in _imported_modules(PACKAGE / "postprocess" / "rundata.py")
    assert "sph_floating.errors" in _imported_modules(PACKAGE / "cli.py")


@pytest.mark.parametrize("argv, verbose", [
    (["-v", "validate", "x.yaml"], True),
    (["validate", "x.yaml", "-v"], True),
    (["--verbose", "run", "x.yaml"], True),
    (["run", "x.yaml", "--verbose"], True),
    (["postprocess", "d", "-v"], True),
    (["-v", "sweep", "s.yaml"], True),
    (["validate", "x.yaml"], False),
])
def test_verbose_flag_before_or_after_the_command(argv, verbose):
    assert getattr(_parser().parse_args(argv), "verbose", False) is verbose


def test_case_error_exits_2_without_traceback(case_file, capsys):
    assert main(["validate", case_file, "--set", "numerics.dx=-1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"sphfloat: error in {case_file}:\n  numerics.dx:")
    assert "Traceback" not in err


@pytest.mark.parametrize("where", ["before", "after"])
def test_verbose_shows_the_traceback_and_keeps_the_exit_code(case_file, capsys, where):
    args = ["validate", case_file, "--set", "numerics.dx=-1"]
    assert main(["-v", *args] if where == "before" else [*args, "-v"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" in err and "CaseError" in err and "numerics.dx" in err


def test_usage_error_is_one_line(tmp_path, capsys):
    assert main(["postprocess", str(tmp_path / "missing")]) == 2
    err = capsys.readouterr().err
    assert err == f"sphfloat: error: {tmp_path / 'missing'}: not a directory (give a run directory written by `sphfloat run`)\n"


def test_a_bug_is_not_reported_as_a_bad_case(case_file, monkeypatch):
    """A ValueError from the code (not from the case) escapes main: Python shows it, exit 1."""
    import sph_floating.report

    def broken(case):
        raise ValueError("an internal inconsistency")

    monkeypatch.setattr(sph_floating.report, "validate_report", broken)
    with pytest.raises(ValueError, match="an internal inconsistency"):
        main(["validate", case_file])


def test_an_os_error_is_one_line_with_exit_1(tmp_path, capsys, monkeypatch):
    """The system refusing a write (here: the schema's output) is not a bug: one line, exit 1."""
    def full(self, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device", str(self))

    monkeypatch.setattr(Path, "write_text", full)
    out = tmp_path / "schema.json"
    assert main(["schema", "-o", str(out)]) == 1
    assert capsys.readouterr().err == f"sphfloat: error: {out}: No space left on device\n"


@pytest.mark.parametrize("exc, text", [
    (OSError(errno.EACCES, "Permission denied", "/x/run.h5"), "/x/run.h5: Permission denied"),
    (OSError(errno.ENOSPC, "No space left on device"), "No space left on device"),
    (OSError("Unable to create file (errno = 28)"), "Unable to create file (errno = 28)"),
])
def test_describe_os_error(exc, text):
    assert errors.describe_os_error(exc) == text
