// Synchronous product over reachable tuples (Cassandras & Lafortune 2.3.2), see
// des/synchronous_product.h; the exploration itself is the product explorer's.

#include "des/synchronous_product.h"

#include <unordered_set>

#include "des/error.h"
#include "des/trim.h"
#include "product_explorer.h"

namespace des {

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

Automaton synchronous_product(const std::vector<const Automaton*>& components,
                              const ProductOptions& options) {
  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  detail::ProductExplorer explorer(components, components.size(), union_alphabet(components),
                                   explore);
  explorer.run();
  std::string name;
  for (const Automaton* c : components) name += (name.empty() ? "" : "||") + c->name();
  return explorer.take_automaton(std::move(name), nullptr, options.naming);
}

Automaton synchronous_product(const Automaton& a, const Automaton& b,
                              const ProductOptions& options) {
  return synchronous_product(std::vector<const Automaton*>{&a, &b}, options);
}

ProductSize product_size(const std::vector<const Automaton*>& components,
                         std::size_t max_states) {
  std::unordered_set<std::string> seen;
  bool disjoint = true;
  for (const Automaton* c : components)
    for (const Event& e : c->alphabet()) disjoint &= seen.insert(e.name).second;
  if (!disjoint) {
    detail::ExplorerOptions explore;
    explore.max_states = max_states;
    detail::ProductExplorer explorer(components, components.size(), union_alphabet(components),
                                     explore);
    explorer.run();
    return {explorer.num_states(), explorer.transitions().size()};
  }
  ProductSize size{1, 0};
  for (const Automaton* c : components) {
    const std::vector<std::uint8_t> reachable = accessible_states(*c);
    std::uint64_t states = 0, transitions = 0;
    for (StateId s = 0; s < c->num_states(); ++s)
      if (reachable[s]) ++states, transitions += c->transitions_from(s).size();
    // Each component moves alone: its transitions times the others' states.
    size.transitions = size.transitions * states + transitions * size.states;
    size.states *= states;
  }
  return size;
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
