// des run on a team (specs/uav/team_*.json): two followers whose straight paths cross,
// so that one waits for the other; the team's summary and every follower's artefacts;
// the files and options a team refuses.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "directory_snapshot.h"
#include "run_des.h"

using namespace des::cli_test;

namespace {
std::string scenario(const std::string& name) { return DES_SOURCE_DIR "/specs/uav/" + name; }
}  // namespace

TEST_CASE("des run flies two crossing followers apart into formation") {
  ScratchDir dir("team_two");
  const Run run = run_ok({"run", scenario("team_two_crossing.json"), "--out", dir / "out", "--no-figures"});
  const nlohmann::json summary = stdout_json(run);
  CHECK(summary == nlohmann::json::parse(read_text(dir / "out/summary.json")));
  CHECK(summary["status"] == "completed");
  CHECK(summary["synthesis"] == "monolithic");
  CHECK(summary["formation_kept"] == true);
  CHECK(summary["entered_forbidden"] == false);
  CHECK(summary["separation_m"] == 4.0);
  CHECK(summary["min_separation_m"].get<double>() >= 4.0);
  // Their straight paths cross: the supervisor holds one back at least once.
  CHECK(summary["waits"].get<int>() >= 1);
  REQUIRE(summary["progress_bound"].is_number());
  CHECK(summary["abstract_steps"].get<int>() <= summary["progress_bound"].get<int>());
  CHECK(summary["supervisor_states"].get<double>() > 1e5);
  REQUIRE(summary["followers"].size() == 2);
  for (const nlohmann::json& follower : summary["followers"]) {
    const std::string name = follower["name"];
    INFO(name);
    CHECK(follower["reach_time_s"].is_number());
    CHECK(follower["min_leader_distance_m"].get<double>() > 3);
    CHECK(follower["labels"].back() == "C0");
    for (const char* file : {"plant.json", "spec.json", "certification.json", "regions.json", "run.csv",
                             "run.json", "run_unsmoothed.csv", "summary.json"})
      CHECK(fs::exists(fs::path(dir / "out") / name / file));
  }
  CHECK(fs::exists(dir / "out/guards.json"));
  const nlohmann::json team = nlohmann::json::parse(read_text(dir / "out/team.json"));
  CHECK(team["waits"].size() == summary["waits"]);
  CHECK(team["trace"].front()["event"] == "left.start_6_19");
  CHECK(team["interacting_pairs"].size() == 1);
}

TEST_CASE("des run on a team replaces its own directory and refuses a foreign file") {
  ScratchDir dir("team_rerun");
  const std::string out = dir / "out";
  const std::string two = scenario("team_two_crossing.json");
  run_ok({"run", two, "--out", out});
  for (const char* figure : {"team_paths.png", "team_separation.png", "team_labels.png", "left/paths.png",
                             "right/label_map.png"})
    CHECK(fs::exists(fs::path(out) / figure));
  CHECK(undeclared_files(out).empty());
  // Again, on the prioritised route, which writes no guards.json; the figures go too.
  CHECK(fs::exists(out + "/guards.json"));
  run_ok({"run", two, "--out", out, "--no-figures", "--synthesis", "prioritised"});
  CHECK_FALSE(fs::exists(out + "/guards.json"));
  CHECK_FALSE(fs::exists(out + "/team_paths.png"));
  CHECK_FALSE(fs::exists(out + "/left/paths.png"));
  CHECK(undeclared_files(out).empty());
  CHECK(dir.entries() == std::vector<std::string>{"out"});
  // A directory an earlier des run wrote, before the manifest, is a run's too.
  fs::remove(out + "/run_manifest.json");
  dir.put("out/supervisors/left|right.json", "{}");
  run_ok({"run", two, "--out", out, "--no-figures", "--synthesis", "prioritised"});
  CHECK_FALSE(fs::exists(out + "/supervisors"));
  // A foreign file in a follower's folder: exit 2 before the work, nothing touched.
  dir.put("out/left/notes.txt", "mine\n");
  const auto before = des::test::directory_snapshot(out);
  require_input_error(run_des({"run", two, "--out", out, "--no-figures"}), out, "", "holds 'left/notes.txt'");
  CHECK(des::test::directory_snapshot(out) == before);
  CHECK(dir.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("des run refuses a team that cannot form and single-follower options") {
  ScratchDir dir("team_refused");
  const std::string broken = scenario("broken_team_impossible.json");
  require_input_error(run_des({"run", broken, "--out", dir / "out", "--no-figures"}), broken,
                      "/followers/1/offset", "");
  CHECK_FALSE(fs::exists(dir / "out"));
  const std::string two = scenario("team_two_crossing.json");
  for (const std::vector<std::string>& option :
       {std::vector<std::string>{"--fig3"}, {"--relative-start", "1,2"}, {"--noise-seed", "3"}}) {
    std::vector<std::string> args{"run", two, "--out", dir / "out", "--no-figures"};
    args.insert(args.end(), option.begin(), option.end());
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  // A command that flies one follower names the team.
  require_input_error(run_des({"abstract", two, "-o", dir / "x.json"}), two, "/followers", "a team");
}

TEST_CASE("des verify checks each follower's regions and the team's flights") {
  ScratchDir dir("team_verify");
  const Run run = run_des({"verify", scenario("team_two_crossing.json"), "--samples", "12", "--threads", "2",
                           "--report", dir / "report.json"});
  INFO(describe(run));
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Catch::Contains("left: no counterexample"));
  CHECK_THAT(run.out, Catch::Contains("team: no counterexample in 12 team flights"));
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "report.json"));
  REQUIRE(report["followers"].size() == 2);
  const nlohmann::json& team = report["team"];
  CHECK(team["runs"] == 12);
  CHECK(team["failures"] == 0);
  CHECK(team["draws"].get<int>() >= 12);
  CHECK(team["min_separation_m"].get<double>() >= 4.0);
  CHECK(team["max_abstract_steps"].get<int>() <= team["max_progress_bound"].get<int>());
}

