#include "cli/run_des.h"

using namespace des::cli_test;

namespace {

const std::string kNamed = R"({"name": "M", "events": [{"name": "go", "controllable": true}, "done"],
 "states": ["idle", "busy"], "initial": "idle", "marked": ["idle"],
 "transitions": [["idle", "go", "busy"], ["busy", "done", "idle"]]})";
const std::string kCompact = R"({"name": "C", "events": ["go", "done"], "states": 2, "initial": 0,
 "marked": [0], "transitions": [[0, 0, 1], [1, "done", 0]]})";
const std::string kGen = R"(<Generator name="M">
% a comment
<Alphabet> go +C+ done </Alphabet>
<States> idle busy </States>
<TransRel>
idle go busy
busy done idle
</TransRel>
<InitStates> idle </InitStates>
<MarkedStates> idle </MarkedStates>
</Generator>)";
const std::string kXmlGen = R"(<Generator name="X">
<Alphabet> <Event name="go"> <Controllable/> </Event> <Event name="done"/> </Alphabet>
<StateSet> <State id="1"> <Initial/> <Marked/> </State> <State id="2"/> </StateSet>
<TransitionRelation> <Transition x1="1" event="go" x2="2"/> <Transition x1="2" event="done" x2="1"/>
</TransitionRelation>
</Generator>)";

const std::string kJsonSyntax = R"(des: error: [^\n]*: line \d+, column \d+: syntax error[^\n]*\n)";
const std::string kGenLine = R"(des: error: [^\n]*: line \d+: [^\n]+\n)";

// Proper prefixes of `text` (the empty one, one byte short, and about twenty cuts in
// between; the parsers' own tests try every byte), saved as `name` and given to
// `des ARGS... FILE`, must be refused with exit 2 and one message of the form `pattern`.
void check_prefixes(const ScratchDir& dir, const std::string& name, const std::string& text,
                    const std::vector<std::string>& args, const std::string& pattern) {
  const std::string file = dir / name;
  write_text(file, text);
  std::vector<std::string> command(args);
  command.push_back(file);
  run_ok(command);
  std::vector<std::size_t> lengths{0, text.size() - 1};
  for (std::size_t k = 1; k < 20; ++k) lengths.push_back(text.size() * k / 20);
  for (std::size_t length : lengths) {
    write_text(file, text.substr(0, length));
    const Run run = run_des(command);
    INFO("prefix of " << length << " bytes: " << text.substr(0, length) << '\n' << describe(run));
    REQUIRE(run.code == 2);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::StartsWith("des: error: " + file + ": "));
    CHECK_THAT(run.err, Catch::Matches(pattern));
  }
}

struct Case {
  std::string text, place, reason;
};

// Each case, saved as `name`, read by `des ARGS... FILE`, gives FILE: place: reason.
void check_cases(const ScratchDir& dir, const std::string& name, const std::vector<std::string>& args,
                 const std::vector<Case>& cases) {
  const std::string file = dir / name;
  std::vector<std::string> command(args);
  command.push_back(file);
  for (const Case& c : cases) {
    INFO(c.text);
    write_text(file, c.text);
    require_input_error(run_des(command), file, c.place, c.reason);
  }
}

}  // namespace

TEST_CASE("truncated files are refused with the line where they end") {
  ScratchDir dir("truncated");
  check_prefixes(dir, "m.json", kNamed, {"info"}, kJsonSyntax);
  check_prefixes(dir, "c.json", kCompact, {"info"}, kJsonSyntax);
  check_prefixes(dir, "m.gen", kGen, {"info"}, kGenLine);
  check_prefixes(dir, "x.gen", kXmlGen, {"info"}, kGenLine);
  dir.put("m1.json", kNamed);
  dir.put("spec.gen", kGen);
  check_prefixes(dir, "p.json",
                     R"({"plant": ["m1.json", {"events": ["x"], "states": 1, "initial": 0, "transitions": []}],
 "spec": ["spec.gen"], "controllable": ["go"], "options": {"closed": true}})",
                     {"synth"}, kJsonSyntax);
}

