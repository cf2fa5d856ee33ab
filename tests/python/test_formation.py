"""Tests of the formation half of des (Scenario, certify, abstract, run, verify) against
the des command's abstract, run and verify on the same scenarios (see test_des.py for
how ctest runs them)."""

import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import des
from des_command import SOURCE_DIR, run_des

UAV = SOURCE_DIR / "specs" / "uav"
PAPER = UAV / "paper_flight_test.json"
ON_PATH = UAV / "leader_on_path.json"
WINDY = UAV / "paper_flight_test_windy.json"


@pytest.fixture(name="paper_run", scope="module")
def fixture_paper_run(tmp_path_factory):
    """The directory des run writes for the paper's flight test."""
    out = tmp_path_factory.mktemp("paper") / "out"
    run_des("run", PAPER, "--out", out, "--no-figures")
    return out


def test_scenario_load_and_from_dict_agree():
    loaded = des.Scenario.load(PAPER)
    assert loaded.name == "paper_flight_test"
    assert repr(loaded) == "<des.Scenario 'paper_flight_test': 171 regions>"
    assert len(loaded.region_names) == 171 and loaded.region_names[0] == "R_1_1"
    from_dict = des.Scenario.from_dict(json.loads(PAPER.read_text()))
    assert des.certify(from_dict) == des.certify(loaded)


def test_certify_and_abstract_match_des_abstract(tmp_path):
    plant_file, report_file = tmp_path / "plant.json", tmp_path / "report.json"
    line = json.loads(run_des("abstract", PAPER, "-o", plant_file, "--report", report_file))
    scenario = des.Scenario.load(PAPER)
    report = json.loads(report_file.read_text())
    assert des.certify(scenario) == report
    plant, abstract_report = des.abstract(scenario)
    assert abstract_report == report
    assert plant.to_dict() == json.loads(plant_file.read_text())
    assert plant.num_states == line["plant_states"]
    assert plant.num_transitions == line["plant_transitions"]


@pytest.mark.parametrize("assume", [False, True])
def test_certify_of_a_broken_scenario_matches_des(tmp_path, assume):
    broken = UAV / "broken_coarse_sectors.json"
    report_file = tmp_path / "report.json"
    run_des("abstract", broken, "-o", tmp_path / "plant.json", "--report", report_file,
            *(["--assume-certified"] if assume else []))
    report = des.certify(des.Scenario.load(broken), assume_certified=assume)
    assert report == json.loads(report_file.read_text())
    # Assumed certified, every label is offered and none fails.
    assert (report["labels_failed"] == 0) == assume


