// des codegen: the generated C, compiled with the system's C compiler and linked with
// codegen_driver.c, must accept and reject exactly what the library's own run of the
// supervisor does on 10^5 random event strings; the generated Structured Text, parsed
// back, must hold the supervisor's transitions, marking and enabled events.

#include "cli/run_des.h"

#include <unistd.h>

#include <map>
#include <random>
#include <cctype>
#include <string_view>
#include <set>
#include <tuple>

#include "abstraction/model/fig3_supervisor.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "des/codegen/codegen_names.h"
#include "des/io/automaton_io.h"
#include "des/io/synthesis_problem.h"
#include "des/random_automata.h"
#include "des/synthesis/supcon.h"

using namespace des::cli_test;
using des::Automaton;
using des::EventId;
using des::StateId;

namespace {

constexpr std::size_t kStrings = 100000;

// Event strings over `a`, one a line, and the decisions the library's run makes on them
// in the driver's output format. Most events are drawn from the current state's
// enabled ones, so that strings go deep; the rest are any event, or the id one past the
// last event, which no supervisor accepts.
struct Replay {
  std::string input, expected;
};

Replay random_replay(const Automaton& a, std::mt19937_64& rng) {
  const auto num_events = static_cast<EventId>(a.alphabet().size());
  Replay replay;
  for (std::size_t i = 0; i < kStrings; ++i) {
    StateId state = a.initial_state();
    const auto length = des::test::random_below(rng, 25);
    for (std::uint64_t j = 0; j < length; ++j) {
      const des::TransitionRange row =
          state == des::kNoState ? des::TransitionRange{nullptr, nullptr} : a.transitions_from(state);
      const EventId event =
          !row.empty() && des::test::random_chance(rng, 0.75)
              ? row.first[des::test::random_below(rng, row.size())].event
              : static_cast<EventId>(des::test::random_below(rng, num_events + 1));
      replay.input += std::to_string(event) + ' ';
      const StateId next =
          state == des::kNoState || event >= num_events ? des::kNoState : a.successor(state, event);
      replay.expected += next == des::kNoState ? '0' : '1';
      if (next != des::kNoState) state = next;
    }
    replay.input += '\n';
    replay.expected += state != des::kNoState && a.is_marked(state) ? "m\n" : "-\n";
  }
  return replay;
}

// The first line where two outputs differ, for a readable failure.
std::string first_difference(const std::string& got, const std::string& expected) {
  std::istringstream g(got), e(expected);
  std::string gl, el;
  for (std::size_t line = 1;; ++line) {
    const bool more_g = static_cast<bool>(std::getline(g, gl));
    const bool more_e = static_cast<bool>(std::getline(e, el));
    if (!more_g && !more_e) return {};
    if (gl != el || more_g != more_e)
      return "line " + std::to_string(line) + ": generated " + gl + ", library " + el;
  }
}

// `des codegen FILE --lang c -o DIR --name PREFIX`, compiled with the driver into DIR/driver.
std::string compile_c(const ScratchDir& dir, const std::string& file, const std::string& prefix) {
  const std::string out = dir / "out";
  fs::remove_all(out);
  run_ok({"codegen", file, "--lang", "c", "-o", out, "--name", prefix});
  const std::string compiler = DES_C_COMPILER;
  INFO("the C compiler CMake found: '" << compiler << "'");
  REQUIRE(::access(compiler.c_str(), X_OK) == 0);
  const std::string driver = out + "/driver";
  // Undefined behaviour, an index past a table among it, traps: no runtime library needed.
  const Run built = run_program(
      compiler.c_str(),
      {"cc", "-std=c99", "-O1", "-Wall", "-Wextra", "-Wpedantic", "-Werror",
       "-fsanitize=undefined", "-fsanitize-undefined-trap-on-error", "-I", out,
       "-DSUPERVISOR=" + prefix, "-DSUPERVISOR_HEADER=\"" + prefix + ".h\"",
       DES_SOURCE_DIR "/tests/cli/codegen_driver.c", out + "/" + prefix + ".c", "-o", driver});
  INFO(describe(built));
  REQUIRE(built.code == 0);
  return driver;
}

// The generated C and the library agree on 10^5 random strings over `a`.
void check_c(const Automaton& a, const std::string& tag, std::uint64_t seed) {
  INFO(tag << ": " << a.num_states() << " states, " << a.num_transitions() << " transitions");
  ScratchDir dir("codegen_" + tag);
  const std::string file = dir / "supervisor.json";
  des::write_automaton_file(file, a);
  const std::string driver = compile_c(dir, file, "sup");
  std::mt19937_64 rng(seed);
  const Replay replay = random_replay(a, rng);
  const std::string strings = dir.put("strings.txt", replay.input);
  const Run run = run_program(driver.c_str(), {"driver", strings});
  REQUIRE(run.code == 0);
  CHECK(first_difference(run.out, replay.expected).empty());
  CHECK(run.out == replay.expected);
}

std::vector<std::pair<std::string, Automaton>> specs_supervisors() {
  std::vector<std::pair<std::string, Automaton>> supervisors;
  for (const auto& entry : fs::directory_iterator(DES_SOURCE_DIR "/specs/des")) {
    const fs::path problem_file = entry.path() / "problem.json";
    if (!fs::exists(problem_file)) continue;
    const des::SynthesisProblem problem = des::read_synthesis_problem_file(problem_file.string());
    des::SupconOptions options;
    options.forbidden = problem.forbidden;
    options.prefix_closed = problem.closed;
    const auto refs = [](const std::vector<Automaton>& automata) {
      std::vector<const Automaton*> out;
      for (const Automaton& a : automata) out.push_back(&a);
      return out;
    };
    Automaton supervisor = des::supcon(refs(problem.plants), refs(problem.specs), options).supervisor;
    supervisors.emplace_back(entry.path().filename().string(), std::move(supervisor));
  }
  std::sort(supervisors.begin(), supervisors.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  return supervisors;
}

Automaton fig3() {
  const abstraction::FormationModel model(
      abstraction::read_scenario_file(DES_SOURCE_DIR "/specs/uav/paper_flight_test.json"));
  return abstraction::fig3_supervisor(model.abstraction());
}

// --- Structured Text, parsed back ---------------------------------------------------

struct ParsedSt {
  std::vector<std::string> events, event_comments, states, state_comments;
  std::string initial, reset_to, block;
  std::vector<std::string> branches;  // the event of each branch of CASE event, in order
  std::set<std::tuple<std::string, std::string, std::string>> transitions;  // event, from, to
  std::map<std::string, std::set<std::string>> enabled;  // state -> enabled_ outputs set
  std::set<std::string> marked;
};

// A line read left to right; std::regex is avoided, as it trips GCC 12's warnings under
// the sanitizers.
struct Cursor {
  std::string_view rest;
  bool take(std::string_view literal) {
    if (rest.substr(0, literal.size()) != literal) return false;
    rest.remove_prefix(literal.size());
    return true;
  }
  // An identifier ([A-Za-z0-9_]+), or empty.
  std::string word() {
    std::size_t n = 0;
    while (n < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[n])) || rest[n] == '_')) ++n;
    std::string w(rest.substr(0, n));
    rest.remove_prefix(n);
    return w;
  }
  bool done() const { return rest.empty(); }
};

