// Nonblocking and nonconflicting checks with a shortest witness (Wonham 3.4), see
// des/checks/nonblocking.h: product exploration, then one backward sweep, O(n + m).

#include "des/checks/nonblocking.h"

#include <algorithm>

#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"

namespace des {

Verdict is_nonblocking(const Automaton& automaton) {
  const StateId n = automaton.num_states();
  const std::vector<std::uint8_t> coreachable = coaccessible_states(automaton);
  std::vector<StateId> parent(n, kNoState);
  std::vector<EventId> via(n, Alphabet::kNoEvent);
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<StateId> queue;
  for (StateId s : automaton.initial_states())
    if (!seen[s]) seen[s] = 1, queue.push_back(s);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId s = queue[head];
    if (!coreachable[s]) {
      Verdict verdict;
      verdict.holds = false;
      for (StateId at = s; parent[at] != kNoState; at = parent[at])
        verdict.witness.push_back(automaton.alphabet()[via[at]].name);
      std::reverse(verdict.witness.begin(), verdict.witness.end());
      verdict.explanation = "the string leads to state '" + automaton.state_label(s) +
                            "', from which no marked state can be reached";
      return verdict;
    }
    for (const Transition& t : automaton.transitions_from(s))
      if (!seen[t.target]) {
        seen[t.target] = 1;
        parent[t.target] = s;
        via[t.target] = t.event;
        queue.push_back(t.target);
      }
  }
  return {};
}

Verdict is_nonconflicting(const std::vector<const Automaton*>& components,
                          std::size_t max_states) {
  ProductOptions options;
  options.max_states = max_states;
  return is_nonblocking(synchronous_product(components, options));
}

}  // namespace des
