// Controllability and nonconflict on BDDs with shortest witnesses (see
// des/symbolic/symbolic_checks.h).

#include "des/symbolic/symbolic_checks.h"

#include "des/operations/synchronous_product.h"
#include "symbolic/symbolic_model.h"

namespace des {

namespace {

void write_witness(const detail::SymbolicModel& model, const std::vector<EventId>& events,
                   Verdict& verdict) {
  for (EventId e : events) verdict.witness.push_back(model.alphabet()[e].name);
}

}  // namespace

Verdict symbolic_is_controllable(const std::vector<const Automaton*>& plants,
                                 const Automaton& supervisor,
                                 const ControllabilityOptions& options,
                                 const SymbolicOptions& engine) {
  std::vector<const Automaton*> components(plants);
  components.push_back(&supervisor);
  for (const Automaton* c : components) require_deterministic(*c, "the controllability check");
  const detail::SymbolicModel model(components, plants.size(),
                                    options.alphabet ? *options.alphabet : union_alphabet(components),
                                    engine);
  Verdict verdict;
  // A shortest string to a bad state passes no other bad state, so every state may be
  // expanded.
  const std::optional<detail::SymbolicModel::Path> path =
      model.shortest_path(model.initial(), bddtrue, model.blocking_uncontrollable());
  if (!path) return verdict;
  verdict.holds = false;
  write_witness(model, path->events, verdict);
  const bdd end = model.state(path->end);
  for (EventId g = 0; g < model.alphabet().size(); ++g)
    if ((model.blocks(g) & end) != bddfalse) {
      const std::string& name = model.alphabet()[g].name;
      verdict.witness.push_back(name);
      verdict.explanation = "after the string before it, the plant can execute the uncontrollable event '" +
                            name + "' but the supervisor disables it";
      break;
    }
  return verdict;
}

Verdict symbolic_is_nonconflicting(const std::vector<const Automaton*>& components,
                                   const SymbolicOptions& engine, std::size_t* peak_nodes) {
  for (const Automaton* c : components) require_deterministic(*c, "the symbolic nonconflict check");
  const detail::SymbolicModel model(components, components.size(), union_alphabet(components), engine);
  const bdd reachable = model.forward(model.initial(), bddtrue);
  const bdd coreachable = model.backward(model.marked(), reachable, false);
  const bdd blocking = reachable & !coreachable;
  Verdict verdict;
  if (blocking == bddfalse) {
    if (peak_nodes) *peak_nodes = model.peak_nodes();
    return verdict;
  }
  const std::optional<detail::SymbolicModel::Path> path =
      model.shortest_path(model.initial(), bddtrue, blocking);
  if (peak_nodes) *peak_nodes = model.peak_nodes();
  verdict.holds = false;
  write_witness(model, path->events, verdict);
  verdict.explanation = "the string leads to state '" + tuple_name(model.components(), path->end.data()) +
                        "', from which no marked state can be reached";
  return verdict;
}

}  // namespace des
