// Controllability check with a shortest counterexample (Ramadge & Wonham 1987), see
// des/checks/controllability.h: the product explorer stops at the first bad state.

#include "des/checks/controllability.h"

#include "des/operations/synchronous_product.h"
#include "operations/product_explorer.h"

namespace des {

Verdict is_controllable(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                        const ControllabilityOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.push_back(&supervisor);
  for (const Automaton* c : components) require_deterministic(*c, "the controllability check");
  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  explore.record_parents = true;
  explore.stop_at_first_bad = true;
  detail::ProductExplorer explorer(components, plants.size(),
                                   options.alphabet ? *options.alphabet : union_alphabet(components),
                                   explore);
  explorer.run();
  Verdict verdict;
  if (explorer.num_bad() == 0) return verdict;
  const auto [state, event] = explorer.first_bad();
  verdict.holds = false;
  for (EventId e : explorer.path_to(state))
    verdict.witness.push_back(explorer.alphabet()[e].name);
  const std::string& name = explorer.alphabet()[event].name;
  verdict.witness.push_back(name);
  verdict.explanation = "after the string before it, the plant can execute the uncontrollable event '" +
                        name + "' but the supervisor disables it";
  return verdict;
}

}  // namespace des
