// des abstract, des simulate and des run on the formation scenarios of specs/uav: the
// files they write, the summary's figures against the scenario, and their exit codes.

#include <cmath>
#include <cstdlib>

#include "directory_snapshot.h"
#include "run_des.h"

using namespace des::cli_test;

namespace {

std::string scenario(const std::string& name) { return DES_SOURCE_DIR "/specs/uav/" + name; }

}  // namespace

TEST_CASE("des abstract writes plant, specification and certification report") {
  ScratchDir dir("abstract");
  const Run run = run_ok({"abstract", scenario("paper_flight_test.json"), "-o", dir / "plant.json",
                          "--spec-out", dir / "spec.json", "--report", dir / "cert.json"});
  const nlohmann::json line = stdout_json(run);
  CHECK(line["regions"] == 9 * 19);
  // Every label certifies in every region except Cr- in ring 1 (structurally excluded).
  CHECK(line["labels_available"] == 9 * 19 * 5 - 19);
  CHECK(line["labels_failed"] == 0);
  CHECK(line["worst_margin"].get<double>() > 0);
  CHECK(info(dir / "plant.json")["states"] == line["plant_states"]);
  CHECK(info(dir / "spec.json")["states"] == 3);
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "cert.json"));
  CHECK(report["failures"].empty());
  CHECK(report["margins"]["R_1_1"]["Cr-"].is_null());
}

TEST_CASE("des abstract reports the labels a coarse partition loses") {
  ScratchDir dir("coarse");
  nlohmann::json spec = nlohmann::json::parse(read_text(scenario("paper_flight_test.json")));
  spec["ntheta"] = 4;  // sectors of 120 degrees: Ctheta+ and Ctheta- fail Theorem 2
  const std::string file = dir.put("coarse.json", spec.dump());
  const Run run = run_ok({"abstract", file, "-o", dir / "plant.json", "--report", dir / "cert.json"});
  CHECK(stdout_json(run)["labels_failed"].get<int>() >= 2 * 9 * 3);
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "cert.json"));
  std::size_t theta_failures = 0;
  for (const nlohmann::json& failure : report["failures"]) {
    CHECK(failure["margin"].get<double>() <= 0);
    CHECK_FALSE(failure["reason"].get<std::string>().empty());
    if (failure["label"] == "Ctheta+" || failure["label"] == "Ctheta-") ++theta_failures;
  }
  CHECK(theta_failures == 2 * 9 * 3);  // every region loses both turning labels
}

TEST_CASE("des run reaches and keeps the formation on the paper's flight test") {
  ScratchDir dir("run");
  const Run run = run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out", "--no-figures"});
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "out/summary.json"));
  CHECK(stdout_json(run) == summary);
  for (const char* file : {"plant.json", "spec.json", "supervisor.json", "supervisor.dot",
                           "certification.json", "regions.json", "run.csv", "run.json",
                           "run_unsmoothed.csv"})
    CHECK(fs::exists(dir / (std::string("out/") + file)));
  REQUIRE(summary["reach_time_s"].is_number());
  // The paper reports the first circle reached after about 17 s.
  CHECK(summary["reach_time_s"].get<double>() > 10);
  CHECK(summary["reach_time_s"].get<double>() < 25);
  CHECK(summary["formation_kept"] == true);
  CHECK(summary["entered_forbidden"] == false);
  // Ring 1 has radius 50/9 m.
  CHECK(summary["final_distance_m"].get<double>() < 50.0 / 9);
  CHECK(summary["min_leader_distance_m"].get<double>() > 3);
  CHECK(summary["labels"].back() == "C0");
  CHECK(summary["ob_events"] == 0);
}

TEST_CASE("des run avoids a leader on the inward path, and smoothing removes the jumps") {
  ScratchDir dir("obstacle");
  run_ok({"run", scenario("leader_on_path.json"), "--out", dir / "out", "--no-figures"});
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "out/summary.json"));
  CHECK(summary["ob_events"].get<int>() >= 1);
  CHECK(summary["entered_forbidden"] == false);
  CHECK(summary["min_leader_distance_m"].get<double>() > 3);
  CHECK(summary["formation_kept"] == true);
  const double smoothed = summary["max_control_step"], jumped = summary["max_control_step_unsmoothed"];
  // Without smoothing the switch Cr- -> Ctheta+ moves a vertex value by a large angle at
  // once; with it the rotation spreads over 0.5 s (50 samples).
  CHECK(jumped > 0.5);
  CHECK(smoothed < jumped / 10);
}

