#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

// A plant whose events declare no controllability, and a spec that forbids them all.
const std::string kShuttle = R"({"name": "P", "events": ["go", "back"],
  "states": ["rest", "away"], "initial": "rest", "marked": ["rest"],
  "transitions": [["rest", "go", "away"], ["away", "back", "rest"]]})";
const std::string kStay = R"({"name": "STAY", "events": ["go", "back"], "states": ["here"],
  "initial": "here", "marked": ["here"], "transitions": []})";

// A controllable step into a dead end: only the closed variant keeps it.
const std::string kDeadEnd = R"({"name": "D", "events": [{"name": "a", "controllable": true}],
  "states": ["s", "t"], "initial": "s", "marked": ["s"], "transitions": [["s", "a", "t"]]})";
const std::string kAnyA = R"({"name": "ANY", "events": ["a"], "states": ["q"], "initial": "q",
  "marked": ["q"], "transitions": [["q", "a", "q"]]})";
// Two equivalent marked states: the supervisor has two, its minimal automaton one.
const std::string kTwoStates = R"({"name": "T", "events": ["a"], "states": ["x", "y"],
  "initial": "x", "marked": ["x", "y"], "transitions": [["x", "a", "y"], ["y", "a", "x"]]})";

json stats(const std::vector<std::string>& args) {
  std::vector<std::string> all{"synth", "--stats"};
  all.insert(all.end(), args.begin(), args.end());
  const Run run = run_ok(all);
  CHECK(std::count(run.out.begin(), run.out.end(), '\n') == 1);
  return stdout_json(run);
}

}  // namespace

TEST_CASE("synth: a problem file and the --plant/--spec form give the same supervisor") {
  ScratchDir dir("forms");
  const Run from_problem = run_ok({"synth", kProblem});
  const Run from_files = run_ok({"synth", "--plant", kMachine1 + "," + kMachine2, "--spec", kBuffer});
  CHECK(from_problem.out == from_files.out);
  CHECK(from_problem.err.empty());
  const json supervisor = stdout_json(from_problem);
  CHECK(supervisor["name"] == "supcon(MACH1||MACH2, BUF)");
  CHECK(supervisor["states"].size() == 12);
  CHECK(supervisor["transitions"].size() == 25);
  // Both forms at once: the problem's components come first, the options' are added.
  const std::string half = dir.put("half.json", R"({"plant": [")" + kMachine1 + R"("], "spec": [")" +
                                                    kBuffer + R"("]})");
  CHECK(run_ok({"synth", half, "--plant", kMachine2}).out == from_problem.out);
}

TEST_CASE("synth: .gen components, as options and in a problem file") {
  ScratchDir dir("gen");
  const std::vector<std::pair<std::string, std::string>> copies{
      {kMachine1, "m1.gen"}, {kMachine2, "m2.gen"}, {kBuffer, "buf.gen"}};
  for (const auto& [from, to] : copies) run_ok({"convert", from, dir / to});
  json s = stats({"--plant", dir / "m1.gen", "--plant", dir / "m2.gen", "--spec", dir / "buf.gen"});
  CHECK(s["states"] == 12);
  CHECK(s["transitions"] == 25);
  // Component paths are relative to the problem file.
  const std::string problem = dir.put("p.json", R"({"plant": ["m1.gen", "m2.gen"], "spec": ["buf.gen"]})");
  s = stats({problem});
  CHECK(s["states"] == 12);
  CHECK(s["transitions"] == 25);
}

TEST_CASE("synth --stats prints one line with sizes, rounds, time and memory") {
  const json s = stats({kProblem});
  CHECK(s["plant_states"] == 9);
  CHECK(s["plant_transitions"] == 24);
  CHECK(s["product_states"] == 15);
  CHECK(s["product_transitions"] == 28);
  CHECK(s["bad_states"] == 3);
  CHECK(s["states"] == 12);
  CHECK(s["transitions"] == 25);
  CHECK(s["marked"] == 1);
  CHECK(s["rounds"] == 1);
  REQUIRE(s["synthesis_ms"].is_number());
  REQUIRE(s["time_ms"].is_number());
  CHECK(s["synthesis_ms"].get<double>() >= 0.0);
  CHECK(s["time_ms"].get<double>() >= s["synthesis_ms"].get<double>());  // writing included
  REQUIRE(s["peak_rss_mib"].is_number());
  CHECK(s["peak_rss_mib"].get<double>() > 0.0);
  CHECK(s["engine"] == "explicit");
  CHECK(s["reachable_states"] == 15);
  CHECK(s["supervisor_states"] == 12);
  CHECK(s.size() == 15);
}

