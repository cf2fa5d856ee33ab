// des reduce, des synth --reduce and des check control-equivalent through the command:
// sizes on the textbook problems, the verdicts and exit codes of docs/cli.md.

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

std::string supervisor(const ScratchDir& dir) {
  run_ok({"synth", kProblem, "-o", dir / "sup.json"});
  return dir / "sup.json";
}

Run control_equivalent(const std::string& sup, const std::string& reduced) {
  return run_des({"check", "control-equivalent", "--plant", kMachine1 + "," + kMachine2,
                  "--supervisor", sup, "--reduced", reduced});
}

}  // namespace

TEST_CASE("reduce and check control-equivalent: --help") {
  Run run = run_ok({"reduce", "--help"});
  CHECK_THAT(run.out, Catch::Contains("--plant") && Catch::Contains("--supervisor") &&
                          Catch::Contains("--stats") && Catch::Contains("--output"));
  run = run_ok({"check", "control-equivalent", "--help"});
  CHECK_THAT(run.out, Catch::Contains("--plant") && Catch::Contains("--supervisor") &&
                          Catch::Contains("--reduced"));
  CHECK_THAT(run_ok({"synth", "--help"}).out, Catch::Contains("--reduce"));
}

TEST_CASE("reduce: the small factory's supervisor to two states, control-equivalent") {
  ScratchDir dir("reduce");
  const std::string sup = supervisor(dir);
  const json stats = stdout_json(run_ok({"reduce", "--plant", kMachine1, "--plant", kMachine2,
                                         "--supervisor", sup, "-o", dir / "red.json", "--stats"}));
  CHECK(stats["supervisor_states"] == 12);
  CHECK(stats["live_states"] == 12);
  CHECK(stats["states"] == 2);
  CHECK(stats.contains("reduction_ms"));
  CHECK(stats.contains("time_ms"));
  CHECK(info(dir / "red.json")["states"] == 2);
  const Run run = control_equivalent(sup, dir / "red.json");
  INFO(describe(run));
  CHECK(run.code == 0);
  CHECK(stdout_json(run) == json{{"property", "control-equivalent"}, {"holds", true}});
  // Without -o and --stats the result goes to stdout; .gen by --format.
  CHECK(stdout_json(run_ok({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup}))
            ["states"] == 2);
  CHECK_THAT(run_ok({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup,
                     "--format", "gen"}).out,
             !Catch::StartsWith("{"));
}

TEST_CASE("synth --reduce writes the reduced supervisor") {
  ScratchDir dir("synth_reduce");
  const std::string sup = supervisor(dir);
  const json stats = stdout_json(run_ok({"synth", "--stats", kProblem, "--reduce", "-o", dir / "red.json",
                                         "--dot", dir / "red.dot"}));
  CHECK(stats["states"] == 2);
  CHECK(stats["unreduced_states"] == 12);
  CHECK(control_equivalent(sup, dir / "red.json").code == 0);
  // The reduced supervisor's disabled events are drawn: a2 in the empty buffer state.
  CHECK_THAT(read_text(dir / "red.dot"), Catch::Contains("a2"));
  const json transfer = stdout_json(run_ok({"synth", "--stats", spec_file("transfer_line/problem.json"),
                                            "--reduce"}));
  CHECK(transfer["unreduced_states"] == 28);
  CHECK(transfer["states"] == 8);
}

TEST_CASE("check control-equivalent: exit 1 with a shortest distinguishing string") {
  ScratchDir dir("control_equivalent");
  const std::string sup = supervisor(dir);
  run_ok({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup, "-o", dir / "red.json"});
  // Break the reduction: b1 (buffer filled) leads back to the state where a1 is enabled.
  json reduced = json::parse(read_text(dir / "red.json"));
  const auto& events = reduced["events"];
  std::size_t b1 = 0;
  while (events[b1]["name"] != "b1") ++b1;
  bool flipped = false;
  for (auto& t : reduced["transitions"])
    if (t[1] == b1 && t[0] == 0 && t[2] == 1) t[2] = 0, flipped = true;
  REQUIRE(flipped);
  write_text(dir / "broken.json", reduced.dump());
  Run run = control_equivalent(sup, dir / "broken.json");
  INFO(describe(run));
  REQUIRE(run.code == 1);
  json verdict = stdout_json(run);
  CHECK(verdict["property"] == "control-equivalent");
  CHECK(verdict["holds"] == false);
  // After a1 b1 both machines are idle with the buffer full: the broken supervisor is
  // back in its marked state, which is the shortest difference (a1 next is another).
  CHECK(verdict["witness"] == json{"a1", "b1"});
  CHECK_THAT(verdict["explanation"].get<std::string>(), Catch::Contains("marked language"));
  CHECK_THAT(run.err, Catch::StartsWith("des: control-equivalent: does not hold: "));
  // Marking alone: the reduced supervisor marks nothing.
  reduced = json::parse(read_text(dir / "red.json"));
  reduced["marked"] = json::array();
  write_text(dir / "unmarked.json", reduced.dump());
  run = control_equivalent(sup, dir / "unmarked.json");
  REQUIRE(run.code == 1);
  verdict = stdout_json(run);
  CHECK(verdict["witness"] == json::array());
  CHECK_THAT(verdict["explanation"].get<std::string>(), Catch::Contains("marked language"));
}

