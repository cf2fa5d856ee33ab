// Attractor ranks on BDDs (see des/symbolic/symbolic_attractor.h): the layers of the explicit
// worklist, a whole rank at a time, over the model's event clusters (one merged
// relation per set of participants and controllability). The states with an
// uncontrollable successor not ranked yet play the part of the explicit engine's
// pending counts.

#include "des/symbolic/symbolic_attractor.h"

#include <string>

#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"
#include "symbolic/symbolic_model.h"

namespace des {

namespace {

using detail::SymbolicModel;

// The least k < count with holds(k), for a predicate monotone in k that holds at count - 1.
template <class Holds>
std::size_t first_layer(std::size_t count, const Holds& holds) {
  std::size_t low = 0, high = count - 1;
  while (low < high) {
    const std::size_t mid = low + (high - low) / 2;
    if (holds(mid)) {
      high = mid;
    } else {
      low = mid + 1;
    }
  }
  return low;
}

// `states`: the loop's states, closed under its transitions; each cluster's sources lie
// within them (its events restricted to where the loop allows them). Layer k + 1 adds
// to R_k the sources of a controllable event whose successor lies in the layer just
// added, and the states with an uncontrollable event none of whose successors lies
// outside R_k (each event has one successor: the automata are deterministic).
SymbolicRanks attract(const SymbolicModel& model, const bdd& states,
                      const std::vector<SymbolicModel::Cluster>& clusters) {
  bdd waits = bddfalse;
  for (const SymbolicModel::Cluster& c : clusters)
    if (c.uncontrollable) waits |= model.preimage(states, c);
  bdd ranked = states & model.marked();
  std::vector<bdd> layers{ranked};
  bdd added = ranked;
  while (true) {
    throw_if_stop_requested();
    bdd next = bddfalse, blocked = bddfalse;
    const bdd unranked = states & !ranked;
    for (const SymbolicModel::Cluster& c : clusters) {
      if (c.uncontrollable)
        blocked |= model.preimage(unranked, c);
      else
        next |= model.preimage(added, c);
    }
    next |= waits & !blocked;
    added = next & !ranked;
    if (added == bddfalse) break;
    ranked |= added;
    layers.push_back(ranked);
  }

  SymbolicRanks result;
  const bdd initial = model.initial() & states;
  if (initial != bddfalse && (initial & ranked) != bddfalse)
    result.initial_rank = first_layer(
        layers.size(), [&](std::size_t k) { return (initial & layers[k]) != bddfalse; });
  result.reachable_states = model.count(states).decimal();
  result.ranked_states = model.count(ranked).decimal();
  result.diagram = model.export_diagram(layers, result.layers);
  result.bdd_nodes_peak = model.peak_nodes();
  return result;
}

}  // namespace

std::size_t SymbolicRanks::rank(const StateId* local_states) const {
  if (layers.empty() || !diagram.contains(layers.back(), local_states)) return kNoRank;
  return first_layer(layers.size(),
                     [&](std::size_t k) { return diagram.contains(layers[k], local_states); });
}

SymbolicRanks symbolic_attractor(const std::vector<const Automaton*>& components,
                                 const SymbolicOptions& options) {
  for (const Automaton* c : components) require_deterministic(*c, "the symbolic attractor");
  const Alphabet alphabet = union_alphabet(components);
  const SymbolicModel model(components, components.size(), alphabet, options);
  // Codes beyond a component's states exist in the encoding; only reachable states count.
  const bdd states = model.forward(model.initial(), bddtrue);
  const std::vector<bdd> sources(alphabet.size(), states);
  return attract(model, states, model.clusters(&sources));
}

SymbolicRanks symbolic_attractor(const std::vector<const Automaton*>& components,
                                 const SymbolicSupervisor& supervisor,
                                 const SymbolicOptions& options) {
  if (components.size() != supervisor.component_states.size())
    throw ModelError("symbolic attractor: the supervisor has " +
                     std::to_string(supervisor.component_states.size()) + " components, not " +
                     std::to_string(components.size()));
  for (std::size_t c = 0; c < components.size(); ++c) {
    require_deterministic(*components[c], "the symbolic attractor");
    if (components[c]->num_states() != supervisor.component_states[c])
      throw ModelError("symbolic attractor: component " + std::to_string(c) + " ('" +
                       components[c]->name() + "') has " +
                       std::to_string(components[c]->num_states()) + " states, the supervisor's " +
                       std::to_string(supervisor.component_states[c]));
  }
  const SymbolicModel model(components, supervisor.num_plants, supervisor.alphabet, options);
  std::vector<std::uint32_t> roots{supervisor.states};
  for (const SymbolicSupervisor::Guard& guard : supervisor.guards) roots.push_back(guard.root);
  const std::vector<bdd> sets = model.import_diagram(supervisor.diagram, roots);
  const bdd& states = sets[0];
  std::vector<bdd> sources(supervisor.alphabet.size(), states);
  // An unguarded controllable event is enabled wherever its participants move, as
  // GuardedSupervisor runs it.
  for (std::size_t i = 0; i < supervisor.guards.size(); ++i)
    sources[supervisor.guards[i].event] &= sets[i + 1];
  return attract(model, states, model.clusters(&sources));
}

}  // namespace des
