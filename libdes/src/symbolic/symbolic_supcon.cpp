// Supremal controllable and nonblocking supervisor on BDDs (see des/symbolic/symbolic_supcon.h):
// the explicit engine's fixpoint, on sets of composed states.

#include "des/symbolic/symbolic_supcon.h"

#include <algorithm>
#include <stdexcept>

#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"
#include "des/synthesis/supervisor.h"
#include "symbolic/symbolic_model.h"

namespace des {

namespace {

using detail::BigCount;
using detail::SymbolicModel;

// The supervisor's states breadth-first from the initial state, one guarded step per
// event, each new tuple interned in the one id index: O(states * events * bits).
Automaton enumerate(const std::vector<const Automaton*>& components,
                    const SymbolicSupervisor& supervisor, StateId num_states, StateNaming naming,
                    std::string name) {
  constexpr std::size_t kNamingLimit = 100000;
  const std::size_t k = components.size();
  GuardedSupervisor run(components, supervisor);
  std::vector<StateId> tuples;  // k local states per state, in discovery order
  StateId found = 0;
  detail::IdIndex index;
  const auto tuple_of = [&](StateId s) { return tuples.begin() + std::ptrdiff_t{s} * std::ptrdiff_t(k); };
  const auto intern = [&](const std::vector<StateId>& tuple) {
    std::uint64_t hash = detail::kHashSeed;
    for (StateId local : tuple) hash = detail::mix64(hash + local);
    const auto [id, added] = index.insert(hash, found, [&](std::uint32_t other) {
      return std::equal(tuple.begin(), tuple.end(), tuple_of(other));
    });
    if (added) {
      if (found == num_states) throw std::logic_error("symbolic supcon: more states than counted");
      tuples.insert(tuples.end(), tuple.begin(), tuple.end());
      ++found;
    }
    return id;
  };
  RowBuilder rows(std::move(name), supervisor.alphabet.size(), num_states);
  intern(run.local_states());
  rows.add_initial(0);
  std::vector<StateId> here(k);
  for (StateId s = 0; s < found; ++s) {
    here.assign(tuple_of(s), tuple_of(s) + std::ptrdiff_t(k));
    run.set_local_states(here);
    rows.set_marked(s, run.is_marked());
    for (EventId g = 0; g < supervisor.alphabet.size(); ++g) {
      if (!run.is_enabled(g)) continue;
      run.step(g);
      rows.add(s, g, intern(run.local_states()));
      run.set_local_states(here);
    }
  }
  if (found != num_states) throw std::logic_error("symbolic supcon: fewer states than counted");
  if (naming == StateNaming::always || (naming == StateNaming::automatic && num_states <= kNamingLimit)) {
    std::vector<std::string> names;
    for (StateId s = 0; s < num_states; ++s) names.push_back(tuple_name(components, tuples.data() + std::size_t{s} * k));
    rows.set_state_names(std::move(names));
  }
  return std::move(rows).build(supervisor.alphabet);
}

std::string decimal(const BigCount& count) { return count.decimal(); }

}  // namespace

SymbolicSupconResult symbolic_supcon(const std::vector<const Automaton*>& plants,
                                     const std::vector<const Automaton*>& specs,
                                     const SymbolicSupconOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.insert(components.end(), specs.begin(), specs.end());
  for (const Automaton* c : components) require_deterministic(*c, "supcon");
  const Alphabet alphabet = options.alphabet ? *options.alphabet : union_alphabet(components);
  require_plant_patterns(options.forbidden, plants);

  SymbolicModel model(components, plants.size(), alphabet, options.engine);
  SymbolicSupconResult result;
  SymbolicSupconStats& stats = result.stats;
  stats.bdd_vars = static_cast<std::size_t>(model.encoding().num_variables());
  stats.order = model.encoding().order();
  stats.order_span = model.encoding().span();

  bdd bad = model.blocking_uncontrollable() | model.patterns(options.forbidden);
  // The reachable product as the explicit engine explores it: bad states are found but
  // not expanded.
  const bdd reachable = model.forward(model.initial(), !bad);
  bad &= reachable;
  stats.product_states = decimal(model.count(reachable));
  stats.bad_states = decimal(model.count(bad));
  BigCount product_transitions;
  for (EventId g = 0; g < alphabet.size(); ++g)
    product_transitions += model.count(reachable & !bad & model.enabled(g));
  stats.product_transitions = decimal(product_transitions);

  bdd good = reachable & !bad;
  while (true) {
    ++stats.rounds;
    bad = model.backward(bad, reachable, true);
    good = reachable & !bad;
    if (options.prefix_closed) break;
    const bdd coreachable = model.backward(model.marked() & good, good, false);
    const bdd blocking = good & !coreachable;
    if (blocking == bddfalse) break;
    bad |= blocking;
  }
  const bdd start = model.initial() & good;
  const bdd states = start == bddfalse ? bddfalse : model.forward(start, good) & good;
  result.empty = states == bddfalse;

  // Guards: exact where the event is possible in a supervisor state, simplified over the
  // rest, whichever is smaller.
  std::vector<bdd> roots{states};
  std::vector<EventId> guarded;
  BigCount transitions;
  for (EventId g = 0; g < alphabet.size(); ++g) {
    if (!model.has_participants(g)) continue;
    const bdd possible = states & model.enabled(g);
    const bdd allowed = possible & model.preimage(states, g);
    transitions += model.count(allowed);
    if (!alphabet[g].controllable()) continue;
    const bdd simplified = bdd_simplify(allowed, possible);
    roots.push_back(bdd_nodecount(simplified) < bdd_nodecount(allowed) ? simplified : allowed);
    guarded.push_back(g);
  }
  const BigCount supervisor_states = model.count(states);
  stats.states = decimal(supervisor_states);
  stats.transitions = decimal(transitions);
  stats.marked = decimal(model.count(states & model.marked()));

  SymbolicSupervisor& supervisor = result.supervisor;
  for (const Automaton* c : components) {
    supervisor.component_names.push_back(c->name());
    supervisor.component_states.push_back(c->num_states());
  }
  supervisor.num_plants = plants.size();
  supervisor.alphabet = alphabet;
  std::vector<std::uint32_t> ids;
  supervisor.diagram = model.export_diagram(roots, ids);
  supervisor.states = ids[0];
  for (std::size_t i = 0; i < guarded.size(); ++i) supervisor.guards.push_back({guarded[i], ids[i + 1]});
  stats.guard_nodes = supervisor.diagram.nodes.size();
  stats.bdd_nodes_peak = model.peak_nodes();

  const double small_states = supervisor_states.small_value();
  if (options.explicit_states > 0 && small_states >= 0 &&
      small_states <= static_cast<double>(options.explicit_states)) {
    std::string name = "supcon(";
    for (std::size_t c = 0; c < components.size(); ++c)
      name += (c == 0 ? "" : c == plants.size() ? ", " : "||") + components[c]->name();
    name += ")";
    result.explicit_supervisor =
        result.empty ? RowBuilder(name, alphabet.size(), 0).build(alphabet)
                     : enumerate(components, supervisor, static_cast<StateId>(small_states),
                                 options.naming, name);
  }
  return result;
}

SymbolicProductSize symbolic_product_size(const std::vector<const Automaton*>& components,
                                          const SymbolicOptions& options) {
  for (const Automaton* c : components) require_deterministic(*c, "the product size");
  const Alphabet alphabet = union_alphabet(components);
  const SymbolicModel model(components, components.size(), alphabet, options);
  const bdd reachable = model.forward(model.initial(), bddtrue);
  BigCount transitions;
  for (EventId g = 0; g < alphabet.size(); ++g) transitions += model.count(reachable & model.enabled(g));
  return {model.count(reachable).decimal(), transitions.decimal()};
}

}  // namespace des