TEST_CASE("reduce and check control-equivalent: bad input and bounds") {
  ScratchDir dir("reduce_bad");
  const std::string sup = supervisor(dir);
  // Events no plant component has are the supervisor's own, left to it by the plant (as
  // synthesis leaves a specification's own events): a supervisor with MACH2's events
  // reduces against MACH1 alone, and the result controls MACH1 as it does.
  const std::string reduced = dir / "reduced_alone.json";
  Run run = run_des({"reduce", "--plant", kMachine1, "--supervisor", sup, "-o", reduced});
  CHECK(run.code == 0);
  run = run_des({"check", "control-equivalent", "--plant", kMachine1, "--supervisor", sup,
                 "--reduced", reduced});
  CHECK(run.code == 0);
  // A stranger's own event is decided, not refused: its closed loop differs.
  const std::string stranger = dir / "stranger.json";
  write_text(stranger, R"({"name": "X", "events": ["a1", "zz"], "states": ["0"], "initial": "0",
    "marked": ["0"], "transitions": [["0", "zz", "0"]]})");
  run = control_equivalent(sup, stranger);
  CHECK(run.code == 1);
  // Usage errors.
  CHECK(run_des({"reduce", "--plant", kMachine1}).code == 2);
  CHECK(run_des({"reduce", "--supervisor", sup}).code == 2);
  CHECK(run_des({"reduce", "--plant", dir / "missing.json", "--supervisor", sup}).code == 2);
  CHECK(run_des({"check", "control-equivalent", "--plant", kMachine1, "--supervisor", sup}).code == 2);
  // Invalid JSON names the file.
  write_text(dir / "broken.json", "{");
  run = run_des({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", dir / "broken.json"});
  CHECK(run.code == 2);
  CHECK_THAT(run.err, Catch::Contains(dir / "broken.json"));
  // Bounds.
  run = run_des({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup, "--max-states", "3"});
  CHECK(run.code == 3);
  CHECK_THAT(run.err, Catch::StartsWith("des: stopped: "));
  CHECK(run_des({"check", "control-equivalent", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup,
                 "--reduced", sup, "--max-states", "3"}).code == 3);
  // A failing reduce writes no output file.
  CHECK(run_des({"reduce", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup, "--max-states", "3",
                 "-o", dir / "out.json"}).code == 3);
  CHECK_FALSE(fs::exists(dir / "out.json"));
}

TEST_CASE("a supervisor with a specification's own event: reduce, condat, codegen, control-equivalent") {
  // As in libFAUDES's elevator tutorial, the specification has an event the plant lacks
  // (here the controllable `start`, which must come before the machine's first a1);
  // synthesis keeps it, and every command that takes the supervisor takes it too.
  ScratchDir dir("reduce_own_events");
  const std::string spec = dir / "spec.json";
  write_text(spec, R"({"name": "E", "events": [{"name": "start", "controllable": true},
    {"name": "a1", "controllable": true}, "b1"], "states": ["wait", "go"], "initial": "wait",
    "marked": ["wait", "go"], "transitions": [["wait", "start", "go"], ["go", "a1", "go"],
    ["go", "b1", "go"]]})");
  const std::string sup = dir / "sup.json", reduced = dir / "reduced.json";
  run_ok({"synth", "--plant", kMachine1, "--spec", spec, "-o", sup});
  CHECK(read_text(sup).find("\"start\"") != std::string::npos);  // the supervisor has it
  const Run stats = run_ok({"reduce", "--plant", kMachine1, "--supervisor", sup, "-o", reduced, "--stats"});
  CHECK(stdout_json(stats)["states"].get<int>() <= stdout_json(stats)["supervisor_states"].get<int>());
  CHECK(control_equivalent(sup, reduced).code == 0);
  const json data = stdout_json(run_ok({"condat", "--plant", kMachine1, "--supervisor", sup}));
  // Before `start` the supervisor disables a1: condat says so.
  CHECK(data["disabled"].dump().find("a1") != std::string::npos);
  run_ok({"condat", "--plant", kMachine1, "--supervisor", sup, "--observer"});
  run_ok({"codegen", reduced, "--lang", "c", "-o", dir / "code"});
  // A reduction that forgets `start` is not control-equivalent.
  write_text(dir / "free.json", R"({"name": "F", "events": [{"name": "a1", "controllable": true}, "b1"],
    "states": ["s"], "initial": "s", "marked": ["s"], "transitions": [["s", "a1", "s"], ["s", "b1", "s"]]})");
  CHECK(control_equivalent(sup, dir / "free.json").code == 1);
}
