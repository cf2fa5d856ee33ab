// des check observer, occ, lcc and des observer on the small factory's first machine:
// verdicts and exit codes, the JSON lines, the projection written by -o, and bad input
// (exit 2) or a bound reached (exit 3).

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

TEST_CASE("check observer, occ, lcc: --help names --keep") {
  for (const std::string sub : {"observer", "occ", "lcc"}) {
    const Run run = run_des({"check", sub, "--help"});
    INFO(describe(run));
    CHECK(run.code == 0);
    CHECK_THAT(run.out, Catch::Contains("--keep"));
  }
  CHECK_THAT(run_des({"check", "observer", "--help"}).out, Catch::Contains("--closed-only"));
  CHECK_THAT(run_des({"check", "occ", "--help"}).out, Catch::Contains("--controllable"));
  CHECK_THAT(run_des({"observer", "--help"}).out, Catch::Contains("--stats"));
}

TEST_CASE("check observer: exit 0 when it holds, 1 with the counterexample") {
  Run run = run_ok({"check", "observer", kMachine1, "--keep", "b1"});
  CHECK(stdout_json(run) == json{{"property", "observer"}, {"holds", true}});
  run = run_des({"check", "observer", kMachine1, "--keep", "a1", "--keep", "b1"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  const json line = stdout_json(run);
  CHECK(line["holds"] == false);
  CHECK(line["witness"] == json{"a1", "l1", "m1"});
  CHECK(line["look_alike"] == json{"a1"});
  CHECK(line["projection"] == json{"a1"});
  CHECK(line["continuation"] == json{"b1"});
  CHECK_THAT(run.err, Catch::StartsWith("des: observer: does not hold: "));
  // The L-observer: with b1, l1 kept no marked state is promised.
  CHECK(run_des({"check", "observer", kMachine1, "--keep", "b1,l1"}).code == 1);
  run_ok({"check", "observer", kMachine1, "--keep", "b1,l1", "--closed-only"});
  CHECK(run_des({"check", "observer", kMachine1, "--keep", "a1,b1", "--max-states", "2"}).code == 3);
}

TEST_CASE("check occ and lcc: exit codes, witnesses, --controllable") {
  for (const std::string sub : {"occ", "lcc"}) {
    const Run run = run_des({"check", sub, kMachine1, "--keep", "b1"});
    INFO(describe(run));
    REQUIRE(run.code == 1);
    CHECK(stdout_json(run)["projection"].is_array());
    CHECK_THAT(run.err, Catch::StartsWith("des: " + sub + ": does not hold: "));
    run_ok({"check", sub, kMachine1, "--keep", "a1,b1"});
    // b1 made controllable: no kept uncontrollable event is left.
    run_ok({"check", sub, kMachine1, "--keep", "b1", "--controllable", "a1,b1,m1"});
  }
  CHECK(stdout_json(run_des({"check", "occ", kMachine1, "--keep", "b1"}))["witness"] ==
        json{"a1", "b1"});
  CHECK(stdout_json(run_des({"check", "lcc", kMachine1, "--keep", "b1"}))["continuation"] ==
        json{"a1", "b1"});
}

TEST_CASE("des observer: the added events, the projection's size and -o") {
  ScratchDir dir("observer");
  Run run = run_ok({"observer", kMachine1, "--keep", "a1,b1", "-o", dir / "p.json"});
  const json line = stdout_json(run);
  CHECK(line["added"] == json{"l1"});
  CHECK(line["kept"] == json{"a1", "b1", "l1"});
  CHECK(line["states"] == 2);
  CHECK(line["transitions"] == 3);
  CHECK(line["language"] == "marked");
  CHECK_FALSE(line.contains("time_ms"));
  const json projection = json::parse(read_text(dir / "p.json"));
  CHECK(projection["states"] == 2);  // anonymous states, as a count
  // The extended events make an observer.
  run_ok({"check", "observer", kMachine1, "--keep", "a1,b1,l1"});
  run = run_ok({"observer", kMachine1, "--keep", "a1,b1", "--stats", "--closed-only"});
  CHECK(stdout_json(run).contains("time_ms"));
  CHECK(stdout_json(run)["language"] == "closed");
}

TEST_CASE("check observer, occ, lcc and des observer: bad input is exit 2") {
  ScratchDir dir("observer_bad");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", "observer", kMachine1, "--keep", "b1,nope"},
        {"check", "occ", kMachine1, "--keep", "nope"},
        {"check", "lcc", kMachine1, "--keep", "nope"},
        {"observer", kMachine1, "--keep", "nope"}}) {
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Catch::Contains("--keep") && Catch::Contains("'nope'"));
    CHECK(run.out.empty());
  }
  CHECK(run_des({"check", "occ", kMachine1, "--keep", "b1", "--controllable", "nope"}).code == 2);
  CHECK(run_des({"check", "observer", kMachine1}).code == 2);  // --keep is required
  CHECK(run_des({"observer", kMachine1, "--keep", "b1", "-o", "-"}).code == 2);
  const std::string n = dir.put("n.json", R"({"name": "N", "events": ["a"], "states": ["0", "1"],
    "initial": "0", "marked": ["1"], "transitions": [["0", "a", "0"], ["0", "a", "1"]]})");
  for (const std::string sub : {"observer", "lcc"}) {
    const Run run = run_des({"check", sub, n, "--keep", "a"});
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK_THAT(run.err, Catch::Contains("nondeterministic"));
  }
  CHECK(run_des({"observer", n, "--keep", "a"}).code == 2);
}
