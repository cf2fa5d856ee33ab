// Local modular synthesis (de Queiroz & Cury 2000), see des/synthesis/modular_synthesis.h: one
// supcon per specification over its local plant, independent of each other, so they run
// in parallel. O(sum of the local products).

#include "des/synthesis/modular_synthesis.h"

#include <unordered_set>

#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/parallel_for.h"

namespace des {

std::vector<LocalSupervisor> modular_supcon(const std::vector<const Automaton*>& plants,
                                            const std::vector<const Automaton*>& specs,
                                            const ModularOptions& options) {
  std::vector<const Automaton*> all(plants);
  all.insert(all.end(), specs.begin(), specs.end());
  const Alphabet global = options.alphabet ? *options.alphabet : union_alphabet(all);

  std::vector<LocalSupervisor> locals(specs.size());
  for (std::size_t s = 0; s < specs.size(); ++s) {
    const Alphabet& spec_events = specs[s]->alphabet();
    locals[s].spec = s;
    for (std::size_t p = 0; p < plants.size(); ++p)
      for (EventId e = 0; e < spec_events.size(); ++e)
        if (plants[p]->alphabet().find(spec_events[e].name) != Alphabet::kNoEvent) {
          locals[s].plants.push_back(p);
          break;
        }
    if (locals[s].plants.empty())
      throw ModelError("specification '" + specs[s]->name() +
                       "' shares no event with any plant component");
  }

  parallel_for(specs.size(), options.threads, [&](unsigned, std::size_t s) {
    LocalSupervisor& local = locals[s];
    std::vector<const Automaton*> local_plant, local_components;
    for (std::size_t p : local.plants) local_plant.push_back(plants[p]);
    local_components = local_plant;
    local_components.push_back(specs[s]);
    // The local supervisor must not mention events outside its local problem: it would
    // block them in the modular closed loop. Controllability still comes from the whole.
    Alphabet alphabet = union_alphabet(local_components);
    for (EventId e = 0; e < alphabet.size(); ++e)
      alphabet[e].control = global[global.find(alphabet[e].name)].control;
    SupconOptions supcon_options;
    supcon_options.prefix_closed = options.prefix_closed;
    supcon_options.max_states = options.max_states;
    supcon_options.naming = options.naming;
    supcon_options.alphabet = &alphabet;
    SupconResult result = supcon(local_plant, {specs[s]}, supcon_options);
    local.supervisor = std::move(result.supervisor);
    local.supervisor.set_name(specs[s]->name());
    local.stats = result.stats;
  });
  return locals;
}

}  // namespace des
