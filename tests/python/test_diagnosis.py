"""Tests of des.check("diagnosable") and des.diagnoser against des check diagnosable and
des diagnoser on the same inputs (see test_des.py for how ctest runs them)."""

import json

import pytest

import des
from des_command import run_des

# After the unobservable fault f, a then b repeated as without it; after g, c then d
# repeated, which only a faulty run does.
SYSTEM = {
    "name": "G",
    "events": [{"name": "f", "observable": False}, {"name": "g", "observable": False},
               "a", "b", "c", "d"],
    "states": ["0", "1", "2", "3", "4", "5"],
    "initial": "0",
    "transitions": [["0", "f", "1"], ["1", "a", "2"], ["2", "b", "2"], ["0", "a", "3"],
                    ["3", "b", "3"], ["0", "g", "4"], ["4", "c", "5"], ["5", "d", "5"]],
}


@pytest.fixture(name="system_file")
def fixture_system_file(tmp_path):
    path = tmp_path / "g.json"
    path.write_text(json.dumps(SYSTEM))
    return path


def test_check_diagnosable_matches_des_check(system_file):
    g = des.read(system_file)
    got = des.check("diagnosable", g, fault={"A": ["f"], "B": ["g"]})
    assert got == json.loads(run_des("check", "diagnosable", system_file, "--fault", "A=f",
                                     "--fault", "B=g", expect=1))
    assert got["holds"] is False
    assert [c["diagnosable"] for c in got["classes"]] == [False, True]
    assert got["classes"][0]["faulty"] == {"prefix": ["f", "a"], "cycle": ["b"]}
    one = des.check("diagnosable", g, fault=["g"])
    assert one == json.loads(run_des("check", "diagnosable", system_file, "--fault", "g"))
    assert one["holds"] is True
    hidden = des.check("diagnosable", g, fault="g", observable=["a", "b"])
    assert hidden == json.loads(run_des("check", "diagnosable", system_file, "--fault", "g",
                                        "--observable", "a,b", expect=1))
    assert hidden["classes"][0]["reason"] == "unobservable cycle"


def test_diagnoser_matches_des_diagnoser(system_file, tmp_path):
    g = des.read(system_file)
    diagnoser, report = des.diagnoser(g, {"A": ["f"], "B": ["g"]})
    run_des("diagnoser", system_file, "--fault", "A=f", "--fault", "B=g",
            "-o", tmp_path / "d.json", "--report", tmp_path / "r.json")
    assert diagnoser.to_dict() == json.loads((tmp_path / "d.json").read_text())
    assert report == json.loads((tmp_path / "r.json").read_text())
    assert diagnoser.states[0] == "{0N,1A,4B}"
    assert report["diagnoser_states"][2]["diagnosis"] == "faulty"


def test_diagnosis_refusals(system_file):
    g = des.read(system_file)
    with pytest.raises(des.InputError, match="event 'zz' occurs in no input"):
        des.check("diagnosable", g, fault=["zz"])
    with pytest.raises(des.InputError, match="fault event 'a' is observable"):
        des.diagnoser(g, ["a"])
    with pytest.raises(TypeError, match="needs fault="):
        des.check("diagnosable", g)
    with pytest.raises(TypeError, match="takes no fault="):
        des.check("nonblocking", g, fault=["f"])
    with pytest.raises(TypeError, match="fault"):
        des.check("diagnosable", g, fault=[1, 2])
    with pytest.raises(des.ResourceLimit):
        des.check("diagnosable", g, fault=["f"], max_states=2)
