// des check diagnosable and des diagnoser: verdicts and exit codes, the JSON line with its
// classes and witness, --observable over the file, the diagnoser file, report and
// --stats, and input errors (exit 2) and bounds (exit 3).

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

// After the unobservable fault f: a then b repeated, as without it (not diagnosable), or
// c repeated, which only a faulty run does (diagnosable); g is a second fault, after which
// the system repeats d.
const char* const kSystem = R"({"name": "G",
  "events": [{"name": "f", "observable": false}, {"name": "g", "observable": false},
             "a", "b", "c", "d"],
  "states": ["0", "1", "2", "3", "4", "5"], "initial": "0",
  "transitions": [["0", "f", "1"], ["1", "a", "2"], ["2", "b", "2"],
                  ["0", "a", "3"], ["3", "b", "3"], ["0", "g", "4"], ["4", "c", "5"],
                  ["5", "d", "5"]]})";

}  // namespace

TEST_CASE("check diagnosable: exit 1 with per-class verdicts and a lasso witness") {
  ScratchDir dir("diagnosable");
  const std::string g = dir.put("g.json", kSystem);
  Run run = run_des({"check", "diagnosable", g, "--fault", "A=f", "--fault", "B=g"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  const json line = stdout_json(run);
  CHECK(line["property"] == "diagnosable");
  CHECK(line["holds"] == false);
  CHECK(line["witness"] == json{"f", "a", "b"});
  CHECK(line["look_alike"] == json{"a", "b"});
  REQUIRE(line["classes"].size() == 2);
  CHECK(line["classes"][0]["name"] == "A");
  CHECK(line["classes"][0]["diagnosable"] == false);
  CHECK(line["classes"][0]["reason"] == "indeterminate cycle");
  CHECK(line["classes"][0]["faulty"] == json{{"prefix", {"f", "a"}}, {"cycle", {"b"}}});
  CHECK(line["classes"][0]["normal"] == json{{"prefix", {"a"}}, {"cycle", {"b"}}});
  CHECK(line["classes"][1]["name"] == "B");
  CHECK(line["classes"][1]["diagnosable"] == true);
  CHECK(line["live"] == true);
  CHECK(line["unobservable_cycle"] == false);
  CHECK_THAT(run.err, Catch::StartsWith("des: diagnosable: does not hold: after a fault of class 'A'"));
}

TEST_CASE("check diagnosable: exit 0 when every class is, one plain --fault being one class") {
  ScratchDir dir("diagnosable_holds");
  const std::string g = dir.put("g.json", kSystem);
  Run run = run_ok({"check", "diagnosable", g, "--fault", "g"});
  json line = stdout_json(run);
  CHECK(line["holds"] == true);
  CHECK(line["classes"][0]["name"] == "F");
  CHECK(line["classes"][0]["faults"] == json{"g"});
  CHECK_FALSE(line.contains("witness"));
  // Hiding c and d leaves g unobserved for ever: an unobservable cycle.
  run = run_des({"check", "diagnosable", g, "--fault", "g", "--observable", "a,b"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  line = stdout_json(run);
  CHECK(line["classes"][0]["reason"] == "unobservable cycle");
  CHECK(line["unobservable_cycle"] == true);
  // f,g in one class: the class fails with f.
  run = run_des({"check", "diagnosable", g, "--fault", "f,g"});
  REQUIRE(run.code == 1);
  CHECK(stdout_json(run)["classes"][0]["faults"] == json{"f", "g"});
  // Standard input.
  run = run_shell("$DES check diagnosable - --fault g < " + shell_quote(g));
  CHECK(run.code == 0);
}

TEST_CASE("check diagnosable: bad input exits 2 naming it, bounds exit 3") {
  ScratchDir dir("diagnosable_errors");
  const std::string g = dir.put("g.json", kSystem);
  Run run = run_des({"check", "diagnosable", g, "--fault", "zz"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("des: error: --fault: event 'zz' occurs in no input"));
  run = run_des({"check", "diagnosable", g, "--fault", "a"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("fault event 'a' is observable"));
  run = run_des({"check", "diagnosable", g, "--fault", "f", "--observable", "a,f"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("leave it out of --observable"));
  run = run_des({"check", "diagnosable", g, "--fault", "A=f", "--fault", "A=g"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("given twice"));
  run = run_des({"check", "diagnosable", g, "--fault", "f", "--observable", "zz"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("--observable: event 'zz' occurs in no input"));
  run = run_des({"check", "diagnosable", g});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("--fault"));
  run = run_des({"check", "diagnosable", g, "--fault", "f", "--max-states", "2"});
  CHECK(run.code == 3);
  CHECK_THAT(run.err, Catch::StartsWith("des: stopped: diagnosable: the verifier of class 'F'"));
}

TEST_CASE("des diagnoser: the automaton named by its pairs, the report and --stats") {
  ScratchDir dir("diagnoser");
  const std::string g = dir.put("g.json", kSystem);
  Run run = run_ok({"diagnoser", g, "--fault", "A=f", "--fault", "B=g", "-o", dir / "d.json",
                    "--report", dir / "r.json", "--stats"});
  const json stats = stdout_json(run);
  CHECK(stats["states"] == 3);
  CHECK(stats["classes"] == json{"A", "B"});
  CHECK(stats["uncertain"] == 2);
  CHECK(stats["faulty"] == 1);
  CHECK(stats["normal"] == 0);
  CHECK(stats.contains("time_ms"));
  const json d = json::parse(read_text(dir / "d.json"));
  CHECK(d["states"][0] == "{0N,1A,4B}");
  CHECK(d["events"] == json{"a", "b", "c", "d"});
  const json report = json::parse(read_text(dir / "r.json"));
  REQUIRE(report["diagnoser_states"].size() == 3);
  CHECK(report["diagnoser_states"][2]["name"] == "{5B}");
  CHECK(report["diagnoser_states"][2]["certain"] == json{"B"});
  CHECK(report["diagnoser_states"][0]["name"] == "{0N,1A,4B}");
  CHECK(report["diagnoser_states"][0]["diagnosis"] == "uncertain");
  CHECK(report["diagnoser_states"][0]["possible"] == json{"A", "B"});
  // Without -o and --stats the diagnoser goes to stdout.
  run = run_ok({"diagnoser", g, "--fault", "f"});
  CHECK(stdout_json(run)["name"] == "diagnoser(G)");
  run = run_ok({"diagnoser", g, "--fault", "f", "-o", dir / "d.gen", "--report", "-"});
  CHECK(stdout_json(run)["states"] == 3);
}

TEST_CASE("des diagnoser: bad input exits 2, bounds exit 3") {
  ScratchDir dir("diagnoser_errors");
  const std::string g = dir.put("g.json", kSystem);
  Run run = run_des({"diagnoser", g, "--fault", "zz", "-o", dir / "d.json"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("--fault: event 'zz' occurs in no input"));
  CHECK_FALSE(fs::exists(dir / "d.json"));
  run = run_des({"diagnoser", g, "--fault", "f", "--report", "-"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("--report"));
  run = run_des({"diagnoser", g, "--fault", "f", "--max-states", "2"});
  CHECK(run.code == 3);
  CHECK_THAT(run.err, Catch::StartsWith("des: stopped: "));
}
