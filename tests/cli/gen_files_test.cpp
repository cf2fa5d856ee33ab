#include <tuple>

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

struct GenFixture {
  const char* name;
  std::string text;
  json expected;  // fields of `des info --json`
};

// One small file per feature of the libFAUDES format that real files use.
const std::vector<GenFixture>& fixtures() {
  static const std::vector<GenFixture> all{
      {"legacy.gen",
       "<cGenerator>\n<Generator>\n\"legacy machine\"\n<Alphabet> start finish </Alphabet>\n"
       "<States> idle busy </States>\n<TransRel>\nidle start busy\nbusy finish idle\n</TransRel>\n"
       "<InitStates> idle </InitStates>\n<MarkedStates> idle </MarkedStates>\n</Generator>\n"
       "<Controllable> start </Controllable>\n</cGenerator>\n",
       {{"name", "legacy machine"}, {"states", 2}, {"transitions", 2}, {"controllable_events", 1},
        {"deterministic", true}}},
      {"indexed.gen",
       "<Generator name=\"indexed\">\n<Alphabet> a +C+ b +c+ hidden +o+ </Alphabet>\n"
       "<States> s0#1 s2#3 s5#7 </States>\n<TransRel>\ns0 a s2\ns2 hidden s5\ns5 b s0\n</TransRel>\n"
       "<InitStates> s0 </InitStates>\n<MarkedStates> s0 s5 </MarkedStates>\n</Generator>\n",
       {{"name", "indexed"}, {"states", 3}, {"transitions", 3}, {"marked", 2}, {"events", 3},
        {"controllable_events", 1}}},
      {"range.gen",
       "<Generator name=\"counter\">\n<Alphabet> up down </Alphabet>\n"
       "<States> <Consecutive> 1 4 </Consecutive> 6 </States>\n<TransRel>\n"
       "1 up 2\n2 up 3\n3 up 4\n4 down 3\n3 down 2\n2 down 1\n4 up 6\n</TransRel>\n"
       "<InitStates> 1 </InitStates>\n<MarkedStates> 1 </MarkedStates>\n</Generator>\n",
       {{"name", "counter"}, {"states", 5}, {"transitions", 7}, {"accessible_states", 5}}},
      {"short.gen",
       "<Generator> \"short\"\n<T>\n1 a 2\n1 a 3\n2 tau 4\n3 b 4\n</T>\n<I> 1 </I>\n<M> 4 </M>\n</Generator>\n",
       {{"name", "short"}, {"states", 4}, {"transitions", 4}, {"events", 3}, {"deterministic", false}}},
      {"crlf.gen",
       "% written on Windows\r\n<Generator name=\"crlf &amp; quotes\">\r\n"
       "<Alphabet> \"go on\" % comment inside\r\n \"stop\" +C+ </Alphabet>\r\n"
       "<States> \"at rest\" moving </States>\r\n<TransRel>\r\n\"at rest\" \"go on\" moving\r\n"
       "moving stop \"at rest\"\r\n</TransRel>\r\n<InitStates> \"at rest\" </InitStates>\r\n"
       "<MarkedStates> \"at rest\" </MarkedStates>\r\n</Generator>\r\n",
       {{"name", "crlf & quotes"}, {"states", 2}, {"transitions", 2}, {"controllable_events", 1}}},
      {"xml.gen",
       "<?xml version=\"1.0\" encoding=\"ISO-8859-1\" standalone=\"no\"?>\n"
       "<!DOCTYPE Generator SYSTEM \"generator.dtd\">\n"
       "<Generator name=\"xml machine\" ftype=\"System\">\n<Alphabet>\n"
       "<Event name=\"start\"> <Controllable/> </Event>\n<Event name=\"finish\"/>\n</Alphabet>\n"
       "<StateSet>\n<State id=\"1\" name=\"idle\"> <Initial/> <Marked/> </State>\n"
       "<State id=\"2\" name=\"busy\"/>\n</StateSet>\n<TransitionRelation>\n"
       "<Transition x1=\"1\" event=\"start\" x2=\"2\"/>\n<Transition x1=\"2\" event=\"finish\" x2=\"1\"/>\n"
       "</TransitionRelation>\n</Generator>\n",
       {{"name", "xml machine"}, {"states", 2}, {"transitions", 2}, {"initial", 1}, {"marked", 1},
        {"controllable_events", 1}}},
      {"system.gen",
       "<Generator name=\"system\" ftype=\"System\">\n<Alphabet> start +C+ finish </Alphabet>\n"
       "<States> idle busy </States>\n<TransRel> idle start busy busy finish idle </TransRel>\n"
       "<InitStates> idle </InitStates>\n<MarkedStates> idle </MarkedStates>\n</Generator>\n",
       {{"name", "system"}, {"states", 2}, {"controllable_events", 1}}},
  };
  return all;
}

