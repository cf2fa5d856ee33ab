#pragma once
// The sizes and properties of one automaton that des info and the Python module's
// des.info report: counts, determinism, accessible states (trim.h) and strongly
// connected components (strongly_connected.h). O(n + m).

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "des/core/automaton.h"

namespace des {

struct AutomatonInfo {
  std::string name;
  std::size_t states = 0, transitions = 0, initial = 0, marked = 0, events = 0;
  std::size_t controllable_events = 0, accessible_states = 0;
  bool deterministic = true;
  std::size_t strongly_connected_components = 0;
};

AutomatonInfo automaton_info(const Automaton& automaton);

/// The fields in the order above, named as they are.
nlohmann::ordered_json to_json(const AutomatonInfo& info);

}  // namespace des
