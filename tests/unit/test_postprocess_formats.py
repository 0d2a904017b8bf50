"""Postprocessing formats without a run: the --compare file and the sweep's flattened summary."""

import pytest

from sph_floating.components.bodies import CSV_FIELDS, CSV_UNITS
from sph_floating.errors import UsageError
from sph_floating.postprocess.compare import read_compare
from sph_floating.studies.sweep import flatten


def test_compare_format(tmp_path):
    f = tmp_path / "ref.csv"
    f.write_text("# Xu et al. (1998), digitised\ntime [s],az [m/s2],alpha:box,eta:g1\n"
                 "0.0,1.0,,0.0\n0.1,2.0,3.0,\n\n0.2,nan,4.0,0.5\n")
    cmp = read_compare(f)
    cols = {(c.quantity, c.target): c for c in cmp.columns}
    assert set(cols) == {("az", None), ("alpha", "box"), ("eta", "g1")}
    assert cols[("az", None)].values.tolist() == [1.0, 2.0]  # missing cells dropped
    assert cols[("alpha", "box")].time.tolist() == [0.1, 0.2]
    assert cmp.find("alpha", "box") and not cmp.find("alpha", "other") and cmp.find("az", "any")
    # a run's own body CSV is a compare file
    f.write_text(",".join(f"{n} [{u}]" for n, u in zip(CSV_FIELDS, CSV_UNITS)) + "\n" + ",".join(["0"] * 13) + "\n")
    assert [c.quantity for c in read_compare(f).columns] == list(CSV_FIELDS[1:])
    for text, msg in (("t,speed\n0,1\n", "unknown quantity 'speed'"), ("t,az\n", "at least one data line"),
                      ("t,az\n0,x\n", "line 2: 'x' is not a number")):
        f.write_text(text)
        with pytest.raises(UsageError, match=msg):
            read_compare(f)


def test_flatten_summary_for_csv():
    assert flatten({"a": 1, "d": {"cfl": 3, "force": 4}, "w": ["x", "y"]}) == {
        "a": 1, "d.cfl": 3, "d.force": 4, "w": "x; y"}


def test_a_read_meeting_a_write_is_tried_again_and_a_missing_object_is_not(tmp_path, monkeypatch):
    """h5py raises KeyError, not OSError, for an object a running run has listed but not yet written
    out ("len not positive after adjustment for EOA"): the reader tries again. An object that does
    not exist is a bug in the reader, not a write in progress: it is raised at once."""
    from sph_floating.postprocess import rundata

    monkeypatch.setattr(rundata, "RETRY_WAIT_S", 0.0)
    calls = []

    def racing():
        calls.append(1)
        if len(calls) < 3:
            raise KeyError("Unable to synchronously open object (len not positive after adjustment for EOA)")
        return "read"

    assert rundata._tried(tmp_path / "run.h5", racing) == "read" and len(calls) == 3

    def missing():
        calls.append(1)
        raise KeyError("Unable to synchronously open object (object 'series' doesn't exist)")

    calls.clear()
    with pytest.raises(KeyError):
        rundata._tried(tmp_path / "run.h5", missing)
    assert len(calls) == 1
