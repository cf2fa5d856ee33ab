"""Tests of the Python module des against the des command on the same inputs.

Run by ctest (test python_bindings), which sets PYTHONPATH to the built module,
DES_BINARY to the des command and DES_SOURCE_DIR to the source tree. A missing module,
NumPy or variable is an error here, never a skip.
"""

import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import des
from des_command import SOURCE_DIR, run_des

FACTORY = SOURCE_DIR / "specs" / "des" / "small_factory"
MACHINES = [FACTORY / "machine1.json", FACTORY / "machine2.json"]
BUFFER = FACTORY / "buffer.json"


def cli_automaton(*args):
    """The automaton the des command writes to standard output (-o -), as a dict."""
    return json.loads(run_des(*args, "-o", "-"))


def test_read_matches_des_convert():
    machine = des.read(MACHINES[0])
    assert machine.to_dict() == json.loads(run_des("convert", MACHINES[0], "-"))
    assert machine.name == "MACH1"
    assert machine.num_states == 3
    assert machine.states == ["idle", "working", "down"]
    assert machine.initial == [0]
    assert machine.marked == [0]
    assert machine.events == [
        {"name": "a1", "controllable": True, "observable": True},
        {"name": "b1", "controllable": False, "observable": True},
        {"name": "l1", "controllable": False, "observable": True},
        {"name": "m1", "controllable": True, "observable": True},
    ]
    # The buffer declares no controllability.
    assert des.read(str(BUFFER)).events[0]["controllable"] is None


def test_read_gen_written_by_des(tmp_path):
    gen = tmp_path / "machine1.gen"
    run_des("convert", MACHINES[0], gen)
    from_gen = des.read(gen)
    assert from_gen.states == des.read(MACHINES[0]).states
    assert np.array_equal(from_gen.transitions, des.read(MACHINES[0]).transitions)


def test_transitions_array():
    machine = des.read(MACHINES[0])
    array = machine.transitions
    assert isinstance(array, np.ndarray)
    assert array.dtype == np.int64
    assert array.shape == (4, 3)
    assert array.shape[0] == machine.num_transitions
    names = [[machine.states[s], machine.events[e]["name"], machine.states[t]]
             for s, e, t in array.tolist()]
    assert sorted(names) == sorted(machine.to_dict()["transitions"])
    assert ["working", "l1", "down"] in names
    empty = des.Automaton.from_dict({"name": "E", "events": [], "states": ["s"],
                                     "initial": "s", "marked": [], "transitions": []})
    assert empty.transitions.shape == (0, 3)
    assert empty.transitions.dtype == np.int64


def test_compose_matches_des_compose():
    parts = [des.read(p) for p in [*MACHINES, BUFFER]]
    product = des.compose(parts)
    assert product.to_dict() == cli_automaton("compose", *MACHINES, BUFFER)
    assert product.num_states > 0


def test_synth_matches_des_synth(tmp_path):
    problem = FACTORY / "problem.json"
    supervisor, stats = des.synth([des.read(p) for p in MACHINES], [des.read(BUFFER)])
    expected = cli_automaton("synth", problem)
    got = supervisor.to_dict()
    for key in ("states", "events", "initial", "marked", "transitions"):
        assert got[key] == expected[key], key
    out = tmp_path / "sup.json"
    cli_stats = json.loads(run_des("synth", problem, "--stats", "-o", out))
    for key in ("product_states", "product_transitions", "bad_states", "rounds"):
        assert stats[key] == cli_stats[key], key
    assert supervisor.num_states == cli_stats["states"]
    assert supervisor.num_transitions == cli_stats["transitions"]


def test_symbolic_synth_matches_des_synth_engine_symbolic(tmp_path):
    plants, specs = [des.read(p) for p in MACHINES], [des.read(BUFFER)]
    supervisor, stats = des.synth(plants, specs, engine="symbolic")
    expected = cli_automaton("synth", FACTORY / "problem.json", "--engine", "symbolic")
    got = supervisor.to_dict()
    for key in ("states", "events", "initial", "marked"):
        assert got[key] == expected[key], key
    assert sorted(map(tuple, got["transitions"])) == sorted(map(tuple, expected["transitions"]))
    explicit_supervisor, explicit_stats = des.synth(plants, specs)
    assert sorted(got["states"]) == sorted(explicit_supervisor.to_dict()["states"])
    for key in ("product_states", "product_transitions", "bad_states", "rounds"):
        assert stats[key] == explicit_stats[key], key
    assert stats["engine"] == "symbolic" and stats["bdd_vars"] == 10
    with pytest.raises(des.ResourceLimit):
        des.synth(plants, specs, engine="symbolic", max_states=3)
    with pytest.raises(ValueError):
        des.synth(plants, specs, engine="bdd")


def test_symbolic_synth_from_several_threads_agrees():
    # The BDD package is one per process: concurrent calls wait for each other.
    plants, specs = [des.read(p) for p in MACHINES], [des.read(BUFFER)]
    expected = des.synth(plants, specs, engine="symbolic")[0].to_dict()
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: des.synth(plants, specs, engine="symbolic"), range(8)))
    assert all(sup.to_dict() == expected for sup, _ in results)


def test_round_trip_dict_automaton_file_dict(tmp_path):
    original = des.read(MACHINES[1]).to_dict()
    automaton = des.Automaton.from_dict(original)
    path = tmp_path / "round.json"
    des.write(automaton, path)
    assert des.read(path).to_dict() == original
    assert json.loads(path.read_text()) == original
    assert not [p for p in tmp_path.iterdir() if p != path]  # no stray temporary file


def test_repr():
    text = repr(des.read(MACHINES[0]))
    assert text == "<des.Automaton 'MACH1': 3 states, 4 events, 4 transitions>"


def test_bad_file_raises_input_error_naming_the_file(tmp_path):
    bad = tmp_path / "broken.json"
    bad.write_text('{"name": "X", "states": [1, 2')
    with pytest.raises(des.InputError) as caught:
        des.read(bad)
    assert str(bad) in str(caught.value)
    assert issubclass(des.InputError, ValueError)
    with pytest.raises(des.InputError, match="missing.json"):
        des.read(tmp_path / "missing.json")
    with pytest.raises(des.InputError, match="unknown.txt"):
        des.write(des.read(MACHINES[0]), tmp_path / "unknown.txt")


def test_bad_dict_raises_input_error():
    with pytest.raises(des.InputError, match="<dict>"):
        des.Automaton.from_dict({"name": "X", "states": ["a"], "initial": "nowhere",
                                 "events": [], "marked": [], "transitions": []})


def test_nondeterministic_input_raises_model_error():
    nondeterministic = des.Automaton.from_dict({
        "name": "N", "events": ["e"], "states": ["a", "b", "c"], "initial": "a",
        "marked": ["a"], "transitions": [["a", "e", "b"], ["a", "e", "c"]]})
    with pytest.raises(des.ModelError):
        des.synth([nondeterministic], [des.read(BUFFER)])


def test_state_limit_raises_resource_limit():
    with pytest.raises(des.ResourceLimit):
        des.compose([des.read(p) for p in MACHINES], max_states=2)


def test_non_automaton_argument_raises_type_error():
    with pytest.raises(TypeError):
        des.compose([des.read(MACHINES[0]), "machine2.json"])


def test_synth_from_several_threads_agrees():
    # synth runs without the GIL; the threads' results must not interfere.
    plants, specs = [des.read(p) for p in MACHINES], [des.read(BUFFER)]
    expected = des.synth(plants, specs)[0].to_dict()
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: des.synth(plants, specs), range(8)))
    assert all(sup.to_dict() == expected for sup, _ in results)
