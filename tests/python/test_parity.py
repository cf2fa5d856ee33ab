"""The des command and the Python module on the same inputs give equal JSON.

Each case below runs one report both ways: des check for every property (holding and
failing, explicit and symbolic where the command has --engine), condat, bisim, reduce,
info and synth --stats. Both front ends call one library entry point per report, so any
difference is a front end building its own; only fields that differ by nature are set
aside (timings, memory, and the names the command gives inputs where Python has
positions), each said where it is.
"""

import json
import subprocess

import pytest

import des
from des_command import DES_BINARY, SOURCE_DIR, run_des
from small_automata import CONFLICTING, OBSERVED_PLANT, OBSERVED_SUPERVISOR

SPECS = SOURCE_DIR / "specs" / "des"
FACTORY = SPECS / "small_factory"
MACHINES = [FACTORY / "machine1.json", FACTORY / "machine2.json"]
BUFFER = FACTORY / "buffer.json"
LINE = SPECS / "transfer_line"
LINE_PLANTS = [LINE / "M1.json", LINE / "M2.json", LINE / "TU.json"]
LINE_SPECS = [LINE / "B1.json", LINE / "B2.json"]

# The command measures its own process; Python returns no times.
PROCESS_FIELDS = ("time_ms", "peak_rss_mib", "synthesis_ms", "reduction_ms")

# Closed loop G || K with a marked in G but not in K's marking: the marking condition.
UNMARKED_SUPERVISOR = dict(OBSERVED_SUPERVISOR, marked=["0", "2"])
NONDETERMINISTIC = {"name": "N", "events": ["a", "b", "c"], "states": ["0", "1", "2"],
                    "initial": "0", "marked": ["0"],
                    "transitions": [["0", "a", "1"], ["0", "a", "2"], ["1", "b", "0"],
                                    ["2", "c", "0"]]}
BLOCKING = {"name": "D", "events": ["a"], "states": ["0", "1"], "initial": "0",
            "marked": ["0"], "transitions": [["0", "a", "1"]]}


@pytest.fixture(name="files", scope="module")
def fixture_files(tmp_path_factory):
    """Paths of every input, written once: the factory's supervisor and its reduction
    by the command, the small automata above as JSON files."""
    root = tmp_path_factory.mktemp("parity")
    paths = {"sup": root / "sup.json", "reduced": root / "reduced.json"}
    run_des("synth", FACTORY / "problem.json", "-o", paths["sup"])
    run_des("reduce", "--plant", ",".join(map(str, MACHINES)), "--supervisor", paths["sup"],
            "-o", paths["reduced"])
    small = {"g": OBSERVED_PLANT, "k": OBSERVED_SUPERVISOR, "k_unmarked": UNMARKED_SUPERVISOR,
             "blocking": BLOCKING, "nondeterministic": NONDETERMINISTIC, **{f"conflict{i}": a for i, a in enumerate(CONFLICTING)}}
    for name, automaton in small.items():
        paths[name] = root / f"{name}.json"
        paths[name].write_text(json.dumps(automaton))
    return paths


def run_des_any(*args):
    """The finished des command, whatever its exit code."""
    return subprocess.run([DES_BINARY, *map(str, args)], capture_output=True, text=True)


def listed(paths):
    return ",".join(map(str, paths))


def read(paths):
    return [des.read(p) for p in paths]


