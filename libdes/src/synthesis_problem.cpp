// Reads synthesis problem files (docs/formats.md). The problem file is small, so it is
// parsed into a DOM (a parser callback rejects duplicate keys); components are read by
// their own readers. O(size of the problem file + size of the components).

#include "des/synthesis_problem.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "des/automaton_io.h"
#include "des/automaton_json.h"
#include "des/error.h"
#include "des/gen_format.h"

namespace des {

namespace {

using json = nlohmann::json;

// Follows the parser through the document so that a repeated key, which the DOM would
// silently overwrite, is reported with its pointer.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}

  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        element_start();
        levels_.push_back({true});
        break;
      case json::parse_event_t::array_start:
        element_start();
        levels_.push_back({false});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: levels_.pop_back(); break;
      case json::parse_event_t::key: {
        Level& level = levels_.back();
        level.key = parsed.get<std::string>();
        if (!level.keys.insert(level.key).second)
          throw InputError(file_, pointer(), "duplicate key");
        break;
      }
      case json::parse_event_t::value: element_start(); break;
    }
    return true;
  }

 private:
  struct Level {
    bool object;
    std::string key = {};
    std::size_t index = 0;
    std::size_t count = 0;
    std::unordered_set<std::string> keys = {};
  };

  void element_start() {
    if (!levels_.empty() && !levels_.back().object) levels_.back().index = levels_.back().count++;
  }

  std::string pointer() const {
    std::string out;
    for (const Level& level : levels_)
      out += "/" + (level.object ? json_pointer_token(level.key) : std::to_string(level.index));
    return out;
  }

  const std::string& file_;
  std::vector<Level> levels_;
};

class ProblemReader {
 public:
  explicit ProblemReader(std::string file)
      : file_(std::move(file)), base_(std::filesystem::path(file_).parent_path()) {}

  SynthesisProblem read() {
    const json root = parse();
    if (!root.is_object()) fail("", "expected an object");
    check_keys(root, "", {"name", "plant", "spec", "controllable", "forbidden", "options"});
    SynthesisProblem problem;
    if (root.contains("name")) problem.name = string_at(root["name"], "/name");
    if (!root.contains("plant")) fail("", "missing required key \"plant\"");
    problem.plants = components(root["plant"], "/plant");
    if (problem.plants.empty()) fail("/plant", "expected at least one plant component");
    if (root.contains("spec")) problem.specs = components(root["spec"], "/spec");
    if (root.contains("controllable"))
      problem.controllable = controllable(root["controllable"], problem);
    if (root.contains("forbidden")) problem.forbidden = forbidden(root["forbidden"], problem);
    if (root.contains("options")) options(root["options"], problem);
    return problem;
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InputError(file_, where, reason);
  }

  json parse() const {
    std::ifstream in(file_, std::ios::binary);
    if (!in) fail("", std::string("cannot open file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    try {
      return json::parse(text.str(), DuplicateKeyCheck(file_));
    } catch (const json::parse_error& error) {
      throw json_syntax_error(file_, error, error.byte);
    }
  }

  void check_keys(const json& object, const std::string& where,
                  std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || item.key() == key;
      if (!known) fail(where + "/" + json_pointer_token(item.key()), "unknown key");
    }
  }

  std::string string_at(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "expected a string");
    return value.get<std::string>();
  }

  bool boolean_at(const json& value, const std::string& where) const {
    if (!value.is_boolean()) fail(where, "expected a boolean");
    return value.get<bool>();
  }

  std::vector<Automaton> components(const json& list, const std::string& where) const {
    if (!list.is_array()) fail(where, "expected an array of file names and automata");
    std::vector<Automaton> out;
    out.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i)
      out.push_back(component(list[i], where + "/" + std::to_string(i)));
    return out;
  }

  Automaton component(const json& value, const std::string& where) const {
    if (value.is_string()) {
      const std::string name = value.get<std::string>();
      const std::string path = (base_ / name).string();
      switch (automaton_file_format(name)) {
        case AutomatonFileFormat::json: return read_automaton_json_file(path);
        case AutomatonFileFormat::gen: return read_gen_file(path);
        default: fail(where, "\"" + name + "\": expected a .json or .gen file");
      }
    }
    if (!value.is_object()) fail(where, "expected a file name or an automaton object");
    // Re-serialising one inline automaton is cheap and keeps a single automaton reader.
    std::istringstream in(value.dump());
    try {
      return read_automaton_json(in, file_);
    } catch (const InputError& error) {
      throw InputError(file_, where + error.place(), error.reason());
    }
  }

  std::vector<std::string> controllable(const json& list, const SynthesisProblem& problem) const {
    if (!list.is_array()) fail("/controllable", "expected an array of event names");
    std::unordered_set<std::string> known, listed;
    for (const auto* group : {&problem.plants, &problem.specs})
      for (const Automaton& a : *group)
        for (const Event& e : a.alphabet()) known.insert(e.name);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = "/controllable/" + std::to_string(i);
      std::string name = string_at(list[i], where);
      if (!known.count(name)) fail(where, "event \"" + name + "\" is in no plant or spec alphabet");
      if (!listed.insert(name).second) fail(where, "duplicate event \"" + name + "\"");
      out.push_back(std::move(name));
    }
    return out;
  }

  std::vector<ForbiddenPattern> forbidden(const json& list, const SynthesisProblem& problem) const {
    if (!list.is_array()) fail("/forbidden", "expected an array of objects");
    std::vector<ForbiddenPattern> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = "/forbidden/" + std::to_string(i);
      const json& pattern = list[i];
      if (!pattern.is_object()) fail(where, "expected an object mapping plant names to states");
      if (pattern.empty()) fail(where, "expected at least one plant component");
      ForbiddenPattern parsed;
      for (const auto& item : pattern.items()) {
        const std::string at = where + "/" + json_pointer_token(item.key());
        const std::string state = string_at(item.value(), at);
        const Automaton& plant = plant_named(problem, item.key(), at);
        bool found = false;
        for (StateId s = 0; s < plant.num_states() && !found; ++s)
          found = plant.state_label(s) == state;
        if (!found) fail(at, "plant \"" + item.key() + "\" has no state \"" + state + "\"");
        parsed.component_states.emplace_back(item.key(), state);
      }
      out.push_back(std::move(parsed));
    }
    return out;
  }

  const Automaton& plant_named(const SynthesisProblem& problem, const std::string& name,
                               const std::string& where) const {
    const Automaton* match = nullptr;
    for (const Automaton& plant : problem.plants) {
      if (plant.name() != name) continue;
      if (match) fail(where, "more than one plant component is named \"" + name + "\"");
      match = &plant;
    }
    if (!match) fail(where, "no plant component is named \"" + name + "\"");
    return *match;
  }

  void options(const json& object, SynthesisProblem& problem) const {
    if (!object.is_object()) fail("/options", "expected an object");
    check_keys(object, "/options", {"closed", "minimize", "max_states"});
    if (object.contains("closed")) problem.closed = boolean_at(object["closed"], "/options/closed");
    if (object.contains("minimize"))
      problem.minimize = boolean_at(object["minimize"], "/options/minimize");
    if (object.contains("max_states")) {
      const json& value = object["max_states"];
      if (!value.is_number_unsigned()) fail("/options/max_states", "expected a non-negative integer");
      problem.max_states = value.get<std::size_t>();
    }
  }

  std::string file_;
  std::filesystem::path base_;
};

}  // namespace

SynthesisProblem read_synthesis_problem_file(const std::string& path) {
  return ProblemReader(path).read();
}

}  // namespace des
