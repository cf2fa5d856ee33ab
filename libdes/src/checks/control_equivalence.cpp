// Control equivalence by language comparison of the two closed loops, see
// des/checks/control_equivalence.h.

#include "des/checks/control_equivalence.h"

#include <string>

#include "des/checks/language.h"
#include "des/operations/synchronous_product.h"

namespace des {

namespace {

Automaton closed_loop(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                      const char* fallback, std::size_t max_states) {
  std::vector<const Automaton*> components(plants);
  components.push_back(&supervisor);
  ProductOptions options;
  options.max_states = max_states;
  options.naming = StateNaming::never;
  Automaton loop = synchronous_product(components, options);
  // The verdict names the closed loops it compares.
  loop.set_name("plant x " + (supervisor.name().empty() ? std::string(fallback) : supervisor.name()));
  return loop;
}

}  // namespace

Verdict control_equivalent(const std::vector<const Automaton*>& plants,
                           const Automaton& supervisor, const Automaton& reduced,
                           std::size_t max_states) {
  const Automaton a = closed_loop(plants, supervisor, "supervisor", max_states);
  Automaton b = closed_loop(plants, reduced, "reduced", max_states);
  if (b.name() == a.name()) b.set_name(b.name() + " (reduced)");
  LanguageOptions options;
  options.max_states = max_states;
  return languages_equal(a, b, options);
}

}  // namespace des
