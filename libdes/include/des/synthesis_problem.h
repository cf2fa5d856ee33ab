#pragma once
// Synthesis problem files (docs/formats.md): plant and specification components given
// as .json/.gen paths relative to the problem file or as inline JSON automata, plus
// controllable events, forbidden plant states and options. O(size of all inputs).

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "des/automaton.h"

namespace des {

/// A set of plant states to avoid: a composed plant state is forbidden when, for every
/// pair, the component of that name is in the state of that name (Automaton::state_label).
struct ForbiddenPattern {
  std::vector<std::pair<std::string, std::string>> component_states;
};

struct SynthesisProblem {
  std::string name;
  std::vector<Automaton> plants, specs;
  /// When present, exactly these events are controllable.
  std::optional<std::vector<std::string>> controllable;
  std::vector<ForbiddenPattern> forbidden;
  bool closed = false, minimize = false;
  /// 0 = no limit.
  std::size_t max_states = 0;
};

/// Reads a problem file and every component it names. Errors in the problem file are
/// InputError(path, json_pointer, reason); errors inside a component file name that
/// file; errors inside an inline component carry the full pointer ("/plant/2/events/0").
SynthesisProblem read_synthesis_problem_file(const std::string& path);

}  // namespace des