def check_cases():
    """(id, property, command arguments, Python keywords, Python positionals) by name."""
    plant = {"plant": MACHINES}
    observed = {"plant": ["g"]}
    cases = []
    for engine in ("explicit", "symbolic", "auto"):
        cases += [
            (f"controllable-holds-{engine}", "controllable", dict(plant, supervisor="sup"), engine),
            (f"controllable-fails-{engine}", "controllable", dict(plant, supervisor=BUFFER), engine),
            (f"nonblocking-holds-{engine}", "nonblocking", {"inputs": ["sup"]}, engine),
            (f"nonblocking-fails-{engine}", "nonblocking", {"inputs": ["blocking"]}, engine),
            (f"nonconflicting-holds-{engine}", "nonconflicting",
             {"inputs": [*MACHINES, BUFFER]}, engine),
            (f"nonconflicting-fails-{engine}", "nonconflicting",
             {"inputs": ["conflict0", "conflict1", "conflict2"]}, engine),
        ]
    cases += [
        ("controllable-overridden", "controllable",
         dict(plant, supervisor=BUFFER, controllable=["a1", "b1", "l1", "m1", "a2", "b2", "l2", "m2"]),
         None),
        ("equivalent-holds", "equivalent", {"inputs": ["sup", "sup"]}, None),
        ("equivalent-fails", "equivalent", {"inputs": ["sup", BUFFER]}, None),
        ("control-equivalent-holds", "control-equivalent",
         dict(plant, supervisor="sup", reduced="reduced"), None),
        ("control-equivalent-fails", "control-equivalent",
         dict(plant, supervisor="sup", reduced=BUFFER), None),
    ]
    for prop in ("normal", "observable"):
        for observable in (["b"], ["a", "b"], []):
            cases.append((f"{prop}-{'-'.join(observable) or 'none'}", prop,
                          dict(observed, supervisor="k", observable=observable), None))
    cases += [
        ("observable-marking", "observable", dict(observed, supervisor="k_unmarked"), None),
        ("observable-closed-only", "observable",
         dict(observed, supervisor="k_unmarked", closed_only=True), None),
    ]
    return cases


CHECK_CASES = check_cases()


def resolve(files, item):
    return files[item] if isinstance(item, str) else item


@pytest.mark.parametrize("case", CHECK_CASES, ids=[c[0] for c in CHECK_CASES])
def test_check_gives_one_json_line(files, case):
    _, prop, spec, engine = case
    args, kwargs, positionals = ["check", prop], {}, []
    if "plant" in spec:
        plants = [resolve(files, p) for p in spec["plant"]]
        args += ["--plant", listed(plants)]
        kwargs["plant"] = read(plants)
        for role in ("supervisor", "reduced"):
            if role in spec:
                path = resolve(files, spec[role])
                args += [f"--{role}", path]
                kwargs[role] = des.read(path)
    else:
        inputs = [resolve(files, p) for p in spec["inputs"]]
        args += inputs
        positionals = read(inputs)
    if "controllable" in spec:
        args += ["--controllable", ",".join(spec["controllable"])]
        kwargs["controllable"] = spec["controllable"]
    if "observable" in spec:
        args += ["--observable", ",".join(spec["observable"])]
        kwargs["observable"] = spec["observable"]
    if spec.get("closed_only"):
        args.append("--closed-only")
        kwargs["closed_only"] = True
    if engine:
        args += ["--engine", engine]
        kwargs["engine"] = engine
    got = des.check(prop, *positionals, **kwargs)
    expected = json.loads(run_des(*args, expect=0 if got["holds"] else 1))
    if "conflicting_subset" in got:
        # The command names the members by path, Python by position in its arguments.
        got["conflicting_subset"] = [str(args[2 + i]) for i in got["conflicting_subset"]]
    assert got == expected
    # The ids say which cases hold, so that a failing case cannot pass as a holding one.
    if "-holds" in case[0] or "-fails" in case[0]:
        assert got["holds"] is ("-holds" in case[0])


def test_the_cases_hold_and_fail():
    # Each property has a holding and a failing case above, so that a report that
    # differs only when it fails (witness, explanation) is compared too.
    ids = [c[0] for c in CHECK_CASES]
    for prop in ("controllable", "nonblocking", "nonconflicting", "equivalent",
                 "control-equivalent"):
        assert any(i.startswith(prop + "-holds") for i in ids)
        assert any(i.startswith(prop + "-fails") for i in ids)


def test_check_symbolic_settings_are_the_command_flags(files):
    plants = read(MACHINES)
    got = des.check("controllable", plant=plants, supervisor=des.read(BUFFER),
                    engine="symbolic", bdd_order="given", bdd_schedule="breadth-first",
                    bdd_reorder=True, bdd_nodes=1 << 20)
    expected = json.loads(run_des("check", "controllable", "--plant", listed(MACHINES),
                                  "--supervisor", BUFFER, "--engine", "symbolic",
                                  "--bdd-order", "given", "--bdd-schedule", "breadth-first",
                                  "--bdd-reorder", "--bdd-nodes", 1 << 20, expect=1))
    assert got == expected
    with pytest.raises(ValueError, match="bdd_order"):
        des.check("nonblocking", des.read(files["sup"]), engine="symbolic", bdd_order="sideways")
    with pytest.raises(TypeError, match="engine"):
        des.check("equivalent", des.read(files["sup"]), des.read(files["sup"]), engine="symbolic")