TEST_CASE("automaton JSON errors through the command name file, pointer and reason") {
  ScratchDir dir("json");
  check_cases(dir, "m.json", {"info"},
              {{R"({"events": "go", "states": [], "transitions": []})", "/events", "expected an array"},
               {R"({"events": [{"name": "go", "controlable": true}], "states": [], "transitions": []})",
                "/events/0/controlable", "unknown key"},
               {R"({"events": ["go"], "states": ["p"], "transitions": [], "colour": "red"})", "/colour",
                "unknown key"},
               {R"({"events": [{"name": "go", "observable": "no"}], "states": [], "transitions": []})",
                "/events/0/observable", "expected a boolean"},
               {R"({"events": [], "states": ["p", "q", "p"], "transitions": []})", "/states/2",
                "duplicate state \"p\""},
               {R"({"events": ["go"], "states": ["p"], "transitions": [["p", "go", "q"]]})",
                "/transitions/0/2", "undeclared state \"q\""},
               {R"({"events": ["go"], "states": ["p"], "transitions": [["p", "stop", "p"]]})",
                "/transitions/0/1", "undeclared event \"stop\""},
               {R"({"events": ["go"], "states": ["p"], "initial": "q", "transitions": []})", "/initial",
                "undeclared state \"q\""},
               {R"({"events": [], "states": ["p"], "initial": 0, "transitions": []})", "/initial",
                "expected a string"},
               {R"({"events": [], "states": ["p"], "name": "a", "name": "b", "transitions": []})", "/name",
                "duplicate key"},
               {R"({"events": [], "states": ["p"]})", "", "missing required key \"transitions\""}});
}

TEST_CASE("compact JSON errors through the command") {
  ScratchDir dir("compact");
  check_cases(dir, "c.json", {"info"},
              {{R"({"events": ["go"], "states": 2, "transitions": [[0, 1, 1]]})", "/transitions/0/1",
                "event index 1 out of range"},
               {R"({"events": ["go"], "states": 2, "transitions": [[0, 0, 2]]})", "/transitions/0/2",
                "undeclared state 2"},
               {R"({"events": [], "states": 2, "marked": [1.5], "transitions": []})", "/marked/0",
                "expected a non-negative integer"},
               {R"({"events": [], "states": true, "transitions": []})", "/states", "expected"},
               {R"({"events": ["go"], "states": 2, "transitions": [[0, "go", "idle"]]})",
                "/transitions/0/2", "expected a non-negative integer"},
               {R"({"events": ["go"], "states": ["p", "q"], "transitions": [[0, "go", 1]]})",
                "/transitions/0/0", "expected a string"}});
}

TEST_CASE("synthesis problem errors name the problem file and the pointer") {
  ScratchDir dir("problem");
  dir.put("m1.json", kNamed);
  dir.put("m.gen", kGen);
  check_cases(dir, "p.json", {"synth"},
              {{R"({"plant": ["m1.json"], "spec": "m.gen"})", "/spec", "expected an array"},
               {R"({"plant": ["m1.json"], "controllable": "go"})", "/controllable", "expected an array"},
               {R"({"plant": ["m1.json"], "controllable": ["go", "stop"]})", "/controllable/1",
                "is in no plant or spec alphabet"},
               {R"({"plant": ["m1.json"], "options": {"max_states": "5"}})", "/options/max_states",
                "expected a non-negative integer"},
               {R"({"plant": ["m1.json"], "optinos": {}})", "/optinos", "unknown key"},
               {R"({"plant": ["m1.json", "m.dot"]})", "/plant/1", "expected a .json, .gen, .ads or .fsm file"},
               {R"({"plant": ["m1.json", {"events": ["x", "x"], "states": [], "transitions": []}]})",
                "/plant/1/events/1", "duplicate event \"x\""},
               {R"({"plant": ["m1.json"], "forbidden": [{"M": "asleep"}]})", "/forbidden/0/M",
                "has no state \"asleep\""},
               {R"({"plant": ["m1.json"], "forbidden": [{"N": "idle"}]})", "/forbidden/0/N",
                "no plant component is named \"N\""},
               {R"({"spec": ["m.gen"]})", "", "missing required key \"plant\""}});
  // An error inside a component file names that file and the place in it.
  const std::string bad = dir.put("bad.gen", "<Generator>\n<States> a b </States>\n<TransRel>\na x c\n</TransRel>\n</Generator>\n");
  const std::string problem = dir.put("q.json", R"({"plant": ["m1.json"], "spec": ["bad.gen"]})");
  require_input_error(run_des({"synth", problem}), bad, "line 4", "unknown state 'c'");
  const std::string absent = dir.put("r.json", R"({"plant": ["absent.json"]})");
  require_input_error(run_des({"synth", absent}), dir / "absent.json", "", "cannot open");
}