ParsedSt parse_st(const std::string& text) {
  ParsedSt st;
  enum { other, event_type, state_type, event_case, state_case } section = other;
  std::string current_event;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find("_event : (") != std::string::npos) { section = event_type; continue; }
    if (line.find("_state : (") != std::string::npos) { section = state_type; continue; }
    if (line == "  CASE event OF") { section = event_case; continue; }
    if (line == "CASE state OF") { section = state_case; continue; }
    if (line == "  );" || line == "  END_CASE;" || line == "END_CASE;") { section = other; continue; }
    Cursor c{line};
    std::string a, b;
    if (c.take("FUNCTION_BLOCK ") && !(a = c.word()).empty() && c.done()) {
      st.block = a;
    } else if (Cursor d{line}; d.take("  state : ") && !d.word().empty() && d.take(" := ") &&
                               !(a = d.word()).empty() && d.take(";") && d.done()) {
      st.initial = a;
    } else if (Cursor d{line}; section == other && d.take("  state := ") &&
                               !(a = d.word()).empty() && d.take(";") && d.done()) {
      st.reset_to = a;
    } else if (Cursor d{line}; (section == event_type || section == state_type) &&
                               d.take("    ") && !(a = d.word()).empty()) {
      d.take(",");
      if (!d.take(" (* ") || d.rest.size() < 3 || d.rest.substr(d.rest.size() - 3) != " *)") continue;
      (section == event_type ? st.events : st.states).push_back(a);
      (section == event_type ? st.event_comments : st.state_comments)
          .push_back(std::string(d.rest.substr(0, d.rest.size() - 3)));
    } else if (Cursor d{line}; section == event_case && d.take("        ") &&
                               !(a = d.word()).empty() && d.take(": state := ") &&
                               !(b = d.word()).empty() && d.take("; accepted := TRUE;") && d.done()) {
      st.transitions.insert({current_event, a, b});
    } else if (Cursor d{line}; section == event_case && d.take("    ") &&
                               !(a = d.word()).empty() && d.take(": (* ")) {
      st.branches.push_back(current_event = a);
    } else if (Cursor d{line}; section == state_case && d.take("  ") && !(a = d.word()).empty() &&
                               d.take(":")) {
      while (d.take(" ")) {
        b = d.word();
        if (b.empty() || !d.take(" := TRUE;")) break;
        if (b == "marked") st.marked.insert(a);
        else st.enabled[a].insert(b);
      }
    }
  }
  return st;
}