TEST_CASE("synth -o writes the supervisor by extension; --dot adds a drawing with disabled events") {
  ScratchDir dir("output");
  const std::string supervisor = run_ok({"synth", kProblem}).out;
  for (const char* name : {"s.json", "s.gen", "s.dot"}) {
    INFO(name);
    const Run run = run_ok({"synth", kProblem, "-o", dir / name});
    CHECK(run.out.empty());
  }
  CHECK(read_text(dir / "s.json") == supervisor);
  CHECK_THAT(read_text(dir / "s.gen"), Catch::StartsWith("<Generator name=\"supcon(MACH1||MACH2, BUF)\">"));
  CHECK_THAT(read_text(dir / "s.dot"), Catch::StartsWith("digraph"));
  CHECK(run_ok({"check", "equivalent", dir / "s.json", dir / "s.gen"}).code == 0);

  // --stats keeps stdout for the statistics; the supervisor goes to the file only.
  const Run both = run_ok({"synth", kProblem, "-o", dir / "t.json", "--dot", dir / "t.dot", "--stats"});
  CHECK(stdout_json(both)["states"] == 12);
  CHECK(read_text(dir / "t.json") == supervisor);
  const std::string dot = read_text(dir / "t.dot");
  CHECK_THAT(dot, Catch::StartsWith("digraph"));
  // With the buffer full MACH1 may not start (a1), with it empty MACH2 may not (a2).
  CHECK_THAT(dot, Catch::Contains("label=\"(idle,idle,full)\", xlabel=\"disabled: a1\""));
  CHECK_THAT(dot, Catch::Contains("label=\"(idle,idle,empty)\", shape=doublecircle, xlabel=\"disabled: a2\""));
  // --dot alone still prints the supervisor.
  CHECK(run_ok({"synth", kProblem, "--dot", dir / "u.dot"}).out == supervisor);
  CHECK(read_text(dir / "u.dot") == dot);
}

TEST_CASE("synth: an empty supervisor exits 0 with \"states\": 0 and a warning") {
  ScratchDir dir("empty");
  const std::string plant = dir.put("p.json", kShuttle), spec = dir.put("s.json", kStay);
  // Unspecified controllability counts as uncontrollable: 'go' cannot be prevented.
  Run run = run_ok({"synth", "--plant", plant, "--spec", spec});
  CHECK(stdout_json(run)["states"] == 0);
  CHECK(stdout_json(run)["transitions"].empty());
  CHECK_THAT(run.err, Catch::StartsWith("des: warning: the supervisor is empty"));
  run = run_ok({"synth", "--plant", plant, "--spec", spec, "--stats", "-o", dir / "sup.json"});
  CHECK(stdout_json(run)["states"] == 0);
  CHECK_THAT(run.err, Catch::Contains("warning"));
  CHECK(info(dir / "sup.json")["states"] == 0);
}

TEST_CASE("synth --controllable makes exactly the listed events controllable") {
  ScratchDir dir("controllable");
  const std::string plant = dir.put("p.json", kShuttle), spec = dir.put("s.json", kStay);
  Run run = run_ok({"synth", "--plant", plant, "--spec", spec, "--controllable", "go", "--stats"});
  CHECK(stdout_json(run)["states"] == 1);
  CHECK(stdout_json(run)["transitions"] == 0);
  CHECK(run.err.empty());
  // Listing only 'back' leaves 'go' uncontrollable again.
  CHECK(stats({"--plant", plant, "--spec", spec, "--controllable", "back"})["states"] == 0);
  // Comma-separated and repeated forms are the same list.
  CHECK(stats({"--plant", plant, "--spec", spec, "--controllable", "back,go"})["states"] == 1);
  CHECK(stats({"--plant", plant, "--spec", spec, "--controllable", "back", "--controllable", "go"})["states"] == 1);
  // The option overrides the problem file's list.
  const std::string problem = dir.put("q.json", R"({"plant": ["p.json"], "spec": ["s.json"], "controllable": ["back"]})");
  CHECK(stats({problem})["states"] == 0);
  CHECK(stats({problem, "--controllable", "go"})["states"] == 1);
  // In the small factory the breakdowns never need disabling, so making them
  // controllable leaves the supervisor as it is.
  CHECK(stats({kProblem, "--controllable", "a1,a2,m1,m2,l1,l2"})["states"] == 12);
  require_input_error(run_des({"synth", "--plant", plant, "--controllable", "go,zz"}), "--controllable", "",
                      "event 'zz' occurs in no input");
}

