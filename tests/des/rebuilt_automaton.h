#pragma once
// Test helper for the formats that hold less than an Automaton (.ads, .fsm): an automaton
// with its states renumbered and its events selected, reordered and renamed, so that a
// round-trip test can state what the writer does and compare the result field by field.
// O(n + m log m).

#include <sstream>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/io/automaton_json.h"

namespace des::test {

/// State k of the result is state states[k] of `a`, named by a's label of it; event j is
/// event events[j] of `a` with its attributes, named names[j]. Events left out must have
/// no transitions.
inline Automaton rebuilt(const Automaton& a, const std::vector<StateId>& states,
                         const std::vector<EventId>& events,
                         const std::vector<std::string>& names) {
  std::vector<StateId> state_to(a.num_states(), kNoState);
  for (StateId k = 0; k < states.size(); ++k) state_to[states[k]] = k;
  std::vector<EventId> event_to(a.alphabet().size(), Alphabet::kNoEvent);
  Alphabet alphabet;
  for (EventId j = 0; j < events.size(); ++j) {
    Event event = a.alphabet()[events[j]];
    event.name = names[j];
    event_to[events[j]] = alphabet.add(event);
  }
  AutomatonBuilder b(a.name(), std::move(alphabet));
  for (StateId s : states) b.add_state(a.state_label(s));
  for (StateId s : a.initial_states()) b.add_initial(state_to[s]);
  for (StateId s = 0; s < a.num_states(); ++s) {
    if (a.is_marked(s)) b.set_marked(state_to[s]);
    for (const Transition& t : a.transitions_from(s))
      b.add_transition(state_to[s], event_to[t.event], state_to[t.target]);
  }
  return std::move(b).build();
}

/// The states of `a` with its (first) initial state first, the others in their order:
/// how the .ads and .fsm writers number them.
inline std::vector<StateId> initial_first(const Automaton& a) {
  std::vector<StateId> order;
  if (a.num_states() == 0) return order;
  const StateId initial = a.initial_state();
  order.push_back(initial);
  for (StateId s = 0; s < a.num_states(); ++s)
    if (s != initial) order.push_back(s);
  return order;
}

/// The events of `a` that have transitions, in id order.
inline std::vector<EventId> used_events(const Automaton& a) {
  std::vector<bool> used(a.alphabet().size());
  for (const Transition& t : a.transitions()) used[t.event] = true;
  std::vector<EventId> out;
  for (EventId e = 0; e < used.size(); ++e)
    if (used[e]) out.push_back(e);
  return out;
}

/// The names of `events` in `a`.
inline std::vector<std::string> event_names(const Automaton& a, const std::vector<EventId>& events) {
  std::vector<std::string> out;
  for (EventId e : events) out.push_back(a.alphabet()[e].name);
  return out;
}

/// `a` written as JSON and read back: the automaton as a file holds it.
inline Automaton through_json(const Automaton& a) {
  std::ostringstream out;
  write_automaton_json(out, a);
  std::istringstream in(out.str());
  return read_automaton_json(in, "t.json");
}

}  // namespace des::test
