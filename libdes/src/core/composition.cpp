// The shared vocabulary of composed systems (see des/core/composition.h): the union
// alphabet in one pass over the components' events, tuple names and pattern checks.

#include "des/core/composition.h"

#include "des/support/error.h"

namespace des {

std::vector<const Automaton*> pointers(const std::vector<Automaton>& automata) {
  std::vector<const Automaton*> result;
  result.reserve(automata.size());
  for (const Automaton& a : automata) result.push_back(&a);
  return result;
}

Alphabet union_alphabet(const std::vector<const Automaton*>& components) {
  Alphabet result;
  std::vector<const Automaton*> declared_by;  // who fixed each event's control
  for (const Automaton* component : components) {
    for (const Event& event : component->alphabet()) {
      const EventId id = result.add(Event{event.name});
      if (id >= declared_by.size()) declared_by.resize(id + 1, nullptr);
      Event& merged = result[id];
      if (!event.observable) merged.observable = false;
      if (event.control == Control::unspecified) continue;
      if (merged.control == Control::unspecified) {
        merged.control = event.control;
        declared_by[id] = component;
      } else if (merged.control != event.control) {
        auto word = [](Control c) {
          return c == Control::controllable ? "controllable" : "uncontrollable";
        };
        throw ModelError("event '" + event.name + "' is " + word(merged.control) + " in '" +
                         declared_by[id]->name() + "' but " + word(event.control) + " in '" +
                         component->name() + "'");
      }
    }
  }
  return result;
}

std::string tuple_name(const std::vector<const Automaton*>& components, const StateId* local_states) {
  std::string name = "(";
  for (std::size_t c = 0; c < components.size(); ++c)
    name += (c ? "," : "") + components[c]->state_label(local_states[c]);
  return name + ")";
}

void require_plant_patterns(const std::vector<ForbiddenStates>& patterns,
                            const std::vector<const Automaton*>& plants) {
  for (const ForbiddenStates& pattern : patterns)
    for (const auto& [component, state] : pattern)
      if (component >= plants.size() || state >= plants[component]->num_states())
        throw ModelError("forbidden state pattern names a plant state that does not exist");
}

}  // namespace des
