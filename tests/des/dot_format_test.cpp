#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>
#include <unistd.h>

#include "des/core/automaton.h"
#include "des/io/dot_format.h"
#include "des/support/error.h"

using namespace des;
using Catch::Matchers::Contains;

namespace {

const char* const kQuoteName = "say \"hi\"";
const char* const kSlashName = "back\\slash \\N";

// idle --a,b--> q (controllable), idle --u--> q (uncontrollable), q --u--> "back\slash",
// "back\slash" --b--> idle. q is marked, idle initial.
Automaton tiny() {
  AutomatonBuilder b("tiny \"g\"");
  const EventId a = b.add_event({"a", Control::controllable, true});
  const EventId u = b.add_event({"u", Control::uncontrollable, true});
  const EventId bb = b.add_event({"b", Control::controllable, true});
  const StateId idle = b.add_state("idle"), q = b.add_state(kQuoteName),
                slash = b.add_state(kSlashName);
  b.add_transition(idle, a, q);
  b.add_transition(idle, bb, q);
  b.add_transition(idle, u, q);
  b.add_transition(q, u, slash);
  b.add_transition(slash, bb, idle);
  b.add_initial(idle);
  b.set_marked(q);
  return std::move(b).build();
}

std::string dot(const Automaton& a, const DotOptions& options = {}) {
  std::ostringstream out;
  write_dot(out, a, options);
  return out.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

// The texts Graphviz draws for an object, label first: the T operations of _ldraw_
// and then of _xldraw_ (Graphviz 2.43 puts an xlabel into _ldraw_ after the label).
std::vector<std::string> drawn_texts(const nlohmann::json& object) {
  std::vector<std::string> texts;
  for (const char* key : {"_ldraw_", "_xldraw_"})
    if (object.contains(key))
      for (const auto& op : object[key])
        if (op.value("op", "") == "T") texts.push_back(op.value("text", ""));
  return texts;
}

std::string drawn_text(const nlohmann::json& object, std::size_t which) {
  const std::vector<std::string> texts = drawn_texts(object);
  return which < texts.size() ? texts[which] : std::string();
}

}  // namespace

TEST_CASE("dot: tiny automaton has the expected lines") {
  const std::string text = dot(tiny());
  INFO(text);
  CHECK(text.rfind("digraph \"tiny \\\"g\\\"\" {\n", 0) == 0);
  CHECK_THAT(text, Contains("  rankdir=LR;\n"));
  CHECK_THAT(text, Contains("  start [shape=point, style=invis];\n"));
  CHECK_THAT(text, Contains("  start -> s0;\n"));
  CHECK_THAT(text, Contains("  s0 [label=\"idle\"];\n"));
  CHECK_THAT(text, Contains("  s1 [label=\"say \\\"hi\\\"\", shape=doublecircle];\n"));
  CHECK_THAT(text, Contains("  s2 [label=\"back\\\\slash \\\\N\"];\n"));
  // Parallel controllable transitions share an edge; the uncontrollable one is dashed.
  CHECK_THAT(text, Contains("  s0 -> s1 [label=\"a, b\"];\n"));
  CHECK_THAT(text, Contains("  s0 -> s1 [label=\"u\", style=dashed];\n"));
  CHECK_THAT(text, Contains("  s1 -> s2 [label=\"u\", style=dashed];\n"));
  CHECK_THAT(text, Contains("  s2 -> s0 [label=\"b\"];\n"));
  CHECK(count(text, "->") == 5);
  CHECK(count(text, "doublecircle") == 1);
  CHECK(text.substr(text.size() - 2) == "}\n");
}

TEST_CASE("dot: without any declared control every edge is solid") {
  AutomatonBuilder b("plain");
  const EventId x = b.add_event({"x"});
  b.add_states(2);
  b.add_transition(0, x, 1);
  const std::string text = dot(std::move(b).build());
  CHECK_THAT(text, Contains("  s0 -> s1 [label=\"x\"];\n"));
  CHECK(count(text, "dashed") == 0);
  CHECK(count(text, "start") == 0);  // no initial state, no start arrow
  CHECK_THAT(text, Contains("  s0 [label=\"0\"];\n"));
}

TEST_CASE("dot: an unspecified event counts as uncontrollable once control is declared") {
  AutomatonBuilder b;
  const EventId c = b.add_event({"c", Control::controllable, true});
  const EventId x = b.add_event({"x"});
  b.add_states(1);
  b.add_transition(0, c, 0);
  b.add_transition(0, x, 0);
  const std::string text = dot(std::move(b).build());
  CHECK_THAT(text, Contains("  s0 -> s0 [label=\"c\"];\n"));
  CHECK_THAT(text, Contains("  s0 -> s0 [label=\"x\", style=dashed];\n"));
}

TEST_CASE("dot: disabled events become a note on their state") {
  const Automaton a = tiny();
  const std::vector<std::vector<EventId>> disabled = {{}, {0, 2}, {}};
  DotOptions options;
  options.disabled = &disabled;
  const std::string text = dot(a, options);
  CHECK_THAT(text, Contains("  forcelabels=true;\n"));
  CHECK_THAT(text, Contains(
                       "  s1 [label=\"say \\\"hi\\\"\", shape=doublecircle, "
                       "xlabel=\"disabled: a, b\"];\n"));
  CHECK(count(text, "xlabel") == 1);

  const std::vector<std::vector<EventId>> short_data = {{}};
  options.disabled = &short_data;
  CHECK_THROWS_AS(dot(a, options), ModelError);
  const std::vector<std::vector<EventId>> bad_event = {{7}, {}, {}};
  options.disabled = &bad_event;
  CHECK_THROWS_AS(dot(a, options), ModelError);
}

TEST_CASE("dot: max_states bounds the drawing") {
  DotOptions options;
  options.max_states = 2;
  CHECK_THROWS_AS(dot(tiny(), options), ResourceLimit);
  options.max_states = 3;
  CHECK_NOTHROW(dot(tiny(), options));
}

TEST_CASE("dot: Graphviz accepts the output and reads back the names") {
  if (!std::filesystem::exists("/usr/bin/dot")) {
    WARN("/usr/bin/dot is absent; skipped");
    return;
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("des_dot_test_" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::create_directories(dir);
  const auto input = dir / "g.dot", output = dir / "g.json";
  const std::vector<std::vector<EventId>> disabled = {{}, {0}, {}};
  DotOptions options;
  options.disabled = &disabled;
  {
    std::ofstream out(input);
    write_dot(out, tiny(), options);
  }
  const std::string command =
      "/usr/bin/dot -Tjson '" + input.string() + "' -o '" + output.string() + "'";
  REQUIRE(std::system(command.c_str()) == 0);
  nlohmann::json graph;
  {
    std::ifstream in(output);
    in >> graph;
  }
  std::filesystem::remove_all(dir);

  // Graphviz's own reading of names and labels checks the escaping independently.
  CHECK(graph.value("name", "") == "tiny \"g\"");
  std::map<int, std::string> node_label;
  std::map<std::string, std::string> xlabel;
  for (const auto& object : graph["objects"]) {
    const std::string label = drawn_text(object, 0);
    node_label[object["_gvid"].get<int>()] = label;
    const std::string note = drawn_text(object, 1);
    if (!note.empty()) xlabel[label] = note;
  }
  const std::set<std::string> states = {"idle", kQuoteName, kSlashName};
  for (const std::string& name : states) {
    INFO(name);
    CHECK(std::count_if(node_label.begin(), node_label.end(),
                        [&](const auto& entry) { return entry.second == name; }) == 1);
  }
  CHECK(xlabel == std::map<std::string, std::string>{{kQuoteName, "disabled: a"}});

  using Edge = std::tuple<std::string, std::string, std::string, bool>;
  std::set<Edge> edges;
  for (const auto& edge : graph["edges"])
    edges.emplace(node_label[edge["tail"].get<int>()], node_label[edge["head"].get<int>()],
                  drawn_text(edge, 0), edge.value("style", "") == "dashed");
  CHECK(edges == std::set<Edge>{{"", "idle", "", false},
                                {"idle", kQuoteName, "a, b", false},
                                {"idle", kQuoteName, "u", true},
                                {kQuoteName, kSlashName, "u", true},
                                {kSlashName, "idle", "b", false}});
}