// What differs between the parsed ST and `a`; empty when it matches.
std::string st_mismatch(const Automaton& a, const std::string& prefix, const std::string& text) {
  const ParsedSt st = parse_st(text);
  const auto num_events = a.alphabet().size();
  if (st.block != prefix) return "function block '" + st.block + "'";
  if (st.events.size() != num_events + 1 || st.events[0] != prefix + "_NO_EVENT")
    return "event enumeration of " + std::to_string(st.events.size()) + " values";
  if (st.states.size() != a.num_states() + 1 || st.states.back() != prefix + "_NO_STATE")
    return "state enumeration of " + std::to_string(st.states.size()) + " values";
  for (EventId e = 0; e < num_events; ++e)
    if (st.event_comments[e + 1] != des::quoted_for_comment(a.alphabet()[e].name))
      return "event " + std::to_string(e) + " commented " + st.event_comments[e + 1];
  for (StateId s = 0; s < a.num_states(); ++s)
    if (st.state_comments[s] != des::quoted_for_comment(a.state_label(s)))
      return "state " + std::to_string(s) + " commented " + st.state_comments[s];
  const std::vector<std::string> events(st.events.begin() + 1, st.events.end());
  if (st.branches != events) return "the branches of CASE event are not one per event";
  const std::string initial = st.states[a.initial_state() == des::kNoState ? a.num_states()
                                                                           : a.initial_state()];
  if (st.initial != initial || st.reset_to != initial) return "initial state " + st.initial;
  std::set<std::tuple<std::string, std::string, std::string>> transitions;
  std::map<std::string, std::set<std::string>> enabled;
  std::set<std::string> marked;
  for (StateId s = 0; s < a.num_states(); ++s) {
    if (a.is_marked(s)) marked.insert(st.states[s]);
    for (const des::Transition& t : a.transitions_from(s)) {
      transitions.insert({events[t.event], st.states[s], st.states[t.target]});
      enabled[st.states[s]].insert("enabled_" + events[t.event].substr(prefix.size() + 7));
    }
  }
  if (st.transitions != transitions)
    return std::to_string(st.transitions.size()) + " transitions, expected " +
           std::to_string(transitions.size());
  if (st.enabled != enabled) return "the enabled outputs differ";
  if (st.marked != marked) return "the marked states differ";
  return {};
}

