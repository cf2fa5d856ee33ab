// Control data (TCT's condat), see des/synthesis/control_data.h: for each supervisor state, the
// controllable plant events it disables, by one walk of plant x supervisor.

#include "des/synthesis/control_data.h"

#include <algorithm>
#include <map>
#include <string>

#include "des/support/error.h"

namespace des {

ControlData control_data(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                         std::size_t max_states) {
  for (const Automaton* p : plants) require_deterministic(*p, "condat");
  require_deterministic(supervisor, "condat");
  const Alphabet& sup_events = supervisor.alphabet();
  const std::size_t k = plants.size();
  // to_plant[c][e]: component c's id of supervisor event e (kNoEvent: c self-loops it).
  std::vector<std::vector<EventId>> to_plant(k, std::vector<EventId>(sup_events.size()));
  for (std::size_t c = 0; c < k; ++c)
    for (EventId e = 0; e < sup_events.size(); ++e)
      to_plant[c][e] = plants[c]->alphabet().find(sup_events[e].name);
  // Controllable supervisor events that some plant component has: candidates to disable.
  std::vector<EventId> candidates;
  for (EventId e = 0; e < sup_events.size(); ++e) {
    bool in_plant = false;
    for (std::size_t c = 0; c < k; ++c) in_plant |= to_plant[c][e] != Alphabet::kNoEvent;
    if (in_plant && sup_events[e].controllable()) candidates.push_back(e);
  }

  ControlData data;
  data.disabled.resize(supervisor.num_states());
  if (supervisor.initial_states().empty()) return data;
  using Node = std::vector<StateId>;  // supervisor state, then one state per component
  Node start{supervisor.initial_state()};
  for (const Automaton* p : plants) {
    if (p->initial_states().empty()) return data;
    start.push_back(p->initial_state());
  }
  std::map<Node, bool> seen{{start, true}};
  std::vector<Node> stack{start};
  auto plant_successor = [&](const Node& node, EventId e, Node& next) {
    next = node;
    for (std::size_t c = 0; c < k; ++c)
      if (to_plant[c][e] != Alphabet::kNoEvent) {
        next[c + 1] = plants[c]->successor(node[c + 1], to_plant[c][e]);
        if (next[c + 1] == kNoState) return false;
      }
    return true;
  };
  Node next;
  while (!stack.empty()) {
    const Node node = stack.back();
    stack.pop_back();
    const StateId s = node[0];
    for (EventId e : candidates)
      if (supervisor.successor(s, e) == kNoState && plant_successor(node, e, next))
        data.disabled[s].push_back(e);
    for (const Transition& t : supervisor.transitions_from(s)) {
      if (!plant_successor(node, t.event, next))
        throw ModelError("supervisor '" + supervisor.name() + "' executes '" +
                         sup_events[t.event].name + "' in state '" + supervisor.state_label(s) +
                         "' where the plant cannot");
      next[0] = t.target;
      if (!seen.emplace(next, true).second) continue;
      if (max_states != 0 && seen.size() > max_states)
        throw ResourceLimit("condat visits more than --max-states " + std::to_string(max_states) +
                            " pairs of supervisor and plant states");
      stack.push_back(next);
    }
  }
  for (auto& events : data.disabled) {
    std::sort(events.begin(), events.end());
    events.erase(std::unique(events.begin(), events.end()), events.end());
  }
  return data;
}

}  // namespace des
