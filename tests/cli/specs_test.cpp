#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

json synth_stats(const std::vector<std::string>& args) {
  std::vector<std::string> all{"synth", "--stats"};
  all.insert(all.end(), args.begin(), args.end());
  return stdout_json(run_ok(all));
}

std::vector<std::string> with_spec_dir(const std::string& dir, const std::vector<std::string>& names) {
  std::vector<std::string> paths;
  for (const std::string& name : names) paths.push_back(spec_file(dir + "/" + name));
  return paths;
}

// "(idle,working,testing,2,0)" -> {"idle", "working", "testing", "2", "0"}
std::vector<std::string> components(const std::string& state) {
  REQUIRE(state.size() >= 2);
  std::vector<std::string> parts;
  std::string part;
  for (char c : state.substr(1, state.size() - 2)) {
    if (c == ',') {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

// The supervisor is controllable for its plant and nonblocking.
void check_supervisor(const std::string& supervisor, const std::vector<std::string>& plant) {
  std::vector<std::string> args{"check", "controllable", "--supervisor", supervisor};
  for (const std::string& component : plant) args.insert(args.end(), {"--plant", component});
  run_ok(args);
  run_ok({"check", "nonblocking", supervisor});
}

}  // namespace

// Wonham, Supervisory Control of Discrete-Event Systems: two machines with breakdowns
// and a one-slot buffer between them.
TEST_CASE("spec small_factory: 12 states and 25 transitions") {
  ScratchDir dir("small_factory");
  const json s = synth_stats({spec_file("small_factory/problem.json"), "-o", dir / "sup.json"});
  CHECK(s["plant_states"] == 9);
  CHECK(s["states"] == 12);
  CHECK(s["transitions"] == 25);
  check_supervisor(dir / "sup.json", with_spec_dir("small_factory", {"machine1.json", "machine2.json"}));
  CHECK(synth_stats({spec_file("small_factory/problem.json"), "--minimize"})["states"] == 12);
}

// The same with the forbidden plant state "both machines down": the breakdowns are
// uncontrollable, so the machines may never work at the same time, nor one while the
// other is down. What is left is the cycle through one machine at a time:
// 6 states, 8 transitions.
TEST_CASE("spec small_factory/forbid_both_down: 6 states and 8 transitions") {
  ScratchDir dir("forbid");
  const json s = synth_stats({spec_file("small_factory/forbid_both_down.json"), "-o", dir / "sup.json"});
  CHECK(s["states"] == 6);
  CHECK(s["transitions"] == 8);
  const json supervisor = json::parse(read_text(dir / "sup.json"));
  for (const json& state : supervisor["states"]) {
    const std::vector<std::string> c = components(state.get<std::string>());
    INFO(state);
    REQUIRE(c.size() == 3);
    CHECK((c[0] == "idle" || c[1] == "idle"));
  }
  check_supervisor(dir / "sup.json", with_spec_dir("small_factory", {"machine1.json", "machine2.json"}));
}

// Wonham's transfer line: M1 -> B1 (3 slots) -> M2 -> B2 (1 slot) -> TU, rejects back to B1.
TEST_CASE("spec transfer_line: 28 states and 65 transitions; M1 waits while the loop is full") {
  ScratchDir dir("transfer_line");
  const json s = synth_stats({spec_file("transfer_line/problem.json"), "-o", dir / "sup.json"});
  CHECK(s["plant_states"] == 8);
  CHECK(s["states"] == 28);
  CHECK(s["transitions"] == 65);
  const std::vector<std::string> plant = with_spec_dir("transfer_line", {"M1.json", "M2.json", "TU.json"});
  check_supervisor(dir / "sup.json", plant);
  CHECK(synth_stats({spec_file("transfer_line/problem.json"), "--minimize"})["states"] == 28);

  std::vector<std::string> args{"condat", "--supervisor", dir / "sup.json"};
  for (const std::string& component : plant) args.insert(args.end(), {"--plant", component});
  const json disabled = stdout_json(run_ok(args))["disabled"];
  const json supervisor = json::parse(read_text(dir / "sup.json"));
  int m1_held = 0;
  for (const json& state : supervisor["states"]) {
    const std::string name = state.get<std::string>();
    INFO(name);
    const std::vector<std::string> c = components(name);  // M1, M2, TU, B1, B2
    REQUIRE(c.size() == 5);
    const json off = disabled.contains(name) ? disabled[name] : json::array();
    const auto is_off = [&](const char* event) {
      return std::find(off.begin(), off.end(), json(event)) != off.end();
    };
    for (const json& event : off) CHECK((event == "1" || event == "3" || event == "5"));
    // A part that TU rejects goes back into B1, so M1 may start only while the
    // parts downstream of it (in B1, M2, B2 and TU) are at most two.
    const int downstream = std::stoi(c[3]) + (c[1] == "working") + std::stoi(c[4]) + (c[2] == "testing");
    if (c[0] == "idle") {
      CHECK(is_off("1") == (downstream >= 3));
      m1_held += downstream >= 3;
    }
    if (c[1] == "idle") CHECK(is_off("3") == (c[3] == "0" || c[4] == "1"));
    if (c[2] == "idle") CHECK(is_off("5") == (c[4] == "0"));
  }
  CHECK(m1_held == 6);
}
