#pragma once
// Terse construction of small automata for tests: states are 0..n-1, events by name,
// those in `controllable` declared controllable, the others left unspecified.

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "des/core/automaton.h"

namespace des::test {

inline Automaton build(const std::string& name, StateId states,
                       const std::vector<std::tuple<StateId, std::string, StateId>>& transitions,
                       const std::vector<StateId>& marked,
                       const std::set<std::string>& controllable = {},
                       std::vector<StateId> initial = {0}) {
  AutomatonBuilder b(name);
  b.add_states(states);
  for (StateId s : initial) b.add_initial(s);
  for (StateId s : marked) b.set_marked(s);
  for (const auto& [from, event, to] : transitions) {
    Event e{event};
    if (controllable.count(event)) e.control = Control::controllable;
    b.add_transition(from, b.add_event(e), to);
  }
  return std::move(b).build();
}

}  // namespace des::test