TEST_CASE("des run with the Fig. 3 supervisor also forms on the paper's flight test") {
  ScratchDir dir("fig3");
  const Run run = run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out",
                          "--fig3", "--no-figures"});
  const nlohmann::json summary = stdout_json(run);
  CHECK(summary["supervisor"] == "fig3");
  CHECK(summary["formation_kept"] == true);
}

TEST_CASE("des simulate runs a supervisor written by des run, and rejects a foreign one") {
  ScratchDir dir("simulate");
  run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out", "--no-figures"});
  const Run run = run_ok({"simulate", scenario("paper_flight_test.json"), "--supervisor",
                          dir / "out/supervisor.json", "-o", dir / "again.csv"});
  CHECK(stdout_json(run)["status"] == "completed");
  CHECK(read_text(dir / "again.csv") == read_text(dir / "out/run.csv"));
  const Run foreign = run_des({"simulate", scenario("paper_flight_test.json"), "--supervisor",
                               spec_file("small_factory/buffer.json"), "-o", dir / "bad.csv"});
  CHECK(foreign.code == 2);
  CHECK_FALSE(fs::exists(dir / "bad.csv"));
}

TEST_CASE("des simulate and des verify read the plant des run wrote, and refuse another's") {
  ScratchDir dir("given_plant");
  run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out", "--no-figures"});
  const Run run = run_ok({"simulate", scenario("paper_flight_test.json"), "--supervisor",
                          dir / "out/supervisor.json", "--plant", dir / "out/plant.json", "-o",
                          dir / "again.csv"});
  CHECK(stdout_json(run)["status"] == "completed");
  CHECK(read_text(dir / "again.csv") == read_text(dir / "out/run.csv"));
  const Run verified =
      run_ok({"verify", scenario("paper_flight_test.json"), "--supervisor",
              dir / "out/supervisor.json", "--plant", dir / "out/plant.json", "--samples", "4"});
  CHECK_THAT(verified.out, Catch::StartsWith("no counterexample in "));

  // The plant of the leader on the path forbids regions the flight test enters.
  run_ok({"abstract", scenario("leader_on_path.json"), "-o", dir / "other.json"});
  const Run other = run_des({"simulate", scenario("paper_flight_test.json"), "--supervisor",
                             dir / "out/supervisor.json", "--plant", dir / "other.json", "-o",
                             dir / "bad.csv"});
  require_input_error(other, dir / "other.json", "state I", "not the scenario's abstraction");
  CHECK_FALSE(fs::exists(dir / "bad.csv"));
  const Run alone = run_des({"verify", scenario("paper_flight_test.json"), "--plant",
                             dir / "out/plant.json", "--samples", "4"});
  CHECK(alone.code == 2);
  CHECK_THAT(alone.err, Catch::Contains("--supervisor"));
}

TEST_CASE("des plot draws a run's figures, and names what it cannot draw") {
  ScratchDir dir("plot");
  run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out", "--no-figures"});
  const Run missing = run_des({"plot", dir / "nowhere"});
  CHECK(missing.code == 2);
  // The plotting script is the project's own; a failing interpreter is reported, not fatal
  // to anything written before.
  ::setenv("DES_PYTHON", "/bin/false", 1);
  const Run failing = run_des({"plot", dir / "out"});
  ::unsetenv("DES_PYTHON");
  CHECK(failing.code == 2);
  CHECK_THAT(failing.err, Catch::Contains("no figures"));
  CHECK(fs::exists(dir / "out/summary.json"));
  // A directory des run does not own gets no figures: refused, left as it was.
  const std::string foreign = dir / "foreign";
  fs::create_directories(foreign);
  write_text(foreign + "/notes.txt", "mine\n");
  const Run refused = run_des({"plot", foreign});
  CHECK(refused.code == 2);
  CHECK_THAT(refused.err, Catch::Contains("notes.txt"));
  CHECK_FALSE(fs::exists(foreign + "/paths.png"));
  CHECK(read_text(foreign + "/notes.txt") == "mine\n");
}

