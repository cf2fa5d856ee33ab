// Accessible, coaccessible and trim parts (Cassandras & Lafortune 2.3.1), see
// des/operations/trim.h: worklist reachability forward and over a reverse CSR, O(n + m).

#include "des/operations/trim.h"

namespace des {

std::vector<std::uint8_t> accessible_states(const Automaton& automaton) {
  std::vector<std::uint8_t> seen(automaton.num_states(), 0);
  std::vector<StateId> stack;
  for (StateId s : automaton.initial_states())
    if (!seen[s]) seen[s] = 1, stack.push_back(s);
  while (!stack.empty()) {
    StateId s = stack.back();
    stack.pop_back();
    for (const Transition& t : automaton.transitions_from(s))
      if (!seen[t.target]) seen[t.target] = 1, stack.push_back(t.target);
  }
  return seen;
}

std::vector<std::uint8_t> coaccessible_states(const Automaton& automaton) {
  const ReverseIndex reverse = reverse_index(automaton);
  std::vector<std::uint8_t> seen(automaton.num_states(), 0);
  std::vector<StateId> stack;
  for (StateId s = 0; s < automaton.num_states(); ++s)
    if (automaton.is_marked(s)) seen[s] = 1, stack.push_back(s);
  while (!stack.empty()) {
    StateId s = stack.back();
    stack.pop_back();
    for (auto i = reverse.offsets[s]; i < reverse.offsets[s + 1]; ++i)
      if (StateId p = reverse.sources[i]; !seen[p]) seen[p] = 1, stack.push_back(p);
  }
  return seen;
}

Automaton restrict_to(const Automaton& automaton, const std::vector<std::uint8_t>& keep) {
  const StateId n = automaton.num_states();
  std::vector<StateId> renumber(n, kNoState);
  StateId kept = 0;
  for (StateId s = 0; s < n; ++s)
    if (keep[s]) renumber[s] = kept++;
  std::vector<std::uint64_t> offsets(static_cast<std::size_t>(kept) + 1, 0);
  std::vector<Transition> transitions;
  std::vector<std::uint8_t> marked(kept, 0);
  std::vector<std::string> names;
  if (automaton.has_state_names()) names.reserve(kept);
  for (StateId s = 0; s < n; ++s) {
    if (!keep[s]) continue;
    const StateId r = renumber[s];
    for (const Transition& t : automaton.transitions_from(s))
      if (keep[t.target]) transitions.push_back({t.event, renumber[t.target]});
    offsets[r + 1] = transitions.size();
    marked[r] = automaton.marked()[s];
    if (automaton.has_state_names()) names.push_back(automaton.state_names()[s]);
  }
  std::vector<StateId> initial;
  for (StateId s : automaton.initial_states())
    if (keep[s]) initial.push_back(renumber[s]);
  return Automaton(automaton.name(), automaton.alphabet(), kept, std::move(offsets),
                   std::move(transitions), std::move(initial), std::move(marked),
                   std::move(names));
}

Automaton accessible(const Automaton& automaton) {
  return restrict_to(automaton, accessible_states(automaton));
}

Automaton coaccessible(const Automaton& automaton) {
  return restrict_to(automaton, coaccessible_states(automaton));
}

Automaton trim(const Automaton& automaton) {
  std::vector<std::uint8_t> keep = accessible_states(automaton);
  const std::vector<std::uint8_t> coreach = coaccessible_states(automaton);
  for (std::size_t s = 0; s < keep.size(); ++s) keep[s] &= coreach[s];
  return restrict_to(automaton, keep);
}

}  // namespace des