def test_undecided_nonconflict_is_a_resource_limit_in_both(files):
    # Products beyond one state and nondeterministic inputs, which the symbolic check
    # refuses: nothing decides.
    inputs = [files["nondeterministic"]] * 2
    done = run_des_any("check", "nonconflicting", *inputs, "--max-states", 1)
    assert done.returncode == 3 and done.stdout == ""
    with pytest.raises(des.ResourceLimit) as caught:
        des.check("nonconflicting", *read(inputs), max_states=1)
    assert done.stderr == f"des: stopped: {caught.value}\n"
    assert "undecided" in str(caught.value)


def test_supervisor_event_check_says_the_same(files, tmp_path):
    # A supervisor with an event no plant has: reduce takes it as the supervisor's own
    # (one report from both); normal and observable refuse it with one message, naming
    # the supervisor as each front end names it (its path, the argument).
    alien = {"name": "S", "events": ["zz"], "states": ["s"], "initial": "s", "marked": ["s"],
             "transitions": []}
    path = tmp_path / "alien.json"
    path.write_text(json.dumps(alien))
    done = run_des_any("reduce", "--plant", MACHINES[0], "--supervisor", path, "--stats",
                       "-o", tmp_path / "reduced.json")
    assert done.returncode == 0
    reduced, stats = des.reduce(des.read(MACHINES[0]), des.Automaton.from_dict(alien))
    assert stats == without_process_fields(json.loads(done.stdout))
    assert reduced.to_dict() == json.loads((tmp_path / "reduced.json").read_text())
    for prop in ("normal", "observable"):
        done = run_des_any("check", prop, "--plant", MACHINES[0], "--supervisor", path)
        assert done.returncode == 2
        with pytest.raises(des.InputError) as caught:
            des.check(prop, plant=des.read(MACHINES[0]), supervisor=des.Automaton.from_dict(alien))
        assert done.stderr == f"des: error: {path}: {caught.value.reason}\n"


@pytest.mark.parametrize("observer", [False, True])
def test_condat_gives_one_report(files, observer):
    args = ["condat", "--plant", listed(MACHINES), "--supervisor", files["sup"]]
    kwargs = {}
    if observer:
        args += ["--observer", "--observable", "a1,b1,a2,b2"]
        kwargs = {"observer": True, "observable": ["a1", "b1", "a2", "b2"]}
    got = des.condat(read(MACHINES), des.read(files["sup"]), **kwargs)
    assert got == json.loads(run_des(*args))
    assert ("observer" in got) is observer


@pytest.mark.parametrize("pair", [("sup", "reduced"), ("sup", "sup"), ("sup", BUFFER)])
def test_bisim_gives_one_report(files, pair):
    a, b = (resolve(files, p) for p in pair)
    got = des.bisimilar(des.read(a), des.read(b))
    assert got == json.loads(run_des("bisim", "--json", a, b, expect=0 if got["bisimilar"] else 1))
    assert list(got) == list(json.loads(run_des("bisim", "--json", a, b,
                                                expect=0 if got["bisimilar"] else 1)))


def without_process_fields(stats):
    return {k: v for k, v in stats.items() if k not in PROCESS_FIELDS}


def test_reduce_gives_one_report(files, tmp_path):
    reduced, stats = des.reduce(read(MACHINES), des.read(files["sup"]))
    out = tmp_path / "r.json"
    line = json.loads(run_des("reduce", "--plant", listed(MACHINES), "--supervisor",
                              files["sup"], "--stats", "-o", out))
    assert stats == without_process_fields(line)
    assert set(line) - set(stats) == {"reduction_ms", "time_ms", "peak_rss_mib"}
    assert reduced.to_dict() == json.loads(out.read_text())


@pytest.mark.parametrize("name", ["sup", "blocking", "g"])
def test_info_gives_one_report(files, name):
    got = des.info(des.read(files[name]))
    line = json.loads(run_des("info", "--json", files[name]))
    assert got == line and list(got) == list(line)