TEST_CASE("des verify rejects a team whose vertex table is wrong") {
  // One Cr- table of every follower flipped (as broken_flipped_sign.json), offered anyway.
  const Run run = run_des({"verify", scenario("broken_team_flipped_sign.json"), "--assume-certified",
                           "--samples", "6", "--threads", "2"});
  INFO(describe(run));
  CHECK(run.code == 1);
  CHECK_THAT(run.out, Catch::Contains("region R_4_7 Cr-"));
}

TEST_CASE("des run flies three and four followers on the prioritised route") {
  ScratchDir dir("team_more");
  for (const char* name : {"team_three_line.json", "team_four_diamond.json"}) {
    INFO(name);
    const fs::path out = fs::path(dir / "out") / name;
    const Run run = run_ok({"run", scenario(name), "--out", out.string(), "--no-figures"});
    const nlohmann::json summary = stdout_json(run);
    CHECK(summary["status"] == "completed");
    CHECK(summary["synthesis"] == "prioritised");  // automatic, beyond two followers
    CHECK(summary["formation_kept"] == true);
    CHECK(summary["entered_forbidden"] == false);
    CHECK(summary["min_separation_m"].get<double>() >= 4.0);
    REQUIRE(summary["progress_bound"].is_number());
    CHECK(summary["abstract_steps"] == summary["progress_bound"]);
    // The plan's path: the initial state, one per start and detection, one per step.
    CHECK(summary["supervisor_states"].get<int>() ==
          1 + 2 * static_cast<int>(summary["followers"].size()) + summary["abstract_steps"].get<int>());
    for (const nlohmann::json& follower : summary["followers"]) CHECK(follower["labels"].back() == "C0");
    CHECK_FALSE(fs::exists(out / "guards.json"));
    const nlohmann::json team = nlohmann::json::parse(read_text((out / "team.json").string()));
    CHECK(team["seconds"]["planner"].is_number());
    REQUIRE(team["plan"]["waves"].is_array());
    CHECK(team["plan"]["steps"] == summary["progress_bound"]);
    CHECK(team["plan"]["time_bound_s"].get<double>() > summary["followers"][0]["reach_time_s"].get<double>());
    CHECK(team["interacting_pairs"].size() >= 2);
  }
  // The line's outer followers cross the middle one's path: someone waits.
  const nlohmann::json line = nlohmann::json::parse(read_text(dir / "out/team_three_line.json/summary.json"));
  CHECK(line["waits"].get<int>() >= 1);
  const nlohmann::json diamond = nlohmann::json::parse(read_text(dir / "out/team_four_diamond.json/team.json"));
  CHECK(diamond["plan"]["waves"].size() == 1);  // their turns are apart: all four fly at once
  // Too short a flight for the plan: said before the run, and why the run fails after.
  const Run short_run = run_des({"run", scenario("team_three_line.json"), "--out", dir / "short", "--no-figures",
                                 "--duration", "60"});
  CHECK(short_run.code == 1);
  CHECK_THAT(short_run.err, Catch::Contains("the plan may need up to"));
  CHECK_THAT(short_run.err, Catch::Contains("did not reach and keep its formation within the run's 60 s"));
  CHECK(stdout_json(short_run)["formation_kept"] == false);
  // The route by name on two followers, and a name that is none.
  const Run two = run_ok({"run", scenario("team_two_crossing.json"), "--out", dir / "two", "--no-figures",
                          "--synthesis", "prioritised"});
  CHECK(stdout_json(two)["synthesis"] == "prioritised");
  const Run wrong = run_des({"run", scenario("team_two_crossing.json"), "--out", dir / "x", "--synthesis", "greedy"});
  CHECK(wrong.code == 2);
  CHECK_FALSE(fs::exists(dir / "x"));
}

