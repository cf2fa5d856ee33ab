// des synth --observation normal|relative: help, the two supervisors of a case derived
// by hand (libdes's observation_synthesis_test explains it), what des check says of
// them, --stats keys, --observable overriding the files, and refusals (exit 2).

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

// G: 0 -b-> 1 -a-> 2, 1 -u-> 3 -a-> 4, 0 -d-> 5, all marked; u unobservable, all
// controllable. E allows b a or d and refuses u. Normal: {ε, d}; relative: {ε, b, ba, d}.
const char* const kRelativePlant = R"({"name": "G",
  "events": [{"name": "a", "controllable": true}, {"name": "b", "controllable": true},
             {"name": "d", "controllable": true},
             {"name": "u", "controllable": true, "observable": false}],
  "states": ["0", "1", "2", "3", "4", "5"], "initial": "0",
  "marked": ["0", "1", "2", "3", "4", "5"],
  "transitions": [["0", "b", "1"], ["1", "a", "2"], ["1", "u", "3"], ["3", "a", "4"],
                  ["0", "d", "5"]]})";
const char* const kRelativeSpec = R"({"name": "E",
  "events": [{"name": "a"}, {"name": "b"}, {"name": "d"}, {"name": "u"}],
  "states": ["0", "1", "2", "3"], "initial": "0", "marked": ["0", "1", "2", "3"],
  "transitions": [["0", "b", "1"], ["1", "a", "2"], ["2", "u", "2"], ["0", "d", "3"]]})";

}  // namespace

TEST_CASE("synth --observation: --help names the options") {
  const Run run = run_ok({"synth", "--help"});
  CHECK_THAT(run.out, Catch::Contains("--observation"));
  CHECK_THAT(run.out, Catch::Contains("--observable"));
}

TEST_CASE("synth --observation: the normal and the relative supervisor, checked") {
  ScratchDir dir("synth-observation");
  const std::string g = dir.put("g.json", kRelativePlant), e = dir.put("e.json", kRelativeSpec);
  const std::string normal = (dir.path / "normal.json").string(),
                    relative = (dir.path / "relative.json").string();
  run_ok({"synth", "--plant", g, "--spec", e, "--observation", "normal", "-o", normal});
  run_ok({"synth", "--plant", g, "--spec", e, "--observation", "relative", "-o", relative});
  CHECK(info(normal)["states"] == 2);
  CHECK(info(relative)["states"] == 4);
  // The normal one is normal; the relative one is not (b a looks like b u a), yet
  // observable; both are controllable.
  run_ok({"check", "normal", "--plant", g, "--supervisor", normal});
  CHECK(run_des({"check", "normal", "--plant", g, "--supervisor", relative}).code == 1);
  for (const std::string& k : {normal, relative}) {
    run_ok({"check", "observable", "--plant", g, "--supervisor", k});
    run_ok({"check", "controllable", "--plant", g, "--supervisor", k});
  }
  // With u observed nothing is hidden: both are E's language.
  const std::string all = (dir.path / "all.json").string();
  run_ok({"synth", "--plant", g, "--spec", e, "--observation", "normal", "--observable", "a,b,d,u",
          "-o", all});
  run_ok({"check", "equivalent", all, relative});
}

TEST_CASE("synth --observation: --stats") {
  ScratchDir dir("synth-observation-stats");
  const std::string g = dir.put("g.json", kRelativePlant), e = dir.put("e.json", kRelativeSpec);
  const json stats =
      stdout_json(run_ok({"synth", "--plant", g, "--spec", e, "--observation", "relative", "--stats"}));
  for (const char* key : {"plant_states", "product_states", "observer_states", "estimate_states", "states",
                          "transitions", "marked", "rounds", "engine", "observation", "supervisor_states",
                          "synthesis_ms", "time_ms", "peak_rss_mib"})
    CHECK(stats.contains(key));
  CHECK(stats["observation"] == "relative");
  CHECK(stats["states"] == 4);
  CHECK(stats["plant_states"] == 6);
}

TEST_CASE("synth --observation: refusals") {
  ScratchDir dir("synth-observation-bad");
  const std::string g = dir.put("g.json", kRelativePlant), e = dir.put("e.json", kRelativeSpec);
  const std::string out = (dir.path / "out.json").string();
  Run run = run_des({"synth", "--plant", g, "--spec", e, "--observation", "normal", "--observable", "a,zz",
                     "-o", out});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("zz"));
  run = run_des({"synth", "--plant", g, "--spec", e, "--observable", "a", "-o", out});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("--observation"));
  run = run_des({"synth", "--plant", g, "--spec", e, "--observation", "sometimes"});
  CHECK(run.code == 2);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--engine", "symbolic"}, std::vector<std::string>{"--modular"}}) {
    std::vector<std::string> args{"synth", "--plant", g, "--spec", e, "--observation", "relative", "-o", out};
    args.insert(args.end(), extra.begin(), extra.end());
    run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Catch::Contains("--observation"));
  }
  CHECK_FALSE(std::filesystem::exists(out));
}
