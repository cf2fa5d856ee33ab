// Reads synthesis problem files (docs/formats.md). The problem file is small, so it is
// read through the validating DOM of des/support/json_input.h; components are read by their own
// readers. O(size of the problem file + size of the components).

#include "des/io/synthesis_problem.h"

#include <filesystem>
#include <sstream>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "des/io/automaton_io.h"
#include "des/io/automaton_json.h"
#include "des/support/error.h"
#include "des/support/json_input.h"

namespace des {

namespace {

std::size_t plant_named(const std::vector<Automaton>& plants, const std::string& name,
                        const JsonValue& where) {
  std::size_t match = plants.size();
  for (std::size_t c = 0; c < plants.size(); ++c) {
    if (plants[c].name() != name) continue;
    if (match != plants.size()) where.fail("more than one plant component is named \"" + name + "\"");
    match = c;
  }
  if (match == plants.size()) where.fail("no plant component is named \"" + name + "\"");
  return match;
}

// Components by automaton name, states by Automaton::state_label: a name, or the
// decimal id of an anonymous state.
std::vector<ForbiddenStates> forbidden_states(const JsonValue& list,
                                              const std::vector<Automaton>& plants) {
  std::vector<ForbiddenStates> out;
  for (const JsonValue& item : list.array("expected an array of objects")) {
    const JsonObject pattern = item.object("expected an object mapping plant names to states");
    if (pattern.size() == 0) item.fail("expected at least one plant component");
    ForbiddenStates states;
    for (const auto& [component, value] : pattern.members()) {
      const std::string state = value.string();
      const std::size_t c = plant_named(plants, component, value);
      StateId s = 0;
      while (s < plants[c].num_states() && plants[c].state_label(s) != state) ++s;
      if (s == plants[c].num_states())
        value.fail("plant \"" + component + "\" has no state \"" + state + "\"");
      states.emplace_back(c, s);
    }
    out.push_back(std::move(states));
  }
  return out;
}

class ProblemReader {
 public:
  explicit ProblemReader(std::string file)
      : file_(std::move(file)), base_(std::filesystem::path(file_).parent_path()) {}

  SynthesisProblem read() const {
    const nlohmann::json document = read_json_file(file_);
    JsonObject root = JsonValue(document, file_).object();
    const std::optional<JsonValue> name = root.optional("name");
    const JsonValue plant = root.required("plant");
    const std::optional<JsonValue> spec = root.optional("spec");
    const std::optional<JsonValue> controllable = root.optional("controllable");
    const std::optional<JsonValue> forbidden = root.optional("forbidden");
    const std::optional<JsonValue> options = root.optional("options");
    root.reject_other_keys();

    SynthesisProblem problem;
    if (name) problem.name = name->string();
    problem.plants = components(plant);
    if (problem.plants.empty()) plant.fail("expected at least one plant component");
    if (spec) problem.specs = components(*spec);
    if (controllable) problem.controllable = controllable_events(*controllable, problem);
    if (forbidden) problem.forbidden = forbidden_states(*forbidden, problem.plants);
    if (options) read_options(*options, problem);
    return problem;
  }

 private:
  std::vector<Automaton> components(const JsonValue& list) const {
    std::vector<Automaton> out;
    for (const JsonValue& item : list.array("expected an array of file names and automata"))
      out.push_back(component(item));
    return out;
  }

  Automaton component(const JsonValue& value) const {
    if (value.json().is_string()) {
      const std::string name = value.string();
      const std::string path = (base_ / name).string();
      const AutomatonFileFormat format = automaton_file_format(name);
      if (format == AutomatonFileFormat::dot || format == AutomatonFileFormat::unknown)
        value.fail("\"" + name + "\": expected a .json, .gen, .ads or .fsm file");
      return read_automaton_file(path);
    }
    if (!value.json().is_object()) value.fail("expected a file name or an automaton object");
    // Re-serialising one inline automaton is cheap and keeps a single automaton reader.
    std::istringstream in(value.json().dump());
    try {
      return read_automaton_json(in, file_);
    } catch (const InputError& error) {
      throw InputError(file_, value.pointer() + error.place(), error.reason());
    }
  }

  std::vector<std::string> controllable_events(const JsonValue& list,
                                               const SynthesisProblem& problem) const {
    std::unordered_set<std::string> known, listed;
    for (const auto* group : {&problem.plants, &problem.specs})
      for (const Automaton& a : *group)
        for (const Event& e : a.alphabet()) known.insert(e.name);
    std::vector<std::string> out;
    for (const JsonValue& item : list.array("expected an array of event names")) {
      std::string name = item.string();
      if (!known.count(name)) item.fail("event \"" + name + "\" is in no plant or spec alphabet");
      if (!listed.insert(name).second) item.fail("duplicate event \"" + name + "\"");
      out.push_back(std::move(name));
    }
    return out;
  }

  void read_options(const JsonValue& value, SynthesisProblem& problem) const {
    JsonObject options = value.object();
    const std::optional<JsonValue> closed = options.optional("closed");
    const std::optional<JsonValue> minimize = options.optional("minimize");
    const std::optional<JsonValue> max_states = options.optional("max_states");
    options.reject_other_keys();
    if (closed) problem.closed = closed->boolean();
    if (minimize) problem.minimize = minimize->boolean();
    if (max_states) problem.max_states = max_states->integer<std::size_t>();
  }

  std::string file_;
  std::filesystem::path base_;
};

}  // namespace

SynthesisProblem read_synthesis_problem_file(const std::string& path) {
  return ProblemReader(path).read();
}

std::vector<ForbiddenStates> read_forbidden_states(const nlohmann::json& patterns,
                                                   const std::vector<Automaton>& plants,
                                                   const std::string& source) {
  return forbidden_states(JsonValue(patterns, source), plants);
}

void add_components(SynthesisProblem& problem, std::vector<Automaton> plants,
                    std::vector<Automaton> specs, const std::string& source) {
  for (std::size_t i = 0; i < problem.forbidden.size(); ++i)
    for (const auto& component_state : problem.forbidden[i])
      for (const Automaton& added : plants)
        if (added.name() == problem.plants[component_state.first].name())
          throw InputError(source, "/forbidden/" + std::to_string(i),
                           "two plant components are named '" + added.name() + "'");
  for (Automaton& plant : plants) problem.plants.push_back(std::move(plant));
  for (Automaton& spec : specs) problem.specs.push_back(std::move(spec));
}

}  // namespace des