# (id, command arguments after the inputs, Python keywords): des synth --stats on the
# small factory and the transfer line, every engine and variant.
SEEN = ["a1", "b1", "l1", "a2", "b2", "l2", "m2"]  # m1, the end of machine 1's repair, hidden
SYNTH_CASES = [
    ("explicit", [], {}),
    ("symbolic", ["--engine", "symbolic"], {"engine": "symbolic"}),
    ("auto", ["--engine", "auto"], {"engine": "auto"}),
    ("symbolic-settings", ["--engine", "symbolic", "--bdd-order", "given", "--bdd-schedule",
                           "breadth-first", "--bdd-reorder"],
     {"engine": "symbolic", "bdd_order": "given", "bdd_schedule": "breadth-first",
      "bdd_reorder": True}),
    ("closed", ["--closed"], {"closed": True}),
    ("closed-symbolic", ["--closed", "--engine", "symbolic"], {"closed": True, "engine": "symbolic"}),
    ("minimize", ["--minimize"], {"minimize": True}),
    ("reduce", ["--reduce"], {"reduce": True}),
    ("minimize-reduce-symbolic", ["--minimize", "--reduce", "--engine", "symbolic"],
     {"minimize": True, "reduce": True, "engine": "symbolic"}),
    ("controllable", ["--controllable", "a1,a2,m1,m2"], {"controllable": ["a1", "a2", "m1", "m2"]}),
    ("observation-normal", ["--observation", "normal", "--observable", ",".join(SEEN)],
     {"observation": "normal", "observable": SEEN}),
    ("observation-relative", ["--observation", "relative", "--observable", ",".join(SEEN)],
     {"observation": "relative", "observable": SEEN}),
    ("bounded", ["--max-states", "100"], {"max_states": 100}),
]
PROBLEMS = {"factory": (MACHINES, [BUFFER]), "line": (LINE_PLANTS, LINE_SPECS)}
# The events the variants name are the factory's.
SYNTH_RUNS = [(problem, case) for case in SYNTH_CASES for problem in PROBLEMS
              if problem == "factory" or not {"observable", "controllable"} & set(case[2])]


@pytest.mark.parametrize("problem,case", SYNTH_RUNS, ids=[f"{c[0]}-{p}" for p, c in SYNTH_RUNS])
def test_synth_stats_are_one_report(tmp_path, problem, case):
    _, args, kwargs = case
    plants, specs = PROBLEMS[problem]
    out = tmp_path / "sup.json"
    line = json.loads(run_des("synth", "--plant", listed(plants), "--spec", listed(specs),
                              *args, "--stats", "-o", out))
    supervisor, stats = des.synth(read(plants), read(specs), **kwargs)
    assert stats == without_process_fields(line)
    assert set(line) - set(stats) == set(PROCESS_FIELDS) - {"reduction_ms"}
    assert supervisor.to_dict() == json.loads(out.read_text())


@pytest.mark.parametrize("problem", PROBLEMS)
@pytest.mark.parametrize("engine", ["explicit", "symbolic"])
def test_modular_synth_stats_are_one_report(tmp_path, problem, engine):
    # The factory's local supervisors are nonconflicting, the transfer line's conflict.
    plants, specs = PROBLEMS[problem]
    out = tmp_path / "modular"
    done = run_des_any("synth", "--plant", listed(plants), "--spec", listed(specs), "--modular",
                       "--engine", engine, "--stats", "-o", out)
    line = json.loads(done.stdout)
    supervisors, stats = des.synth(read(plants), read(specs), modular=True, engine=engine)
    assert stats == without_process_fields(line)
    assert done.returncode == (0 if stats["nonconflict"] == "nonconflicting" else 1)
    assert stats["nonconflict"] == ("nonconflicting" if problem == "factory" else "conflicting")
    manifest = json.loads((out / "modular.json").read_text())
    assert [s.to_dict() for s in supervisors] == \
        [json.loads((out / entry["file"]).read_text()) for entry in manifest["supervisors"]]


