#include "des/supcon.h"

#include "des/error.h"
#include "des/trim.h"
#include "product_explorer.h"

namespace des {

namespace {

constexpr StateId kUncontrollableEdge = StateId{1} << 31;

/// Predecessor lists with the edge's controllability in the top bit, so that both
/// sweeps of a round read 4 bytes per edge.
struct Predecessors {
  std::vector<std::uint64_t> offsets;
  std::vector<StateId> entries;
};

// Counting sort by target. Each count becomes the end of its list and the fill moves it
// back to the start, so no cursor array is needed; filling from the last source keeps
// every list in increasing source order.
Predecessors predecessors(StateId n, const std::vector<std::uint64_t>& offsets,
                          const std::vector<Transition>& transitions, const Alphabet& alphabet) {
  Predecessors pred;
  detail::reserve_huge(pred.offsets, std::size_t{n} + 1);
  pred.offsets.assign(std::size_t{n} + 1, 0);
  for (const Transition& t : transitions) ++pred.offsets[t.target];
  std::uint64_t end = 0;
  for (std::size_t s = 0; s <= n; ++s) end = pred.offsets[s] += end;
  detail::reserve_huge(pred.entries, transitions.size());
  pred.entries.resize(transitions.size());
  std::vector<std::uint8_t> uncontrollable(alphabet.size());
  for (EventId e = 0; e < alphabet.size(); ++e) uncontrollable[e] = !alphabet[e].controllable();
  for (StateId s = n; s-- > 0;)
    for (auto i = offsets[s + 1]; i-- > offsets[s];) {
      const Transition& t = transitions[i];
      pred.entries[--pred.offsets[t.target]] =
          s | (uncontrollable[t.event] ? kUncontrollableEdge : 0);
    }
  return pred;
}

}  // namespace

SupconResult supcon(const std::vector<const Automaton*>& plants,
                    const std::vector<const Automaton*>& specs,
                    const SupconOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.insert(components.end(), specs.begin(), specs.end());
  for (const Automaton* c : components) require_deterministic(*c, "supcon");
  Alphabet alphabet = options.alphabet ? *options.alphabet : union_alphabet(components);

  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  for (const ForbiddenStates& pattern : options.forbidden) {
    for (const auto& [component, state] : pattern)
      if (component >= plants.size() || state >= plants[component]->num_states())
        throw ModelError("forbidden state pattern names a plant state that does not exist");
    explore.forbidden.push_back(pattern);
  }
  detail::ProductExplorer explorer(components, plants.size(), std::move(alphabet), explore);
  explorer.run();

  const StateId n = explorer.num_states();
  if (n >= kUncontrollableEdge) throw ResourceLimit("supcon handles at most 2^31 states");
  SupconResult result;
  result.stats.product_states = n;
  result.stats.product_transitions = explorer.transitions().size();
  result.stats.bad_states = explorer.bad_list().size();

  const auto& offsets = explorer.offsets();
  const auto& transitions = explorer.transitions();
  const Predecessors pred = predecessors(n, offsets, transitions, explorer.alphabet());
  std::vector<std::uint8_t> alive(n);
  std::vector<StateId> dead;  // killed, their uncontrollable predecessors not yet
  for (StateId s = 0; s < n; ++s) {
    alive[s] = explorer.bad()[s] ? 0 : 1;
    if (!alive[s]) dead.push_back(s);
  }
  std::vector<std::uint8_t> coreachable(n);
  std::vector<StateId> stack;
  while (true) {
    ++result.stats.rounds;
    // A state with an uncontrollable edge into a removed state cannot be kept.
    while (!dead.empty()) {
      const StateId d = dead.back();
      dead.pop_back();
      for (auto i = pred.offsets[d]; i < pred.offsets[d + 1]; ++i) {
        const StateId entry = pred.entries[i];
        const StateId p = entry & ~kUncontrollableEdge;
        if ((entry & kUncontrollableEdge) && alive[p]) alive[p] = 0, dead.push_back(p);
      }
    }
    if (options.prefix_closed) break;
    // A state that can no longer reach a marked state is blocking.
    std::fill(coreachable.begin(), coreachable.end(), 0);
    for (StateId s = 0; s < n; ++s)
      if (alive[s] && explorer.marked()[s]) coreachable[s] = 1, stack.push_back(s);
    while (!stack.empty()) {
      const StateId s = stack.back();
      stack.pop_back();
      for (auto i = pred.offsets[s]; i < pred.offsets[s + 1]; ++i) {
        const StateId p = pred.entries[i] & ~kUncontrollableEdge;
        if (alive[p] && !coreachable[p]) coreachable[p] = 1, stack.push_back(p);
      }
    }
    for (StateId s = 0; s < n; ++s)
      if (alive[s] && !coreachable[s]) alive[s] = 0, dead.push_back(s);
    if (dead.empty()) break;
  }

  // The survivors reachable from the initial state through survivors.
  std::vector<std::uint8_t> keep(n, 0);
  for (StateId s : explorer.initial())
    if (alive[s]) keep[s] = 1, stack.push_back(s);
  while (!stack.empty()) {
    const StateId s = stack.back();
    stack.pop_back();
    for (auto i = offsets[s]; i < offsets[s + 1]; ++i) {
      const StateId t = transitions[i].target;
      if (alive[t] && !keep[t]) keep[t] = 1, stack.push_back(t);
    }
  }
  std::string name = "supcon(";
  for (std::size_t c = 0; c < components.size(); ++c)
    name += (c == 0 ? "" : c == plants.size() ? ", " : "||") + components[c]->name();
  result.supervisor = explorer.take_automaton(name + ")", &keep, options.naming);
  return result;
}

Automaton supcon(const Automaton& plant, const Automaton& spec, const SupconOptions& options) {
  return supcon(std::vector<const Automaton*>{&plant}, std::vector<const Automaton*>{&spec},
                options).supervisor;
}

}  // namespace des