TEST_CASE("synth --closed keeps controllable dead ends; the problem option does the same") {
  ScratchDir dir("closed");
  const std::string plant = dir.put("d.json", kDeadEnd), spec = dir.put("any.json", kAnyA);
  json s = stats({"--plant", plant, "--spec", spec});
  CHECK(s["states"] == 1);
  CHECK(s["transitions"] == 0);
  s = stats({"--plant", plant, "--spec", spec, "--closed"});
  CHECK(s["states"] == 2);
  CHECK(s["transitions"] == 1);
  const std::string problem =
      dir.put("p.json", R"({"plant": ["d.json"], "spec": ["any.json"], "options": {"closed": true}})");
  CHECK(stats({problem})["states"] == 2);
}

TEST_CASE("synth --minimize writes the minimal automaton of the supervisor") {
  ScratchDir dir("minimize");
  const std::string plant = dir.put("t.json", kTwoStates), spec = dir.put("any.json", kAnyA);
  json s = stats({"--plant", plant, "--spec", spec, "-o", dir / "full.json"});
  CHECK(s["states"] == 2);
  s = stats({"--plant", plant, "--spec", spec, "--minimize", "-o", dir / "min.json"});
  CHECK(s["states"] == 1);
  CHECK(s["transitions"] == 1);
  const json minimal = json::parse(read_text(dir / "min.json"));
  CHECK(minimal["name"] == "supcon(T, ANY)");
  CHECK(minimal["states"] == 1);  // anonymous states: the compact form
  run_ok({"check", "equivalent", dir / "full.json", dir / "min.json"});
  const std::string problem =
      dir.put("p.json", R"({"plant": ["t.json"], "spec": ["any.json"], "options": {"minimize": true}})");
  CHECK(stats({problem})["states"] == 1);
  // The small factory's supervisor is already minimal.
  CHECK(stats({kProblem, "--minimize"})["states"] == 12);
}

TEST_CASE("synth --max-states stops with exit 3 and writes nothing") {
  ScratchDir dir("limit");
  Run run = run_des({"synth", kProblem, "--max-states", "5", "-o", dir / "s.json"});
  INFO(describe(run));
  CHECK(run.code == 3);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::StartsWith("des: stopped: "));
  CHECK_THAT(run.err, Catch::Contains("--max-states 5"));
  CHECK(dir.entries().empty());
  // Enough room: the product has 15 states.
  CHECK(stats({kProblem, "--max-states", "15"})["states"] == 12);
  // The problem file's bound applies unless the option gives one.
  const std::string problem = dir.put(
      "p.json", R"({"plant": [")" + kMachine1 + R"(", ")" + kMachine2 + R"("], "spec": [")" + kBuffer +
                    R"("], "options": {"max_states": 5}})");
  CHECK(run_des({"synth", problem}).code == 3);
  CHECK(stats({problem, "--max-states", "100"})["states"] == 12);
}

TEST_CASE("synth --names chooses named or anonymous result states") {
  const json never = stdout_json(run_ok({"synth", kProblem, "--names", "never"}));
  CHECK(never["states"] == 12);
  const json always = stdout_json(run_ok({"synth", kProblem, "--names", "always"}));
  REQUIRE(always["states"].is_array());
  CHECK(always["states"][0] == "(idle,idle,empty)");
  CHECK(always == stdout_json(run_ok({"synth", kProblem})));
  CHECK(run_des({"synth", kProblem, "--names", "sometimes"}).code == 2);
}

TEST_CASE("synth without a plant, or with a contradicting or nondeterministic one, is an input error") {
  ScratchDir dir("refused");
  require_input_error(run_des({"synth"}), "des synth", "", "no plant");
  require_input_error(run_des({"synth", "--spec", kBuffer}), "des synth", "", "no plant");
  // The buffer's spec says b1 is controllable where MACH1 says it is not.
  const std::string contra = dir.put("b.json", R"({"name": "B", "events": [{"name": "b1", "controllable": true}],
    "states": ["e"], "initial": "e", "marked": ["e"], "transitions": [["e", "b1", "e"]]})");
  Run run = run_des({"synth", "--plant", kMachine1, "--spec", contra});
  INFO(describe(run));
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::StartsWith("des: error: event 'b1' is uncontrollable in 'MACH1' but controllable in 'B'"));
  const std::string nondet = dir.put("n.json", R"({"name": "N", "events": ["a"], "states": ["p", "q", "r"],
    "initial": "p", "marked": ["p"], "transitions": [["p", "a", "q"], ["p", "a", "r"]]})");
  run = run_des({"synth", "--plant", nondet});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains("'N' is nondeterministic"));
}