# des synth PROBLEM and des.synth(problem=...): the problem file's components, forbidden
# states and options, alone or with more components beside them.
PROBLEM_CASES = [
    ("problem", [FACTORY / "problem.json"], {"problem": FACTORY / "problem.json"}),
    ("forbidden", [FACTORY / "forbid_both_down.json"],
     {"problem": FACTORY / "forbid_both_down.json"}),
    ("forbidden-symbolic", [FACTORY / "forbid_both_down.json", "--engine", "symbolic"],
     {"problem": FACTORY / "forbid_both_down.json", "engine": "symbolic"}),
    ("spec-beside", [FACTORY / "problem.json", "--spec", BUFFER], {"problem": FACTORY / "problem.json",
                                                                   "specs": [des.read(BUFFER)]}),
]


@pytest.mark.parametrize("case", PROBLEM_CASES, ids=[c[0] for c in PROBLEM_CASES])
def test_problem_files_are_one_synthesis(tmp_path, case):
    _, args, kwargs = case
    out = tmp_path / "sup.json"
    line = json.loads(run_des("synth", *args, "--stats", "-o", out))
    supervisor, stats = des.synth(**kwargs)
    assert stats == without_process_fields(line)
    assert supervisor.to_dict() == json.loads(out.read_text())


def test_forbidden_keyword_is_the_problem_key():
    # forbid_both_down.json forbids both machines down at once; the keyword says the same.
    problem = json.loads((FACTORY / "forbid_both_down.json").read_text())
    from_file, file_stats = des.synth(problem=FACTORY / "forbid_both_down.json")
    given, given_stats = des.synth(read(MACHINES), read([BUFFER]), forbidden=problem["forbidden"])
    assert given.to_dict() == from_file.to_dict() and given_stats == file_stats
    unforbidden, _ = des.synth(read(MACHINES), read([BUFFER]))
    assert given.num_states < unforbidden.num_states
    with pytest.raises(des.InputError, match=r"forbidden: /0/M9: no plant component is named \"M9\""):
        des.synth(read(MACHINES), read([BUFFER]), forbidden=[{"M9": "down"}])


@pytest.mark.parametrize("reduce", [False, True])
def test_dot_is_the_command_drawing(tmp_path, reduce):
    dot = tmp_path / "sup.dot"
    run_des("synth", FACTORY / "problem.json", "--dot", dot, "-o", tmp_path / "sup.json",
            *(["--reduce"] if reduce else []))
    _, _, drawings = des.synth(problem=FACTORY / "problem.json", dot=True, reduce=reduce)
    assert drawings["dot"] == dot.read_text()
    assert "forcelabels=true" in drawings["dot"]


def test_guards_are_the_command_files(tmp_path):
    guards, guards_dot = tmp_path / "guards.json", tmp_path / "guards.dot"
    run_des("synth", FACTORY / "problem.json", "--engine", "symbolic", "--guards", guards,
            "--guards-dot", guards_dot)
    supervisor, _, drawings = des.synth(problem=FACTORY / "problem.json", engine="symbolic",
                                        guards=True)
    assert drawings["guards"] == json.loads(guards.read_text())
    assert drawings["guards_dot"] == guards_dot.read_text()
    assert supervisor.num_states > 0


@pytest.mark.parametrize("kwargs,reason", [
    ({"observation": "normal", "engine": "symbolic"}, "explicit and monolithic"),
    ({"observable": ["a1"]}, "applies to synthesis under partial observation"),
    ({"guards": True}, "guards come from the symbolic engine"),
    ({"modular": True, "closed": True}, "the local supervisors are nonblocking ones"),
])
def test_refused_combinations_say_the_same(tmp_path, kwargs, reason):
    # One rule in the library: the command and the module refuse for one reason, each
    # naming its own flags or keywords.
    flags = {"observation": ["--observation", "normal"], "engine": ["--engine", "symbolic"],
             "observable": ["--observable", "a1"], "guards": ["--guards", tmp_path / "g.json"],
             "modular": ["--modular", "-o", tmp_path / "dir"], "closed": ["--closed"]}
    args = [a for key in kwargs for a in flags[key]]
    done = run_des_any("synth", FACTORY / "problem.json", *args)
    assert done.returncode == 2 and reason in done.stderr
    with pytest.raises(des.InputError, match=reason):
        des.synth(problem=FACTORY / "problem.json", **kwargs)
    assert not (tmp_path / "g.json").exists() and not (tmp_path / "dir").exists()
