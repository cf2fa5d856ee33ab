"""Tests of des.check, minimize, project, bisimilar, condat, reduce and _repr_svg_ against
the des command on the same inputs (see test_des.py for how ctest runs them)."""

import json
import shutil
import subprocess

import pytest

import des
from des_command import SOURCE_DIR, run_des
from small_automata import CONFLICTING, OBSERVED_PLANT, OBSERVED_SUPERVISOR

SPECS = SOURCE_DIR / "specs" / "des"
FACTORY = SPECS / "small_factory"
MACHINES = [FACTORY / "machine1.json", FACTORY / "machine2.json"]
BUFFER = FACTORY / "buffer.json"
LINE = SPECS / "transfer_line"


def cli_json(*args, expect=0):
    return json.loads(run_des(*args, expect=expect))


@pytest.fixture(name="supervisor_file")
def fixture_supervisor_file(tmp_path):
    """The small factory's supervisor, written by des synth."""
    path = tmp_path / "sup.json"
    run_des("synth", FACTORY / "problem.json", "-o", path)
    return path


def machines():
    return [des.read(p) for p in MACHINES]


def observation_files(tmp_path):
    plant, supervisor = tmp_path / "g.json", tmp_path / "k.json"
    plant.write_text(json.dumps(OBSERVED_PLANT))
    supervisor.write_text(json.dumps(OBSERVED_SUPERVISOR))
    return plant, supervisor


def test_check_controllable_matches_des_check(supervisor_file):
    plant = ",".join(map(str, MACHINES))
    holds = des.check("controllable", plant=machines(), supervisor=des.read(supervisor_file))
    assert holds == cli_json("check", "controllable", "--plant", plant,
                             "--supervisor", supervisor_file)
    assert holds["holds"] is True
    # The buffer alone would disable the uncontrollable b1 when full.
    fails = des.check("controllable", plant=machines(), supervisor=des.read(BUFFER))
    assert fails == cli_json("check", "controllable", "--plant", plant, "--supervisor", BUFFER,
                             expect=1)
    assert fails["holds"] is False and fails["witness"] and fails["explanation"]
    # Every event controllable: nothing uncontrollable to disable.
    overridden = des.check("controllable", plant=machines(), supervisor=des.read(BUFFER),
                           controllable=["a1", "b1", "l1", "m1", "a2", "b2", "l2", "m2"])
    assert overridden == cli_json("check", "controllable", "--plant", plant, "--supervisor",
                                  BUFFER, "--controllable", "a1,b1,l1,m1,a2,b2,l2,m2")
    assert overridden["holds"] is True


@pytest.mark.parametrize("prop", ["normal", "observable"])
def test_check_normal_and_observable_match_des_check(tmp_path, prop):
    plant_file, supervisor_file = observation_files(tmp_path)
    plant = des.Automaton.from_dict(OBSERVED_PLANT)
    supervisor = des.Automaton.from_dict(OBSERVED_SUPERVISOR)
    for observable in (["b"], ["a", "b"], []):
        got = des.check(prop, plant=plant, supervisor=supervisor, observable=observable)
        expected = cli_json("check", prop, "--plant", plant_file, "--supervisor",
                            supervisor_file, "--observable", ",".join(observable),
                            expect=0 if got["holds"] else 1)
        assert got == expected, observable
    blind = des.check(prop, plant=plant, supervisor=supervisor, observable=["b"])
    assert blind["holds"] is False and "look_alike" in blind
    assert des.check(prop, plant=plant, supervisor=supervisor)["holds"] is True


def test_check_nonblocking_nonconflicting_equivalent_match_des_check(tmp_path, supervisor_file):
    sup = des.read(supervisor_file)
    assert des.check("nonblocking", sup) == cli_json("check", "nonblocking", supervisor_file)
    parts = [*MACHINES, BUFFER]
    nonconflicting = des.check("nonconflicting", *map(des.read, parts))
    assert nonconflicting == cli_json("check", "nonconflicting", *parts)
    # A does a then b, B b then a: together they block at once; C is innocent.
    conflict = des.check("nonconflicting", *map(des.Automaton.from_dict, CONFLICTING))
    files = []
    for i, automaton in enumerate(CONFLICTING):
        files.append(tmp_path / f"{i}.json")
        files[-1].write_text(json.dumps(automaton))
    expected = cli_json("check", "nonconflicting", *files, expect=1)
    assert [str(files[i]) for i in conflict.pop("conflicting_subset")] == \
        expected.pop("conflicting_subset")
    assert conflict == expected
    assert conflict["holds"] is False and conflict["witness"] == []
    assert des.check("equivalent", sup, sup) == \
        cli_json("check", "equivalent", supervisor_file, supervisor_file)
    differ = des.check("equivalent", sup, des.read(BUFFER))
    assert differ == cli_json("check", "equivalent", supervisor_file, BUFFER, expect=1)
    assert differ["holds"] is False


def test_reduce_and_control_equivalent_match_des(tmp_path, supervisor_file):
    plant = ",".join(map(str, MACHINES))
    reduced, stats = des.reduce(machines(), des.read(supervisor_file))
    reduced_file = tmp_path / "reduced.json"
    cli_stats = cli_json("reduce", "--plant", plant, "--supervisor", supervisor_file,
                         "-o", reduced_file, "--stats")
    assert reduced.to_dict() == json.loads(reduced_file.read_text())
    for key in stats:
        assert stats[key] == cli_stats[key], key
    assert stats["states"] < stats["supervisor_states"]
    got = des.check("control-equivalent", plant=machines(), supervisor=des.read(supervisor_file),
                    reduced=reduced)
    assert got == cli_json("check", "control-equivalent", "--plant", plant, "--supervisor",
                           supervisor_file, "--reduced", reduced_file)
    assert got["holds"] is True