// gen -> json -> gen -> json: the two JSON files are identical and every file has the
// languages of the original.
void check_round_trip(const ScratchDir& dir, const std::string& gen) {
  const std::string stem = (dir.path / std::filesystem::path(gen).stem()).string();
  run_ok({"convert", gen, stem + ".1.json"});
  run_ok({"convert", stem + ".1.json", stem + ".2.gen"});
  run_ok({"convert", stem + ".2.gen", stem + ".2.json"});
  CHECK(read_text(stem + ".1.json") == read_text(stem + ".2.json"));
  for (const std::string& copy : {stem + ".1.json", stem + ".2.gen"}) {
    CHECK(info(copy) == info(gen));
    const Run same = run_des({"check", "equivalent", gen, copy});
    INFO(describe(same));
    CHECK(same.code == 0);
  }
}

}  // namespace

TEST_CASE("gen: info reads each feature of the format, convert round-trips it") {
  ScratchDir dir("fixtures");
  for (const GenFixture& fixture : fixtures()) {
    INFO(fixture.name);
    const std::string file = dir.put(fixture.name, fixture.text);
    const json found = info(file);
    for (const auto& [key, value] : fixture.expected.items()) {
      INFO(key);
      CHECK(found[key] == value);
    }
    check_round_trip(dir, file);
  }
}

TEST_CASE("gen: attributes survive the trip through JSON") {
  ScratchDir dir("attributes");
  const std::string file = dir.put(fixtures()[1].name, fixtures()[1].text);
  const json j = stdout_json(run_ok({"convert", file, "-"}));
  CHECK(j["events"] == json::parse(R"([{"name": "a", "controllable": true},
    {"name": "b", "controllable": false}, {"name": "hidden", "observable": false}])"));
  CHECK(j["states"] == json{"s0", "s2", "s5"});
  run_ok({"convert", file, dir / "i.gen"});
  const std::string written = read_text(dir / "i.gen");
  CHECK_THAT(written, Catch::Contains("a +C+"));
  CHECK_THAT(written, Catch::Contains("b +c+"));
  CHECK_THAT(written, Catch::Contains("hidden +o+"));
}

TEST_CASE("gen: an empty InitStates gives an automaton without initial state, with a warning") {
  ScratchDir dir("no_initial");
  const std::string file =
      dir.put("z.gen", "<Generator name=\"no start\">\n<TransRel> 1 a 2 </TransRel>\n<InitStates> </InitStates>\n</Generator>\n");
  const Run run = run_ok({"info", "--json", file});
  CHECK(stdout_json(run)["initial"] == 0);
  CHECK(stdout_json(run)["states"] == 2);
  CHECK(run.err == "des: warning: " + file + ": no initial state, so its languages are empty\n");
}

TEST_CASE("gen: nondeterministic files are minimized and projected through the subset construction") {
  ScratchDir dir("nondeterministic");
  const std::string file = dir.put(fixtures()[3].name, fixtures()[3].text);
  run_ok({"minimize", file, "-o", dir / "min.gen"});
  const json minimal = info(dir / "min.gen");
  CHECK(minimal["deterministic"] == true);
  // {1} -a-> {2,3}; {2,3} -tau-> {4} and -b-> {4}: the marked end state.
  CHECK(minimal["states"] == 3);
  CHECK(minimal["transitions"] == 3);
  run_ok({"check", "equivalent", file, dir / "min.gen"});
  const json projected = stdout_json(run_ok({"project", file, "--keep", "a,b"}));
  CHECK(projected["states"].size() == 3);
  CHECK(projected["marked"].size() == 2);  // {2,3} reaches 4 silently, and 4 itself
}

TEST_CASE("gen: the fixture files pass info and a convert round trip") {
  const std::string data = DES_SOURCE_DIR "/tests/data/gen/";
  // (file, states, transitions, marked, events, controllable events, deterministic)
  const std::vector<std::tuple<std::string, int, int, int, int, int, bool>> expected{
      {"arm.gen", 4, 7, 1, 6, 3, true},
      {"legacy_valve.gen", 2, 3, 1, 3, 2, true},
      {"lift_plant.gen", 36, 198, 4, 9, 3, true},
      {"lift_spec.gen", 18, 108, 2, 10, 0, true},
      {"press.gen", 3, 3, 1, 3, 2, true},
      {"ring.gen", 7, 9, 2, 2, 1, true},
      {"short_form.gen", 9, 11, 2, 4, 0, false},
      {"tank.gen", 2, 2, 1, 2, 0, true}};
  CHECK(directory_entries(data).size() == expected.size());
  ScratchDir dir("fixture_files");
  for (const auto& [name, states, transitions, marked, events, controllable, deterministic] :
       expected) {
    INFO(name);
    const json found = info(data + name);
    CHECK(found["states"] == states);
    CHECK(found["transitions"] == transitions);
    CHECK(found["marked"] == marked);
    CHECK(found["events"] == events);
    CHECK(found["controllable_events"] == controllable);
    CHECK(found["deterministic"] == deterministic);
    check_round_trip(dir, data + name);
  }
}