TEST_CASE("des run replaces its own directory, figures included, and refuses another's") {
  ScratchDir dir("rerun");
  const std::string out = dir / "out";
  const std::string flight = scenario("paper_flight_test.json");
  run_ok({"run", flight, "--out", out});
  // The figures plot_formation.py drew are the ones the manifest expects.
  for (const char* figure : {"paths.png", "follower_states.png", "control.png", "distance.png", "label_map.png"})
    CHECK(fs::exists(fs::path(out) / figure));
  CHECK(undeclared_files(out).empty());
  const nlohmann::json manifest = nlohmann::json::parse(read_text(out + "/run_manifest.json"));
  CHECK(manifest["files"].size() == 10);
  CHECK(manifest["later"].size() == 5);
  // Twice, as scripts/demo.sh does; then without figures, which removes the old ones.
  const std::string summary = read_text(out + "/summary.json");
  run_ok({"run", flight, "--out", out});
  CHECK(read_text(out + "/summary.json") == summary);
  CHECK(undeclared_files(out).empty());
  run_ok({"run", flight, "--out", out, "--no-figures"});
  CHECK_FALSE(fs::exists(out + "/paths.png"));
  CHECK(directory_entries(out).size() == 11);
  CHECK(dir.entries() == std::vector<std::string>{"out"});
  // A directory an earlier des run wrote, before the manifest, is a run's too.
  fs::remove(out + "/run_manifest.json");
  run_ok({"run", flight, "--out", out, "--no-figures"});
  CHECK(fs::exists(out + "/run_manifest.json"));

  // A foreign file: refused before the work, the directory left as it was.
  dir.put("out/notes.txt", "mine\n");
  const auto before = des::test::directory_snapshot(out);
  require_input_error(run_des({"run", flight, "--out", out}), out, "", "holds 'notes.txt'");
  CHECK(des::test::directory_snapshot(out) == before);
  CHECK(dir.entries() == std::vector<std::string>{"out"});
  // Another command's directory is not a run's, nor a run's another command's.
  run_ok({"synth", "--modular", kProblem, "-o", dir / "modular"});
  require_input_error(run_des({"run", flight, "--out", dir / "modular", "--no-figures"}), dir / "modular",
                      "", "holds '");
  fs::remove(out + "/notes.txt");
  require_input_error(run_des({"codegen", kMachine1, "--lang", "c", "-o", out}), out, "", "holds '");
  require_input_error(run_des({"synth", "--modular", kProblem, "-o", out}), out, "", "holds '");
  const std::string plain = dir.put("plain", "x\n");
  require_input_error(run_des({"run", flight, "--out", plain}), plain, "", "not a directory");
  CHECK(read_text(plain) == "x\n");
}

TEST_CASE("a scenario whose leader covers the target ring is refused with exit 2") {
  ScratchDir dir("impossible");
  nlohmann::json spec = nlohmann::json::parse(read_text(scenario("paper_flight_test.json")));
  spec["leader"] = {0.0, 0.0};
  spec["safety_radius_m"] = 10.0;
  const std::string file = dir.put("impossible.json", spec.dump());
  const Run run = run_des({"run", file, "--out", dir / "out", "--no-figures"});
  INFO(describe(run));
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("impossible"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("des run flies the windy flight test within its certified wind, without chatter") {
  ScratchDir dir("windy");
  const Run run =
      run_ok({"run", scenario("paper_flight_test_windy.json"), "--out", dir / "out", "--no-figures"});
  const nlohmann::json summary = stdout_json(run);
  CHECK(summary["formation_kept"] == true);
  CHECK(summary["entered_forbidden"] == false);
  CHECK(summary["status"] == "completed");
  // The gusts' bound is 0.2 m/s; every label the plant offers withstands more.
  CHECK(summary["max_disturbance_mps"].get<double>() > 0.2);
  CHECK(summary["detections"].get<int>() >= 3);
  CHECK(summary["chatter"] == 0);
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "out/certification.json"));
  CHECK(report["max_disturbance_mps"] == summary["max_disturbance_mps"]);
  CHECK(report["max_disturbance_by_label"]["R_1_1"]["Cr-"].is_null());
  CHECK(report["max_disturbance_by_label"]["R_4_8"]["Cr-"].get<double>() > 0.2);
  // The turning labels of ring 1 cannot keep their sector across a 0.65 m band.
  CHECK(report["max_disturbance_by_label"]["R_1_1"]["Ctheta+"].get<double>() < 0.2);

  const Run line = run_ok({"abstract", scenario("paper_flight_test_windy.json"), "-o",
                           dir / "plant.json"});
  CHECK(stdout_json(line)["max_disturbance_mps"] == summary["max_disturbance_mps"]);
  const Run simulated = run_ok({"simulate", scenario("paper_flight_test_windy.json"),
                                "--supervisor", dir / "out/supervisor.json", "-o", dir / "again.csv"});
  CHECK(stdout_json(simulated)["chatter"] == 0);
  CHECK(read_text(dir / "again.csv") == read_text(dir / "out/run.csv"));
}