def test_run_matches_des_run(paper_run):
    summary, trajectory = des.run(des.Scenario.load(PAPER))
    assert summary == json.loads((paper_run / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["formation_kept"] is True
    # run.json holds every double in full (shortest round trip): the arrays equal it.
    samples = json.loads((paper_run / "run.json").read_text())["samples"]
    assert len(samples) == 6001
    assert_trajectory_is(trajectory, samples, des.Scenario.load(PAPER).region_names)


def test_run_fig3_on_a_moving_leader_matches_des_run(tmp_path):
    out = tmp_path / "out"
    run_des("run", ON_PATH, "--out", out, "--no-figures", "--fig3")
    summary, trajectory = des.run(des.Scenario.load(ON_PATH), fig3=True)
    assert summary == json.loads((out / "summary.json").read_text())
    assert summary["supervisor"] == "fig3"
    csv = np.genfromtxt(out / "run.csv", delimiter=",", names=True, dtype=None, encoding=None)
    # The CSV rounds to 10 significant digits.
    assert np.allclose(trajectory["relative"][:, 0], csv["rel_x"], rtol=1e-9, atol=1e-12)
    assert np.allclose(trajectory["u"][:, 1], csv["u_y"], rtol=1e-9, atol=1e-12)


def assert_trajectory_is(trajectory, samples, region_names):
    """The arrays hold exactly the samples of a run.json."""
    n = len(samples)
    column = {key: np.array([s[key] for s in samples]) for key in samples[0]}
    assert trajectory["t"].shape == (n,) and trajectory["t"].dtype == np.float64
    assert np.array_equal(trajectory["t"], column["t"])
    for name, prefix in (("leader", "leader"), ("follower", "follower"), ("relative", "rel"),
                         ("u", "u"), ("follower_velocity", "vf")):
        assert trajectory[name].shape == (n, 2), name
        assert np.array_equal(trajectory[name][:, 0], column[prefix + "_x"]), name
        assert np.array_equal(trajectory[name][:, 1], column[prefix + "_y"]), name
    assert np.array_equal(trajectory["r"], column["r"])
    assert np.array_equal(trajectory["theta"], column["theta"])
    assert trajectory["region"].dtype == np.int64 and trajectory["label"].dtype == np.int64
    regions = [region_names[i] if i >= 0 else "outside" for i in trajectory["region"].tolist()]
    assert regions == column["region"].tolist()
    assert [des.LABELS[i] for i in trajectory["label"].tolist()] == column["label"].tolist()


@pytest.mark.parametrize("smoothing", [True, False])
def test_simulate_matches_des_simulate(tmp_path, paper_run, smoothing):
    out = tmp_path / "sim.json"
    line = json.loads(run_des("simulate", PAPER, "--supervisor", paper_run / "supervisor.json",
                              "--plant", paper_run / "plant.json", "-o", out,
                              *([] if smoothing else ["--no-smoothing"])))
    scenario = des.Scenario.load(PAPER)
    got, trajectory = des.simulate(scenario, supervisor=des.read(paper_run / "supervisor.json"),
                                   plant=des.read(paper_run / "plant.json"), smoothing=smoothing)
    assert got == line
    assert_trajectory_is(trajectory, json.loads(out.read_text())["samples"],
                         scenario.region_names)
    # Without the plant, the scenario's own abstraction: the same run.
    again, _ = des.simulate(scenario, supervisor=des.read(paper_run / "supervisor.json"),
                            smoothing=smoothing)
    assert again == line


def test_simulate_in_real_air_matches_des_simulate(tmp_path):
    # The keys of real air (detections, chatter) and a flight flown again from its seeds,
    # start and duration, as the command takes them.
    run_dir = tmp_path / "windy"
    run_des("run", WINDY, "--out", run_dir, "--no-figures")
    out = tmp_path / "sim.json"
    line = json.loads(run_des("simulate", WINDY, "--supervisor", run_dir / "supervisor.json",
                              "-o", out, "--realisation-seed", 11, "--noise-seed", 12,
                              "--relative-start", "6,-4", "--duration", 30))
    scenario = des.Scenario.load(WINDY)
    got, trajectory = des.simulate(scenario, supervisor=des.read(run_dir / "supervisor.json"),
                                   realisation_seed=11, noise_seed=12, relative_start=(6, -4),
                                   duration=30)
    assert got == line
    assert "detections" in got and "chatter" in got
    assert_trajectory_is(trajectory, json.loads(out.read_text())["samples"],
                         scenario.region_names)
    with pytest.raises(des.InputError, match="beyond the horizon") as caught:
        des.simulate(scenario, supervisor=des.read(run_dir / "supervisor.json"),
                     relative_start=(1000, 0))
    assert caught.value.file == "relative_start"
    with pytest.raises(des.InputError, match="positive and finite") as caught:
        des.simulate(scenario, supervisor=des.read(run_dir / "supervisor.json"), duration=-1)
    assert caught.value.file == "duration"
    with pytest.raises(des.InputError, match="not in real air"):
        des.simulate(des.Scenario.load(PAPER), supervisor=des.read(run_dir / "supervisor.json"),
                     noise_seed=1)


def test_simulate_refuses_a_foreign_supervisor():
    foreign = des.Automaton.from_dict({"name": "S", "events": ["zz"], "states": ["s"],
                                       "initial": "s", "marked": ["s"], "transitions": []})
    with pytest.raises(des.ModelError, match="zz"):
        des.simulate(des.Scenario.load(PAPER), supervisor=foreign)
    with pytest.raises(TypeError, match="supervisor"):
        des.simulate(des.Scenario.load(PAPER), supervisor=None)


def test_verify_matches_des_verify(tmp_path, paper_run):
    report_file = tmp_path / "report.json"
    run_des("verify", PAPER, "--samples", 4, "--seed", 7, "--report", report_file)
    expected = json.loads(report_file.read_text())
    got = des.verify(des.Scenario.load(PAPER), samples=4, seed=7)
    assert got.pop("seconds") >= 0
    expected.pop("seconds")
    assert got == expected
    # Over the plant and supervisor des run wrote: the same report.
    given = des.verify(des.Scenario.load(PAPER), samples=4, seed=7,
                       plant=des.read(paper_run / "plant.json"),
                       supervisor=des.read(paper_run / "supervisor.json"), threads=2)
    given.pop("seconds")
    assert given["verdict"] == expected["verdict"]
    assert given["threads"] == 2


def test_bad_scenarios_raise_input_error_with_file_place_and_reason(tmp_path):
    bad = json.loads(PAPER.read_text())
    bad["nr"] = 1
    with pytest.raises(des.InputError) as caught:
        des.Scenario.from_dict(bad)
    assert (caught.value.file, caught.value.place) == ("<dict>", "/nr")
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({**json.loads(PAPER.read_text()), "speed": 2}))
    with pytest.raises(des.InputError) as caught:
        des.Scenario.load(path)
    assert caught.value.file == str(path)
    assert caught.value.place == "/speed"
    path.write_text('{"Rm": 50,')
    with pytest.raises(des.InputError, match="line 1"):
        des.Scenario.load(path)
    with pytest.raises(des.InputError, match="missing.json"):
        des.Scenario.load(tmp_path / "missing.json")


def test_verify_in_real_air_matches_des_verify(tmp_path):
    report_file = tmp_path / "report.json"
    run_des("verify", WINDY, "--samples", 3, "--wind-directions", 2, "--air-samples", 2,
            "--report", report_file)
    expected = json.loads(report_file.read_text())
    got = des.verify(des.Scenario.load(WINDY), samples=3, wind_directions=2, air_samples=2)
    got.pop("seconds")
    expected.pop("seconds")
    assert got == expected
    assert got["real_air"]["air_samples"] == 2


def test_verify_with_nothing_to_sample_names_the_empty_checks(tmp_path):
    too_windy = UAV / "broken_too_windy.json"
    report_file = tmp_path / "report.json"
    run_des("verify", too_windy, "--samples", 2, "--report", report_file, expect=1)
    expected = json.loads(report_file.read_text())
    got = des.verify(des.Scenario.load(too_windy), samples=2)
    got.pop("seconds")
    expected.pop("seconds")
    assert got == expected
    assert [c["check"] for c in got["empty_checks"]] == ["region", "closed_loop"]
    assert got["trajectories"] == 0


def test_bad_verify_arguments_raise():
    scenario = des.Scenario.load(PAPER)
    plant, _ = des.abstract(scenario)
    with pytest.raises(des.InputError, match="supervisor="):
        des.verify(scenario, plant=plant)
    foreign = des.Automaton.from_dict({"name": "S", "events": ["zz"], "states": ["s"],
                                       "initial": "s", "marked": ["s"], "transitions": []})
    # The command's message for the same supervisor (tests/cli/verify_test.cpp): one check.
    with pytest.raises(des.InputError, match='event "zz" is not an event of the abstraction') as caught:
        des.verify(scenario, supervisor=foreign, samples=1)
    assert (caught.value.file, caught.value.place) == ("supervisor", "/events")
    with pytest.raises(des.InputError) as caught:
        des.verify(scenario, samples=0)
    assert (caught.value.file, caught.value.reason) == ("samples", "must be positive")
    other = des.abstract(des.Scenario.load(ON_PATH))[0]
    with pytest.raises(des.InputError, match="plant"):
        des.verify(scenario, plant=other, supervisor=foreign)


def test_run_from_several_threads_agrees():
    # run releases the GIL; the threads' models and runs must not interfere.
    scenario = des.Scenario.load(ON_PATH)
    expected, trajectory = des.run(scenario)
    with ThreadPoolExecutor(max_workers=3) as pool:
        results = list(pool.map(lambda _: des.run(scenario), range(3)))
    for summary, other in results:
        assert summary == expected
        assert np.array_equal(other["relative"], trajectory["relative"])


TEAM = UAV / "team_three_line.json"


def test_team_scenario_load_and_from_dict_agree():
    loaded = des.TeamScenario.load(TEAM)
    assert loaded.followers == [f["name"] for f in json.loads(TEAM.read_text())["followers"]]
    assert repr(loaded).startswith("<des.TeamScenario 'team_three_line': 3 followers")
    from_dict = des.TeamScenario.from_dict(json.loads(TEAM.read_text()))
    assert from_dict.followers == loaded.followers
    with pytest.raises(des.InputError) as caught:
        des.TeamScenario.load(UAV / "broken_team_impossible.json")
    assert caught.value.place == "/followers/1/offset"


def test_team_verify_matches_des_verify(tmp_path):
    report_file = tmp_path / "report.json"
    run_des("verify", TEAM, "--samples", 3, "--seed", 5, "--report", report_file)
    expected = json.loads(report_file.read_text())
    got = des.verify(des.TeamScenario.load(TEAM), samples=3, seed=5)
    assert got.pop("seconds") >= 0
    expected.pop("seconds")
    assert got == expected
    assert got["synthesis"] == "prioritised"
    assert [f["name"] for f in got["followers"]] == des.TeamScenario.load(TEAM).followers
    # A flipped Cr- table, offered anyway, is a region counterexample of every follower.
    flipped = UAV / "broken_team_flipped_sign.json"
    run_des("verify", flipped, "--assume-certified", "--samples", 2, "--report", report_file,
            expect=1)
    expected = json.loads(report_file.read_text())
    got = des.verify(des.TeamScenario.load(flipped), assume_certified=True, samples=2)
    got.pop("seconds")
    expected.pop("seconds")
    assert got == expected
    assert got["followers"][0]["violations"] > 0
    with pytest.raises(des.InputError, match="synthesis"):
        des.verify(des.TeamScenario.load(TEAM), synthesis="fastest")


def test_team_run_matches_des_run(tmp_path):
    out = tmp_path / "team"
    line = json.loads(run_des("run", TEAM, "--out", out, "--no-figures"))
    summary, record = des.run(des.TeamScenario.load(TEAM))
    assert summary == line == json.loads((out / "summary.json").read_text())
    written = json.loads((out / "team.json").read_text())
    # The stages' wall-clock seconds differ from run to run; all else is the same.
    assert record.pop("seconds").keys() == written.pop("seconds").keys()
    assert record == written
    assert record["plan"]["waves"]
    # Too short a flight for the plan: the same failing summary through both.
    short = json.loads(run_des("run", TEAM, "--out", tmp_path / "short", "--no-figures",
                               "--duration", 40, expect=1))
    assert des.run(des.TeamScenario.load(TEAM), duration=40)[0] == short
    assert short["formation_kept"] is False


def test_campaign_is_the_same_over_threads_and_index_ranges():
    windy = des.Scenario.load(WINDY)
    one = des.campaign(windy, flights=4, seed=3)
    two = des.campaign(windy, flights=4, seed=3, threads=2)
    assert one == two
    assert one["flights"] == 4 and len(one["records"]) == 4
    # Flights [2, 4) alone are the last two records of the whole campaign.
    tail = des.campaign(windy, flights=2, first=2, seed=3)
    assert tail["records"] == one["records"][2:]
    with pytest.raises(des.InputError, match="threads"):
        des.campaign(windy, flights=2, threads=0)
