#pragma once
// Test helper without a test framework: the first field in which two automata differ,
// for the round-trip tests of the formats and the fuzz harnesses. O(n + m).

#include <string>

#include "des/automaton.h"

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

}  // namespace des::test