TEST_CASE("every JSON input refuses duplicate keys and numbers beyond a double") {
  ScratchDir dir("duplicates");
  dir.put("m1.json", kNamed);
  const std::string huge(400, '9');
  check_cases(dir, "m.json", {"info"},
              {{R"({"events": [{"name": "go", "name": "stop"}], "states": [], "transitions": []})",
                "/events/0/name", "duplicate key"},
               {R"({"events": [], "states": )" + huge + R"(, "transitions": []})", "/states",
                "number too large"}});
  check_cases(dir, "p.json", {"synth"},
              {{R"({"plant": ["m1.json"], "options": {"closed": true, "closed": false}})",
                "/options/closed", "duplicate key"},
               {R"({"plant": ["m1.json"], "forbidden": [{"M": "idle", "M": "busy"}]})", "/forbidden/0/M",
                "duplicate key"},
               {R"({"plant": ["m1.json"], "options": {"max_states": )" + huge + "}}", "/options/max_states",
                "number too large"}});
  const std::string rest = R"("nr": 10, "ntheta": 20, "vertex_speed": 1.5, "safety_radius_m": 3,
    "duration_s": 60, "follower_start": [-17.8, 11.4], "leader": [-5, -15],
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [1.0, 0.5]}})";
  check_cases(dir, "s.json", {"abstract", "-o", dir / "plant.json"},
              {{R"({"Rm": -7, "Rm": 50, )" + rest, "/Rm", "duplicate key"},
               {R"({"Rm": )" + huge + ", " + rest, "/Rm", "number too large"},
               {R"({"Rm": 50, )" + rest.substr(0, rest.size() - 1) + R"(, "leader_path": {}})",
                "/leader_path", "duplicate key"}});
  CHECK_FALSE(std::filesystem::exists(dir / "plant.json"));
}

TEST_CASE("a forbidden pattern's component may not share its name with a --plant component") {
  ScratchDir dir("forbidden");
  dir.put("m1.json", kNamed);
  const std::string other = dir.put("other/m1.json", kNamed);
  const std::string problem = dir.put("p.json", R"({"plant": ["m1.json"], "forbidden": [{"M": "busy"}]})");
  run_ok({"synth", problem});
  require_input_error(run_des({"synth", problem, "--plant", other}), problem, "/forbidden/0",
                      "two plant components are named 'M'");
}

TEST_CASE(".gen errors through the command name file, line and reason") {
  ScratchDir dir("gen");
  check_cases(
      dir, "g.gen", {"info"},
      {{"<Generator>\n<Alphabet> go </Alphabet>\n<TransRel>\n1 go 2\n2 stop 1\n</TransRel>\n</Generator>",
        "line 5", "event 'stop' is not in the alphabet"},
       {"<Generator>\n<States> p q </States>\n<TransRel> p go q </TransRel>\n<MarkedStates>\nr\n</MarkedStates>\n</Generator>",
        "line 5", "unknown state 'r'"},
       {"<Generator>\n<States> p q\np </States>\n<TransRel> </TransRel>\n</Generator>", "line 3",
        "state 'p' declared twice"},
       {"<Generator>\n<TransRel>\n1 go\n</TransRel>\n</Generator>", "line 3", "incomplete transition"},
       {"<Generator>\n<Alphabet>\n<Event name=\"go\"/>\n</Alphabet>\n<StateSet> <State id=\"1\"/> </StateSet>\n"
        "<TransitionRelation>\n<Transition x1=\"1\" event=\"stop\" x2=\"1\"/>\n</TransitionRelation>\n</Generator>",
        "line 7", "event 'stop' is not in the alphabet"},
       {"<cGenerator>\n<Generator> <T> 1 go 2 </T> </Generator>\n<Controllable>\nstop\n</Controllable>\n</cGenerator>",
        "line 4", "event 'stop' in <Controllable> is not in the alphabet"},
       {"<Automaton>\n</Automaton>", "line 1", "expected <Generator>"},
       {"", "line 1", "expected <Generator>, found end of file"}});
}

TEST_CASE("inconsistent models are input errors too") {
  ScratchDir dir("model");
  const std::string nondet = dir.put("n.json", R"({"name": "N", "events": ["a"], "states": ["p", "q", "r"],
    "initial": "p", "marked": ["p"], "transitions": [["p", "a", "q"], ["p", "a", "r"]]})");
  const std::string m = dir.put("m.json", kNamed);
  // MACH-like M declares go controllable; this one says it is not.
  const std::string contra = dir.put("c.json", R"({"name": "C", "events": [{"name": "go", "controllable": false}],
    "states": ["s"], "initial": "s", "marked": ["s"], "transitions": [["s", "go", "s"]]})");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"synth", "--plant", nondet},
        {"check", "controllable", "--plant", nondet, "--supervisor", m},
        {"condat", "--plant", m, "--supervisor", nondet},
        {"synth", "--plant", m, "--spec", contra},
        {"compose", m, contra}}) {
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code == 2);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::StartsWith("des: error: "));
  }
}