TEST_CASE("des verify flies four followers from sampled joint starts") {
  ScratchDir dir("team_verify_four");
  const Run run = run_des({"verify", scenario("team_four_diamond.json"), "--samples", "16", "--threads", "2",
                           "--report", dir / "report.json"});
  INFO(describe(run));
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Catch::Contains("team: no counterexample in 16 team flights"));
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "report.json"));
  CHECK(report["synthesis"] == "prioritised");
  CHECK(report["supervisor_states"].is_null());  // one plan per joint start
  REQUIRE(report["followers"].size() == 4);
  // The four share their partition, tables and certificates: one region check for all.
  CHECK(report["followers"][0]["shared_with"].is_null());
  for (int i = 1; i < 4; ++i) CHECK(report["followers"][i]["shared_with"] == "north");
  CHECK_THAT(run.out, Catch::Contains("west: no counterexample in"));
  CHECK_THAT(run.out, Catch::Contains("(the checks of north, which read the same)"));
  CHECK(report["team"]["failures"] == 0);
  CHECK(report["team"]["min_separation_m"].get<double>() >= 4.0);
}

namespace {
// The three followers of the refinement issue: west and south start 11.2 m apart in
// regions of the paper's partition closer than the 3 m separation.
std::string crossing_three(const std::string& extra) {
  return R"({"name": "crossing_three", "Rm": 50, "nr": 10, "ntheta": 20,
    "vertex_speed": 1.3, "safety_radius_m": 3, "separation_m": 3, "duration_s": 200,
    "target_ring": 1, "leader_path": {"type": "line", "start": [0, 0], "velocity": [1.0, 0.5]},)" +
         extra + R"(
    "followers": [{"name": "west", "offset": [-20, 0], "start": [10, 20]},
                  {"name": "east", "offset": [20, 0], "start": [-15, -25]},
                  {"name": "south", "offset": [0, -25], "start": [0, 15]}]})";
}
}  // namespace

TEST_CASE("des run keeps others apart from where a waiting follower holds, not its region") {
  // West and south start 11.2 m apart in regions closer than the separation: apart by
  // where they hold under C0, the paper's partition flies them.
  ScratchDir dir("team_held");
  const std::string file = dir / "crossing_three.json";
  write_text(file, crossing_three(""));
  const std::string out = dir / "out";
  const Run run = run_ok({"run", file, "--out", out, "--no-figures", "--duration", "400"});
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  CHECK(summary["formation_kept"] == true);
  CHECK(summary["min_separation_m"].get<double>() >= 3);
  CHECK(summary["entered_forbidden"] == false);
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/team.json"));
  CHECK(record["plan"].contains("waves"));
  for (const nlohmann::json& follower : record["followers"]) {
    CHECK(follower["partition"] == nlohmann::json({{"Rm", 50.0}, {"nr", 10}, {"ntheta", 20}}));
    CHECK(follower["refined"].is_null());
  }
  CHECK(record["followers"][0]["start_region"] == "R_7_2");
}

TEST_CASE("des run draws a refused team's starts and partitions, with no traceback") {
  // South starts 3.5 m from west, so near that where they would hold comes closer than
  // the 3 m separation; max_regions at the paper's 171 regions forbids any refinement.
  ScratchDir dir("team_refused_figures");
  const std::string file = dir / "crossing_three.json";
  std::string text = crossing_three(R"( "max_regions": 171,)");
  text.replace(text.find("[0, 15]"), 7, "[10, 23.5]");
  write_text(file, text);
  const std::string out = dir / "out";
  const Run run = run_des({"run", file, "--out", out});
  CHECK(run.code == 1);
  CHECK_THAT(run.err, Catch::Contains("start in conflict; no partition it names can be refined within max_regions"));
  CHECK_THAT(run.err, !Catch::Contains("Traceback") && !Catch::Contains("no figures"));
  CHECK(fs::exists(fs::path(out) / "team_paths.png"));
  for (const char* follower : {"west", "east", "south"}) CHECK(fs::exists(fs::path(out) / follower / "paths.png"));
  CHECK(undeclared_files(out).empty());
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/team.json"));
  CHECK(record["plan"]["refused"] ==
        "west in R_7_2 and south in R_9_5 start in conflict; no partition it names can be refined within max_regions");
  REQUIRE(record["followers"].size() == 3);
  CHECK(record["followers"][0]["start_region"] == "R_7_2");
  CHECK(record["followers"][2]["start"] == nlohmann::json::array({10.0, 23.5}));
  CHECK(record["followers"][1]["partition"] == nlohmann::json({{"Rm", 50.0}, {"nr", 10}, {"ntheta", 20}}));
  CHECK(record["followers"][1]["refined"].is_null());
}

TEST_CASE("des run flies eight followers on a ring, their partitions refined") {
  ScratchDir dir("team_eight");
  const std::string out = dir / "out";
  const Run run = run_ok({"run", scenario("team_eight_ring.json"), "--out", out, "--no-figures"});
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  CHECK(summary["synthesis"] == "prioritised");
  CHECK(summary["formation_kept"] == true);
  CHECK(summary["entered_forbidden"] == false);
  CHECK(summary["min_separation_m"].get<double>() >= 4);
  REQUIRE(summary["followers"].size() == 8);
  const nlohmann::json record = nlohmann::json::parse(read_text(out + "/team.json"));
  // The file's partitions cannot separate the starts: every follower flies a finer one.
  for (const nlohmann::json& follower : record["followers"]) {
    CHECK(follower["partition"]["nr"] == 19);
    CHECK(follower["refined"].is_string());
  }
  CHECK(record["plan"]["waves"].size() == 2);
}