// The one file of `des codegen FILE --lang st --name NAME`.
std::string generate_st(const ScratchDir& dir, const std::string& file, const std::string& name) {
  const std::string out = dir / "st";
  fs::remove_all(out);
  run_ok({"codegen", file, "--lang", "st", "-o", out, "--name", name});
  const std::vector<std::string> entries = directory_entries(out);
  REQUIRE(entries.size() == 1);
  return read_text(out + "/" + entries.front());
}

void check_st(const Automaton& a, const std::string& tag) {
  INFO(tag);
  ScratchDir dir("codegen_st_" + tag);
  const std::string file = dir / "supervisor.json";
  des::write_automaton_file(file, a);
  CHECK(st_mismatch(a, "sup", generate_st(dir, file, "sup")) == "");
}

const std::string kNondeterministic = R"({"name": "N", "events": ["a"], "states": ["p", "q"],
 "initial": "p", "marked": ["p"], "transitions": [["p", "a", "p"], ["p", "a", "q"]]})";

// Names that are no identifiers, collide once mangled, or are reserved words.
const std::string kBadNames = R"({"name": "odd", "events": ["a-b", "a.b", "A_B", "case",
 "1x", "caf\u00e9", "*/", "(*", "a_b_2", "END_CASE", "x"],
 "states": ["int", "END_CASE", "x y", "x_y", "??/", "0"], "initial": "int", "marked": ["x y"],
 "transitions": [["int", "a-b", "END_CASE"], ["END_CASE", "a.b", "x y"], ["x y", "A_B", "x_y"],
   ["x_y", "case", "??/"], ["??/", "1x", "0"], ["0", "caf\u00e9", "int"], ["int", "*/", "int"],
   ["int", "(*", "x y"], ["x y", "a_b_2", "int"], ["0", "END_CASE", "0"], ["0", "x", "int"]]})";

}  // namespace

TEST_CASE("codegen c: the supervisors of specs/des accept and reject as the library does") {
  const auto supervisors = specs_supervisors();
  REQUIRE(supervisors.size() >= 2);
  std::uint64_t seed = 1;
  for (const auto& [name, supervisor] : supervisors) {
    REQUIRE(supervisor.num_states() > 0);
    check_c(supervisor, name, seed++);
  }
}

TEST_CASE("codegen c: random automata accept and reject as the library does") {
  std::mt19937_64 rng(20261216);
  struct Shape {
    StateId states;
    EventId events;
    double density;
    bool named;
  };
  // Up to 300 states and events, so that 16-bit tables are generated too.
  const Shape shapes[] = {{1, 1, 1.0, false}, {5, 3, 0.5, true},   {40, 6, 0.4, false},
                          {300, 4, 0.6, true}, {20, 300, 0.3, false}, {400, 270, 0.05, true}};
  int k = 0;
  for (const Shape& shape : shapes) {
    des::test::RandomAutomatonOptions options;
    options.states = shape.states;
    options.events = shape.events;
    options.density = shape.density;
    options.named_states = shape.named;
    check_c(des::test::random_automaton(rng, options), "random" + std::to_string(k), 100 + k);
    ++k;
  }
}

TEST_CASE("codegen c: the paper's Fig. 3 supervisor accepts and rejects as the library does") {
  const Automaton supervisor = fig3();
  REQUIRE(supervisor.num_states() > 0);
  check_c(supervisor, "fig3", 3);
}

TEST_CASE("codegen c: supervisors without states, initial state or events") {
  des::AutomatonBuilder builder("none");
  builder.add_event(des::Event{"a"});
  builder.add_state("lonely");
  check_c(std::move(builder).build(), "no_initial", 4);
  des::AutomatonBuilder empty("empty");
  empty.add_event(des::Event{"a"});
  check_c(std::move(empty).build(), "empty", 5);
  des::AutomatonBuilder silent("silent");
  silent.add_initial(silent.add_state("alone"));
  silent.set_marked(0);
  check_c(std::move(silent).build(), "no_events", 6);
}