def test_condat_matches_des_condat(supervisor_file):
    plant = ",".join(map(str, MACHINES))
    got = des.condat(machines(), des.read(supervisor_file))
    assert got == cli_json("condat", "--plant", plant, "--supervisor", supervisor_file)
    assert got["disabled"]
    everything = des.condat(machines(), des.read(supervisor_file),
                            controllable=["a1", "a2", "b1"])
    assert everything == cli_json("condat", "--plant", plant, "--supervisor", supervisor_file,
                                  "--controllable", "a1,a2,b1")


@pytest.mark.parametrize("observation", ["normal", "relative"])
def test_synth_under_partial_observation_matches_des_synth(tmp_path, observation):
    # The small factory with m1 (machine 1 finishing its repair) hidden.
    seen = ["a1", "b1", "l1", "a2", "b2", "l2", "m2"]
    supervisor, stats = des.synth(machines(), [des.read(BUFFER)], observation=observation,
                                  observable=seen)
    out = tmp_path / "sup.json"
    line = cli_json("synth", "--plant", ",".join(map(str, MACHINES)), "--spec", BUFFER,
                    "--observation", observation, "--observable", ",".join(seen), "-o", out,
                    "--stats")
    assert supervisor.to_dict() == json.loads(out.read_text())
    for key in ("plant_states", "product_states", "observer_states", "estimate_states",
                "rounds", "observation"):
        assert stats[key] == line[key], key
    with pytest.raises(ValueError):
        des.synth(machines(), [des.read(BUFFER)], observation="sometimes")
    with pytest.raises(ValueError):
        des.synth(machines(), [des.read(BUFFER)], observable=seen)


def test_minimize_and_project_match_des(supervisor_file):
    sup = des.read(supervisor_file)
    assert des.minimize(sup).to_dict() == cli_json("minimize", supervisor_file)
    assert des.minimize(sup, bisim=True).to_dict() == \
        cli_json("minimize", supervisor_file, "--bisim")
    projected = des.project(sup, ["a1", "a2"])
    assert projected.to_dict() == cli_json("project", supervisor_file, "--keep", "a1,a2")
    assert [e["name"] for e in projected.events] == ["a1", "a2"]


def test_bisimilar_matches_des_bisim(supervisor_file):
    sup = des.read(supervisor_file)
    same = des.bisimilar(sup, des.minimize(sup, bisim=True))
    assert same["bisimilar"] is True
    differ = des.bisimilar(sup, des.read(BUFFER))
    assert differ == cli_json("bisim", "--json", supervisor_file, BUFFER, expect=1)
    assert differ["bisimilar"] is False and differ["formula"]


def test_repr_svg_is_graphviz_on_the_dot_des_writes(tmp_path):
    dot = tmp_path / "m.dot"
    run_des("convert", MACHINES[0], dot)
    expected = subprocess.run(["dot", "-Tsvg", dot], check=True, capture_output=True,
                              text=True).stdout
    svg = des.read(MACHINES[0])._repr_svg_()
    assert svg == expected
    assert "<svg" in svg and "working" in svg


def test_repr_svg_without_graphviz_says_what_is_missing(monkeypatch):
    assert shutil.which("dot")  # Graphviz is a test dependency: never skip for its absence
    monkeypatch.setenv("PATH", "")
    with pytest.raises(RuntimeError, match="Graphviz"):
        des.read(MACHINES[0])._repr_svg_()


def test_input_error_carries_file_place_and_reason():
    with pytest.raises(des.InputError) as caught:
        des.Automaton.from_dict({"name": "X", "states": ["a"], "initial": "nowhere",
                                 "events": [], "marked": [], "transitions": []})
    assert caught.value.file == "<dict>"
    assert caught.value.place == "/initial"
    assert "nowhere" in caught.value.reason
    assert str(caught.value) == f"<dict>: /initial: {caught.value.reason}"


def test_bad_arguments_raise_the_right_exceptions(supervisor_file):
    sup = des.read(supervisor_file)
    with pytest.raises(des.InputError, match="controllable.*'zz'") as caught:
        des.check("controllable", plant=machines(), supervisor=sup, controllable=["zz"])
    assert caught.value.file == "controllable"
    with pytest.raises(des.InputError, match="supervisor.*'zz' is in no plant"):
        des.check("normal", plant=machines()[0], supervisor=des.Automaton.from_dict({
            "name": "S", "events": ["zz"], "states": ["s"], "initial": "s", "marked": ["s"],
            "transitions": []}))
    with pytest.raises(des.ModelError, match="zz"):
        des.project(sup, ["zz"])
    with pytest.raises(ValueError, match="unknown property 'blocking'"):
        des.check("blocking", sup)
    with pytest.raises(TypeError, match="exactly 2"):
        des.check("equivalent", sup)
    with pytest.raises(TypeError, match="plant= and supervisor="):
        des.check("controllable", supervisor=sup)
    with pytest.raises(TypeError, match="no observable="):
        des.check("controllable", plant=machines(), supervisor=sup, observable=["a1"])
    with pytest.raises(TypeError, match="plant"):
        des.condat(["machine1.json"], sup)
    with pytest.raises(ValueError, match="at least one"):
        des.check("controllable", plant=[], supervisor=sup)
    with pytest.raises(ValueError, match="at least one"):
        des.check("control-equivalent", plant=[], supervisor=sup, reduced=sup)
    with pytest.raises(des.ResourceLimit):
        des.check("controllable", plant=machines(), supervisor=sup, max_states=2)
    with pytest.raises(des.ResourceLimit):
        des.check("equivalent", sup, sup, max_states=1)