TEST_CASE("a failing command leaves no output file, and an old one intact") {
  ScratchDir dir("atomic");
  const std::string bad = dir.put("in/bad.json", R"({"events": ["go"], "states": ["p"], "transitions": [["p", "go", "q"]]})");
  const std::string good = dir.put("in/m.json", kNamed);
  // Two plant components that share their events, and a spec that allows none of them:
  // synthesis explores one state, the plant alone (for --stats) has two.
  const std::string p1 = dir.put("in/p1.json", R"({"name": "P1", "events": [{"name": "go", "controllable": true}],
    "states": ["a", "b"], "initial": "a", "marked": ["a"], "transitions": [["a", "go", "b"], ["b", "go", "a"]]})");
  const std::string p2 = dir.put("in/p2.json", R"({"name": "P2", "events": ["go"],
    "states": ["a", "b"], "initial": "a", "marked": ["a"], "transitions": [["a", "go", "b"], ["b", "go", "a"]]})");
  const std::string none = dir.put("in/none.json", R"({"name": "NONE", "events": ["go"],
    "states": ["s"], "initial": "s", "marked": ["s"], "transitions": []})");
  const std::string out = dir / "out";
  std::filesystem::create_directory(out);
  // A bad input: nothing appears in the output directory.
  const std::vector<std::vector<std::string>> failing{
      {"synth", "--plant", bad, "-o", out + "/s.json", "--dot", out + "/s.dot"},
      {"compose", good, bad, "-o", out + "/p.gen"},
      {"minimize", bad, "-o", out + "/m.json"},
      {"project", bad, "--keep", "go", "-o", out + "/p.json"},
      {"convert", bad, out + "/c.gen"},
      {"condat", "--plant", good, "--supervisor", bad, "-o", out + "/c.json"},
      {"synth", "--plant", good, "--max-states", "1", "-o", out + "/s.json"},
      {"synth", "--plant", p1, "--plant", p2, "--spec", none, "--max-states", "1", "--stats", "-o", out + "/s.json",
       "--dot", out + "/s.dot"}};
  for (const std::vector<std::string>& args : failing) {
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code != 0);
    CHECK(std::filesystem::is_empty(out));
  }
  CHECK(run_ok({"synth", "--plant", p1, "--plant", p2, "--spec", none, "--stats"}).out.find("\"plant_states\":2") !=
        std::string::npos);
  // A write that fails part-way, or a bound that is reached, keeps the previous file.
  const std::string old_text = "previous contents\n";
  const std::string not_utf8 = dir.put("in/u.gen", "<Generator>\n<States> \"\xff\" b </States>\n"
                                                   "<TransRel> \"\xff\" go b </TransRel>\n</Generator>\n");
  const std::string empty_name = dir.put("in/e.json", R"({"events": ["go"], "states": ["", "b"],
    "initial": "b", "transitions": [["", "go", "b"]]})");
  const std::vector<std::vector<std::string>> replacing{
      {"convert", not_utf8, out + "/old.json"},
      {"convert", empty_name, out + "/old.gen"},
      {"synth", "--plant", good, "--max-states", "1", "-o", out + "/old.json"},
      {"condat", "--plant", good, "--supervisor", bad, "-o", out + "/old.json"}};
  for (const std::vector<std::string>& args : replacing) {
    write_text(out + "/old.json", old_text);
    write_text(out + "/old.gen", old_text);
    const Run run = run_des(args);
    INFO(describe(run));
    CHECK(run.code != 0);
    CHECK(read_text(out + "/old.json") == old_text);
    CHECK(read_text(out + "/old.gen") == old_text);
    CHECK(directory_entries(out) == std::vector<std::string>{"old.gen", "old.json"});
  }
  // JSON that cannot be written is refused before anything reaches stdout.
  const Run to_stdout = run_des({"convert", not_utf8, "-"});
  CHECK(to_stdout.code == 2);
  CHECK(to_stdout.out.empty());
  CHECK_THAT(to_stdout.err, Catch::Contains("not valid UTF-8"));
}

TEST_CASE("output paths that cannot be written are input errors naming the path") {
  ScratchDir dir("paths");
  const std::string m = dir.put("m.json", kNamed);
  const std::string missing = dir / "no/such/dir/out.json";
  require_input_error(run_des({"convert", m, missing}), missing, "", "cannot");
  std::filesystem::create_directory(dir / "d.json");
  require_input_error(run_des({"compose", m, "-o", dir / "d.json"}), dir / "d.json", "", "cannot");
  CHECK(std::filesystem::is_directory(dir / "d.json"));
  CHECK(std::filesystem::is_empty(dir / "d.json"));
  require_input_error(run_des({"synth", "--plant", m, "--dot", missing}), missing, "", "cannot");
  CHECK(dir.entries() == std::vector<std::string>{"d.json", "m.json"});
  // A full standard output is an error, not a silent loss.
  if (std::filesystem::exists("/dev/full")) {
    const Run run = run_des({"info", m}, "/dev/full");
    CHECK(run.code == 2);
    CHECK(run.err == "des: error: cannot write to standard output\n");
  }
}