TEST_CASE("codegen st: every event has its branch and the tables are the supervisor's") {
  for (const auto& [name, supervisor] : specs_supervisors()) check_st(supervisor, name);
  check_st(fig3(), "fig3");
  std::mt19937_64 rng(7);
  for (int k = 0; k < 5; ++k) {
    des::test::RandomAutomatonOptions options;
    options.states = static_cast<StateId>(1 + 10 * k);
    options.events = static_cast<EventId>(1 + k);
    options.named_states = k % 2 == 1;
    check_st(des::test::random_automaton(rng, options), "random" + std::to_string(k));
  }
  des::AutomatonBuilder empty("empty");
  empty.add_event(des::Event{"never"});
  check_st(std::move(empty).build(), "empty");
  des::AutomatonBuilder silent("silent");
  silent.add_initial(silent.add_state("alone"));
  check_st(std::move(silent).build(), "no_events");
}

TEST_CASE("codegen st: the parse-back check finds a missing or wrong transition") {
  ScratchDir dir("codegen_st_tamper");
  const Automaton supervisor = specs_supervisors().front().second;
  const std::string file = dir / "supervisor.json";
  des::write_automaton_file(file, supervisor);
  const std::string text = generate_st(dir, file, "sup");
  REQUIRE(st_mismatch(supervisor, "sup", text).empty());
  const std::size_t at = text.find("accepted := TRUE;\n");
  REQUIRE(at != std::string::npos);
  const std::size_t line = text.rfind('\n', at) + 1, end = at + 18;
  CHECK_FALSE(st_mismatch(supervisor, "sup", text.substr(0, line) + text.substr(end)).empty());
  std::string retargeted = text;
  const std::size_t target = retargeted.find("state := ", line) + 9;
  retargeted.replace(target, retargeted.find(';', target) - target, "sup_NO_STATE");
  CHECK_FALSE(st_mismatch(supervisor, "sup", retargeted).empty());
  std::string unmarked = text;
  const std::size_t mark = unmarked.find(" marked := TRUE;", unmarked.find("\nCASE state OF"));
  REQUIRE(mark != std::string::npos);
  unmarked.erase(mark, 16);
  CHECK_FALSE(st_mismatch(supervisor, "sup", unmarked).empty());
}

