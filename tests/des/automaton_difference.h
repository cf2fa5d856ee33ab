#pragma once
// Test helper without a test framework: the first field in which two automata differ,
// for the round-trip tests of the formats and the fuzz harnesses. O(n + m).

#include <map>
#include <set>
#include <string>
#include <tuple>

#include "des/core/automaton.h"

namespace des::test {

/// "" when equal; otherwise the name of the first field that differs. `with_names` =
/// false ignores state names (formats that do not keep them).
inline std::string first_difference(const Automaton& a, const Automaton& b,
                                    bool with_names = true) {
  if (a.name() != b.name()) return "name";
  if (a.alphabet().size() != b.alphabet().size()) return "alphabet size";
  for (EventId e = 0; e < a.alphabet().size(); ++e) {
    const Event& x = a.alphabet()[e];
    const Event& y = b.alphabet()[e];
    if (x.name != y.name) return "name of event " + std::to_string(e);
    if (x.control != y.control) return "control of event " + x.name;
    if (x.observable != y.observable) return "observability of event " + x.name;
  }
  if (a.num_states() != b.num_states()) return "number of states";
  if (with_names && a.state_names() != b.state_names()) return "state names";
  if (a.initial_states() != b.initial_states()) return "initial states";
  if (a.marked() != b.marked()) return "marked states";
  if (a.offsets() != b.offsets()) return "transition offsets";
  if (a.transitions() != b.transitions()) return "transitions";
  return "";
}

/// As first_difference, for automata whose states are numbered differently but named
/// alike (one name per state): states are matched by name, events by name.
inline std::string first_difference_up_to_numbering(const Automaton& a, const Automaton& b) {
  if (a.num_states() != b.num_states()) return "number of states";
  if (a.num_transitions() != b.num_transitions()) return "number of transitions";
  if (a.num_states() == 0) return "";
  if (!a.has_state_names() || !b.has_state_names()) return "state names missing";
  const auto edges = [](const Automaton& x) {
    std::set<std::tuple<std::string, std::string, std::string>> out;
    for (StateId s = 0; s < x.num_states(); ++s)
      for (const Transition& t : x.transitions_from(s))
        out.emplace(x.state_names()[s], x.alphabet()[t.event].name, x.state_names()[t.target]);
    return out;
  };
  const auto marked = [](const Automaton& x) {
    std::set<std::string> out;
    for (StateId s = 0; s < x.num_states(); ++s)
      if (x.is_marked(s)) out.insert(x.state_names()[s]);
    return out;
  };
  const auto initial = [](const Automaton& x) {
    std::set<std::string> out;
    for (StateId s : x.initial_states()) out.insert(x.state_names()[s]);
    return out;
  };
  if (std::set<std::string>(a.state_names().begin(), a.state_names().end()) !=
      std::set<std::string>(b.state_names().begin(), b.state_names().end()))
    return "state names";
  if (initial(a) != initial(b)) return "initial states";
  if (marked(a) != marked(b)) return "marked states";
  if (edges(a) != edges(b)) return "transitions";
  return "";
}

}  // namespace des::test
