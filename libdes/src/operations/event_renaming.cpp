// Event renaming, see des/operations/event_renaming.h: a new alphabet over the same CSR rows.

#include "des/operations/event_renaming.h"

#include "des/support/error.h"

namespace des {

Automaton rename_events(const Automaton& automaton, const std::vector<std::string>& names) {
  const Alphabet& old = automaton.alphabet();
  if (names.size() != old.size())
    throw ModelError("renaming the events of '" + automaton.name() + "': " +
                     std::to_string(names.size()) + " names for " + std::to_string(old.size()) +
                     " events");
  std::vector<Event> events;
  events.reserve(old.size());
  for (EventId e = 0; e < old.size(); ++e) {
    Event renamed = old[e];
    renamed.name = names[e];
    events.push_back(std::move(renamed));
  }
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  transitions.reserve(automaton.num_transitions());
  for (StateId s = 0; s < automaton.num_states(); ++s) {
    for (const Transition& t : automaton.transitions_from(s)) transitions.push_back(t);
    offsets.push_back(transitions.size());
  }
  std::vector<std::uint8_t> marked(automaton.num_states());
  for (StateId s = 0; s < automaton.num_states(); ++s) marked[s] = automaton.is_marked(s);
  return Automaton(automaton.name(), Alphabet(std::move(events)), automaton.num_states(),
                   std::move(offsets), std::move(transitions), automaton.initial_states(),
                   std::move(marked), automaton.state_names());
}

}  // namespace des