TEST_CASE("codegen: the same input gives the same files, and a regeneration replaces them") {
  ScratchDir dir("codegen_again");
  const std::string out = dir / "out";
  run_ok({"codegen", kMachine1, "--lang", "c", "-o", out});
  CHECK(directory_entries(out) == std::vector<std::string>{"machine1.c", "machine1.h"});
  const std::string header = read_text(out + "/machine1.h");
  const Run again = run_ok({"codegen", kMachine1, "--lang", "c", "-o", out});
  CHECK(again.out == out + "/machine1.h\n" + out + "/machine1.c\n");
  CHECK(read_text(out + "/machine1.h") == header);
  CHECK(directory_entries(out) == std::vector<std::string>{"machine1.c", "machine1.h"});
  CHECK(dir.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("codegen: a nondeterministic supervisor is refused and nothing is written") {
  ScratchDir dir("codegen_nondeterministic");
  const std::string file = dir.put("n.json", kNondeterministic);
  for (const std::string lang : {"c", "st"}) {
    const Run run = run_des({"codegen", file, "--lang", lang, "-o", dir / "out"});
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::StartsWith("des: error: des codegen needs a deterministic automaton; 'N'"));
    CHECK(dir.entries() == std::vector<std::string>{"n.json"});
  }
}

TEST_CASE("codegen: names that are no identifiers are mangled uniquely, and the code compiles") {
  ScratchDir dir("codegen_names");
  const std::string file = dir.put("3-way case.json", kBadNames);
  run_ok({"codegen", file, "--lang", "c", "-o", dir / "c"});
  const std::string header = read_text(dir / "c/sup_3_way_case.h");
  for (const char* expected :
       {"sup_3_way_case_EVENT_a_b_3 = 0, /* \"a-b\" */", "sup_3_way_case_EVENT_a_b_4 = 1,",
        "sup_3_way_case_EVENT_A_B = 2,", "sup_3_way_case_EVENT_case = 3,",
        "sup_3_way_case_EVENT_1x = 4,", "sup_3_way_case_EVENT_caf = 5, /* \"caf\\xC3\\xA9\" */",
        "sup_3_way_case_EVENT_x_2 = 6, /* \"\\x2A/\" */", "sup_3_way_case_EVENT_x_3 = 7,",
        "sup_3_way_case_EVENT_a_b_2 = 8,", "sup_3_way_case_EVENT_END_CASE = 9,",
        "sup_3_way_case_EVENT_x = 10,", "sup_3_way_case_STATE_int = 0,",
        "sup_3_way_case_STATE_x_y_2 = 2,", "sup_3_way_case_STATE_x_y = 3,",
        "sup_3_way_case_STATE_x = 4, /* \"\\x3F\\x3F/\" */", "sup_3_way_case_STATE_0 = 5,"}) {
    INFO(expected);
    CHECK(header.find(expected) != std::string::npos);
  }
  // The mangled C compiles warning-free and runs as the library does.
  const Automaton odd = des::read_automaton_file(file);
  check_c(odd, "odd_names", 6);
  // ST: the block's name is no keyword, and the tables still match.
  const std::string st = generate_st(dir, file, "case");
  CHECK(st.find("FUNCTION_BLOCK sup_case\n") != std::string::npos);
  CHECK(st_mismatch(odd, "sup_case", st) == "");
  // Standard input takes its default prefix from the automaton's name.
  const Run piped = run_shell("$DES codegen - --lang st -o " + shell_quote(dir / "piped") + " < " +
                              shell_quote(file));
  INFO(describe(piped));
  CHECK(piped.code == 0);
  CHECK(fs::exists(dir / "piped/odd.st"));
}

TEST_CASE("codegen: an output directory with other files is refused and left as it was") {
  ScratchDir dir("codegen_existing");
  dir.put("notes/readme.txt", "mine\n");
  const Run run = run_des({"codegen", kMachine1, "--lang", "c", "-o", dir / "notes"});
  require_input_error(run, dir / "notes", "", "holds 'readme.txt'");
  CHECK(directory_entries(dir / "notes") == std::vector<std::string>{"readme.txt"});
  // A file of the generated name that des did not write is not replaced either.
  dir.put("own/machine1.h", "/* my header */\n");
  require_input_error(run_des({"codegen", kMachine1, "--lang", "c", "-o", dir / "own"}),
                      dir / "own", "", "holds 'machine1.h'");
  CHECK(read_text(dir / "own/machine1.h") == "/* my header */\n");
  // Nor are C files, when Structured Text is asked for.
  run_ok({"codegen", kMachine1, "--lang", "c", "-o", dir / "gen"});
  require_input_error(run_des({"codegen", kMachine1, "--lang", "st", "-o", dir / "gen"}),
                      dir / "gen", "", "holds 'machine1.");
  const std::string plain = dir.put("plain", "x\n");
  require_input_error(run_des({"codegen", kMachine1, "--lang", "c", "-o", plain}), plain, "",
                      "not a directory");
  CHECK(dir.entries() == std::vector<std::string>{"gen", "notes", "own", "plain"});
  // An empty directory is fine.
  fs::create_directories(dir / "empty");
  run_ok({"codegen", kMachine1, "--lang", "st", "-o", dir / "empty"});
  CHECK(directory_entries(dir / "empty") == std::vector<std::string>{"machine1.st"});
}
