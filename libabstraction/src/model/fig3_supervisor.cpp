// The Fig. 3 supervisor of Karimoddini et al. from its rules: a depth-first walk of the
// plant that follows, in each decision state, only the rule's label. O(states +
// transitions).

#include "abstraction/model/fig3_supervisor.h"

#include <vector>

#include "des/operations/trim.h"

namespace abstraction {

des::Automaton fig3_supervisor(const Abstraction& abstraction) {
  const des::Automaton& plant = abstraction.plant;
  const PlantLayout& layout = abstraction.layout;
  // The one label each decision state keeps; every other state keeps all its events.
  constexpr des::EventId kAll = des::Alphabet::kNoEvent;
  std::vector<des::EventId> keep(plant.num_states(), kAll);
  for (std::size_t id = 0; id < layout.decision.size(); ++id) {
    if (abstraction.obstacle[id])
      keep[layout.after_ob[id]] = FormationEvents::label(Label::Ctheta_plus);
    else
      keep[layout.decision[id]] =
          FormationEvents::label(abstraction.target[id] ? Label::C0 : Label::Cr_minus);
  }
  std::vector<std::uint8_t> reached(plant.num_states(), 0);
  std::vector<des::StateId> stack;
  for (des::StateId s : plant.initial_states()) {
    reached[s] = 1;
    stack.push_back(s);
  }
  while (!stack.empty()) {
    const des::StateId s = stack.back();
    stack.pop_back();
    for (const des::Transition& t : plant.transitions_from(s)) {
      if ((keep[s] != kAll && t.event != keep[s]) || reached[t.target]) continue;
      reached[t.target] = 1;
      stack.push_back(t.target);
    }
  }
  // A hold or moving state is entered only from its own region's decision state, so the
  // targets of the labels dropped above are unreached, and the sub-automaton on the
  // reached states has exactly the kept transitions.
  des::Automaton supervisor = des::restrict_to(plant, reached);
  supervisor.set_name("fig3_supervisor");
  return supervisor;
}

}  // namespace abstraction
