#include "des/control_data.h"

#include <algorithm>
#include <unordered_set>

#include "des/error.h"

namespace des {

ControlData control_data(const Automaton& plant, const Automaton& supervisor) {
  require_deterministic(plant, "condat");
  require_deterministic(supervisor, "condat");
  const Alphabet& sup_events = supervisor.alphabet();
  // Plant event id of each supervisor event (kNoEvent: the plant self-loops it).
  std::vector<EventId> to_plant(sup_events.size());
  for (EventId e = 0; e < sup_events.size(); ++e) to_plant[e] = plant.alphabet().find(sup_events[e].name);

  ControlData data;
  data.disabled.resize(supervisor.num_states());
  if (supervisor.initial_states().empty() || plant.initial_states().empty()) return data;
  std::unordered_set<std::uint64_t> seen;
  auto key = [](StateId s, StateId p) { return (std::uint64_t{s} << 32) | p; };
  std::vector<std::pair<StateId, StateId>> stack{{supervisor.initial_state(), plant.initial_state()}};
  seen.insert(key(stack.back().first, stack.back().second));
  while (!stack.empty()) {
    const auto [s, p] = stack.back();
    stack.pop_back();
    for (const Transition& t : plant.transitions_from(p)) {
      const EventId e = sup_events.find(plant.alphabet()[t.event].name);
      if (e != Alphabet::kNoEvent && sup_events[e].controllable() &&
          supervisor.successor(s, e) == kNoState)
        data.disabled[s].push_back(e);
    }
    for (const Transition& t : supervisor.transitions_from(s)) {
      StateId next_plant = p;
      if (to_plant[t.event] != Alphabet::kNoEvent) {
        next_plant = plant.successor(p, to_plant[t.event]);
        if (next_plant == kNoState)
          throw ModelError("supervisor '" + supervisor.name() + "' executes '" +
                           sup_events[t.event].name + "' in state '" + supervisor.state_label(s) +
                           "' where plant '" + plant.name() + "' cannot");
      }
      if (seen.insert(key(t.target, next_plant)).second) stack.emplace_back(t.target, next_plant);
    }
  }
  for (auto& events : data.disabled) {
    std::sort(events.begin(), events.end());
    events.erase(std::unique(events.begin(), events.end()), events.end());
  }
  return data;
}

}  // namespace des
