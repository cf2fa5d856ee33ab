"""Tests of des.check('observer' | 'occ' | 'lcc', keep=) and des.observer against the des
command on the small factory's first machine (see test_des.py for how ctest runs them)."""

import json

import pytest

import des
from des_command import SOURCE_DIR, run_des

MACHINE = SOURCE_DIR / "specs" / "des" / "small_factory" / "machine1.json"


def cli_json(*args, expect=0):
    return json.loads(run_des(*args, expect=expect))


def test_check_observer_matches_des_check():
    machine = des.read(MACHINE)
    holds = des.check("observer", machine, keep=["b1"])
    assert holds == cli_json("check", "observer", MACHINE, "--keep", "b1")
    assert holds == {"property": "observer", "holds": True}
    fails = des.check("observer", machine, keep=["a1", "b1"])
    assert fails == cli_json("check", "observer", MACHINE, "--keep", "a1,b1", expect=1)
    assert fails["witness"] == ["a1", "l1", "m1"]
    assert fails["look_alike"] == ["a1"]
    assert fails["projection"] == ["a1"]
    assert fails["continuation"] == ["b1"]
    closed = des.check("observer", machine, keep=["b1", "l1"], closed_only=True)
    assert closed == cli_json("check", "observer", MACHINE, "--keep", "b1,l1", "--closed-only")
    assert closed["holds"] is True


def test_check_occ_and_lcc_match_des_check():
    machine = des.read(MACHINE)
    for prop in ("occ", "lcc"):
        fails = des.check(prop, machine, keep=["b1"])
        assert fails == cli_json("check", prop, MACHINE, "--keep", "b1", expect=1)
        assert fails["holds"] is False and fails["projection"] is not None
        holds = des.check(prop, machine, keep=["a1", "b1"])
        assert holds == cli_json("check", prop, MACHINE, "--keep", "a1,b1")
        # Nothing controllable, nothing to hide.
        assert des.check(prop, machine, keep=["b1"], controllable=[])["holds"] is True
    assert des.check("lcc", machine, keep=["b1"])["continuation"] == ["a1", "b1"]


def test_observer_matches_des_observer(tmp_path):
    machine = des.read(MACHINE)
    projection, report = des.observer(machine, ["a1", "b1"])
    out = tmp_path / "p.json"
    assert report == cli_json("observer", MACHINE, "--keep", "a1,b1", "-o", out)
    assert report["added"] == ["l1"]
    assert report["kept"] == ["a1", "b1", "l1"]
    assert report["states"] == projection.num_states == 2
    assert des.read(out).num_states == 2
    assert des.check("observer", machine, keep=report["kept"])["holds"] is True
    _, closed = des.observer(machine, ["a1", "b1"], closed_only=True)
    assert closed == cli_json("observer", MACHINE, "--keep", "a1,b1", "--closed-only")
    assert closed["language"] == "closed"


def test_refusals():
    machine = des.read(MACHINE)
    with pytest.raises(ValueError, match="'x'"):
        des.check("observer", machine, keep=["x"])
    with pytest.raises(ValueError, match="'x'"):
        des.observer(machine, ["b1", "x"])
    with pytest.raises(TypeError, match="needs keep="):
        des.check("observer", machine)
    with pytest.raises(TypeError, match="takes no keep="):
        des.check("nonblocking", machine, keep=["b1"])
    with pytest.raises(TypeError, match="takes no closed_only="):
        des.check("occ", machine, keep=["b1"], closed_only=True)