TEST_CASE("without hysteresis the noisy detector chatters and the closed loop stops") {
  ScratchDir dir("no_hysteresis");
  nlohmann::json spec = nlohmann::json::parse(read_text(scenario("paper_flight_test_windy.json")));
  spec["detector_hysteresis_m"] = 0.0;
  const std::string file = dir.put("no_hysteresis.json", spec.dump());
  const Run run = run_des({"run", file, "--out", dir / "out", "--no-figures"});
  INFO(describe(run));
  CHECK(run.code == 1);
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "out/summary.json"));
  CHECK(summary["status"] == "event_rejected");
  CHECK(summary["chatter"].get<int>() >= 1);
  // The band narrows to the noise alone, 0.3 m, and ring 1's turning labels, removed at
  // 0.65 m, are kept: they set the least bound, still above the 0.2 m/s asked.
  CHECK(summary["max_disturbance_mps"].get<double>() > 0.2);
  CHECK(summary["max_disturbance_mps"].get<double>() < 0.25);
}

TEST_CASE("a wind beyond every certificate empties the plant, as the other broken specs fail") {
  ScratchDir dir("too_windy");
  const Run run = run_des({"run", scenario("broken_too_windy.json"), "--out", dir / "out", "--no-figures"});
  INFO(describe(run));
  CHECK(run.code == 1);
  CHECK_THAT(run.err, Catch::Contains("the supervisor is empty"));
  const Run abstract = run_ok({"abstract", scenario("broken_too_windy.json"), "-o",
                               dir / "plant.json", "--report", dir / "cert.json"});
  const nlohmann::json line = stdout_json(abstract);
  CHECK(line["labels_available"] == 0);
  CHECK(line["max_disturbance_mps"].is_null());
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "cert.json"));
  for (const nlohmann::json& failure : report["failures"])
    CHECK_THAT(failure["reason"].get<std::string>(),
               Catch::Contains("does not exceed the disturbance bound 0.8 m/s"));
}

TEST_CASE("a nominal scenario's outputs carry none of the real-air keys") {
  ScratchDir dir("nominal");
  const Run run = run_ok({"run", scenario("paper_flight_test.json"), "--out", dir / "out", "--no-figures"});
  const nlohmann::json summary = stdout_json(run);
  for (const char* key : {"max_disturbance_mps", "detections", "chatter"}) CHECK_FALSE(summary.contains(key));
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "out/certification.json"));
  CHECK_FALSE(report.contains("max_disturbance_mps"));
  CHECK_FALSE(report.contains("max_disturbance_by_label"));
  // The nominal path is the exact-crossing one: its switches happen between samples.
  const nlohmann::json trajectory = nlohmann::json::parse(read_text(dir / "out/run.json"));
  bool between = false;
  for (const nlohmann::json& change : trajectory["switches"]) {
    const double hundredths = change["t"].get<double>() * 100;
    between = between || std::abs(hundredths - std::round(hundredths)) > 1e-6;
  }
  CHECK(between);
}

TEST_CASE("real-air keys are validated with their JSON pointer and exit 2") {
  ScratchDir dir("air_errors");
  const nlohmann::json windy =
      nlohmann::json::parse(read_text(scenario("paper_flight_test_windy.json")));
  struct Bad {
    const char* pointer;
    nlohmann::json value;
    const char* place;
    const char* reason;
  };
  const std::vector<Bad> cases = {
      {"/disturbance/realisation", {{"type", "constant"}, {"velocity", {0.3, 0.0}}},
       "/disturbance/realisation/velocity", "exceeds the disturbance bound bound_mps = 0.2"},
      {"/disturbance/realisation/mean", {0.0, -0.25}, "/disturbance/realisation/mean",
       "exceeds the disturbance bound"},
      {"/disturbance/realisation/type", "storm", "/disturbance/realisation/type",
       "unknown realisation type \"storm\""},
      {"/disturbance/realisation/period_s", 0.0, "/disturbance/realisation/period_s",
       "expected a positive number"},
      {"/disturbance/realisation/amplitude_mps", -0.1, "/disturbance/realisation/amplitude_mps",
       "expected a number >= 0"},
      {"/disturbance/bound_mps", -1.0, "/disturbance/bound_mps", "expected a number >= 0"},
      {"/disturbance/gust", 1.0, "/disturbance/gust", "unknown key"},
      {"/position_noise_m", -0.3, "/position_noise_m", "expected a number >= 0"},
      {"/detector_hysteresis_m", "wide", "/detector_hysteresis_m", "number"},
      {"/regulation_lag_s", -0.3, "/regulation_lag_s", "expected a number >= 0"},
      {"/noise_seed", -7, "/noise_seed", "non-negative integer"},
  };
  for (const Bad& bad : cases) {
    nlohmann::json spec = windy;
    spec[nlohmann::json::json_pointer(bad.pointer)] = bad.value;
    const std::string file = dir.put("bad.json", spec.dump());
    INFO(bad.pointer);
    require_input_error(run_des({"run", file, "--out", dir / "out", "--no-figures"}), file,
                        bad.place, bad.reason);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
}
