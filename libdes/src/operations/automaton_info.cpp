// The sizes and properties of one automaton (des info), see des/operations/automaton_info.h.

#include "des/operations/automaton_info.h"

#include <cstdint>

#include "des/operations/strongly_connected.h"
#include "des/operations/trim.h"

namespace des {

AutomatonInfo automaton_info(const Automaton& a) {
  AutomatonInfo info;
  info.name = a.name();
  info.states = a.num_states();
  info.transitions = a.num_transitions();
  info.initial = a.initial_states().size();
  info.marked = a.num_marked();
  info.events = a.alphabet().size();
  for (const Event& e : a.alphabet()) info.controllable_events += e.controllable();
  for (std::uint8_t reached : accessible_states(a)) info.accessible_states += reached;
  info.deterministic = a.is_deterministic();
  info.strongly_connected_components = strongly_connected_components(a).count;
  return info;
}

nlohmann::ordered_json to_json(const AutomatonInfo& info) {
  return {{"name", info.name},
          {"states", info.states},
          {"transitions", info.transitions},
          {"initial", info.initial},
          {"marked", info.marked},
          {"events", info.events},
          {"controllable_events", info.controllable_events},
          {"accessible_states", info.accessible_states},
          {"deterministic", info.deterministic},
          {"strongly_connected_components", info.strongly_connected_components}};
}

}  // namespace des
