// The synchronous product as per-event BDD relations, and reachability over them (see
// symbolic_model.h).

#include "symbolic/symbolic_model.h"

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>

#include "des/support/error.h"
#include "des/support/interrupt.h"

namespace des::detail {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

}  // namespace

SymbolicModel::Pairs::~Pairs() {
  for (bddPair* pair : pairs) bdd_freepair(pair);
}

SymbolicModel::SymbolicModel(std::vector<const Automaton*> components, std::size_t num_plants,
                             const Alphabet& alphabet, const SymbolicOptions& options)
    : components_(std::move(components)),
      num_plants_(num_plants),
      alphabet_(alphabet),
      options_(options),
      encoding_(components_, alphabet_, options.order),
      session_(encoding_.num_variables(), options.max_nodes) {
  if (options_.reorder) {
    // Sifting moves whole components; a bit's current and next variables stay adjacent.
    for (std::size_t c = 0; c < components_.size(); ++c) {
      const unsigned bits = encoding_.bits(c);
      if (bits == 0) continue;
      for (unsigned b = 0; b < bits; ++b) {
        const int v = encoding_.current_variable(c, b);
        bdd_intaddvarblock(v, v + 1, BDD_REORDER_FIXED);
      }
      bdd_intaddvarblock(encoding_.current_variable(c, 0),
                         encoding_.current_variable(c, bits - 1) + 1, BDD_REORDER_FREE);
    }
    bdd_autoreorder(BDD_REORDER_SIFT);
  }
  initial_ = bddtrue;
  marked_ = bddtrue;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Automaton& a = *components_[c];
    initial_ &= a.initial_states().empty() ? bddfalse : local_state(c, a.initial_state(), false);
    bdd marked = bddfalse;
    for (StateId s = 0; s < a.num_states(); ++s)
      if (a.is_marked(s)) marked |= local_state(c, s, false);
    marked_ &= marked;
  }
  build_relations(event_participants(components_, alphabet_));
}

bdd SymbolicModel::local_state(std::size_t component, StateId state, bool next) const {
  // Built from the least significant bit up, so that every AND adds one node on top.
  bdd r = bddtrue;
  const unsigned bits = encoding_.bits(component);
  for (unsigned b = bits; b-- > 0;) {
    const int v = encoding_.current_variable(component, b) + (next ? 1 : 0);
    const bool one = (state >> (bits - 1 - b)) & 1u;
    r &= one ? bdd_ithvarpp(v) : bdd_nithvarpp(v);
  }
  return r;
}

bdd SymbolicModel::state(const std::vector<StateId>& local_states) const {
  bdd r = bddtrue;
  for (std::size_t c = 0; c < components_.size(); ++c) r &= local_state(c, local_states[c], false);
  return r;
}

namespace {

// The union of `terms` in a balanced tree of pairwise unions.
bdd balanced_union(std::vector<bdd> terms) {
  if (terms.empty()) return bddfalse;
  for (std::size_t width = 1; width < terms.size(); width *= 2)
    for (std::size_t i = 0; i + width < terms.size(); i += 2 * width) terms[i] |= terms[i + width];
  return terms[0];
}

}  // namespace

bdd SymbolicModel::patterns(std::vector<ForbiddenStates> patterns) const {
  for (ForbiddenStates& p : patterns) std::sort(p.begin(), p.end());
  // Sorting by components first, then states, makes each group of one component list,
  // and each run of one prefix within it, contiguous.
  const auto components_less = [](const ForbiddenStates& a, const ForbiddenStates& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                        [](const auto& x, const auto& y) { return x.first < y.first; });
  };
  std::sort(patterns.begin(), patterns.end(), [&](const ForbiddenStates& a, const ForbiddenStates& b) {
    if (components_less(a, b)) return true;
    if (components_less(b, a)) return false;
    return a < b;
  });
  // The union of patterns [lo, hi), which agree on their first `depth` pairs.
  const std::function<bdd(std::size_t, std::size_t, std::size_t)> group =
      [&](std::size_t lo, std::size_t hi, std::size_t depth) -> bdd {
    if (depth == patterns[lo].size()) return bddtrue;  // the group's patterns have one length
    std::vector<bdd> terms;
    std::size_t run = lo;
    while (run < hi) {
      std::size_t end = run + 1;
      while (end < hi && patterns[end][depth] == patterns[run][depth]) ++end;
      const auto& [component, local] = patterns[run][depth];
      terms.push_back(local_state(component, local, false) & group(run, end, depth + 1));
      run = end;
    }
    return balanced_union(std::move(terms));
  };
  std::vector<bdd> groups;
  for (std::size_t lo = 0; lo < patterns.size();) {
    std::size_t hi = lo + 1;
    while (hi < patterns.size() && !components_less(patterns[lo], patterns[hi])) ++hi;
    groups.push_back(group(lo, hi, 0));
    lo = hi;
  }
  return balanced_union(std::move(groups));
}

void SymbolicModel::build_relations(const std::vector<std::vector<std::size_t>>& participants) {
  // Each component's transitions bucketed by its local event, once.
  std::vector<std::vector<std::vector<std::pair<StateId, StateId>>>> by_event(components_.size());
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const Automaton& a = *components_[c];
    by_event[c].resize(a.alphabet().size());
    for (StateId s = 0; s < a.num_states(); ++s)
      for (const Transition& t : a.transitions_from(s)) by_event[c][t.event].emplace_back(s, t.target);
  }
  std::vector<std::size_t> position(components_.size());
  for (std::size_t i = 0; i < encoding_.order().size(); ++i) position[encoding_.order()[i]] = i;

  relation_of_.assign(alphabet_.size(), kNone);
  blocking_uncontrollable_ = bddfalse;
  for (EventId g = 0; g < alphabet_.size(); ++g) {
    if (participants[g].empty()) continue;
    Relation r;
    r.event = g;
    r.uncontrollable = !alphabet_[g].controllable();
    r.transitions = bddtrue;
    r.enabled = bddtrue;
    r.current = bddtrue;
    r.next = bddtrue;
    r.to_current = bdd_newpair();
    pairs_.pairs.push_back(r.to_current);
    r.to_next = bdd_newpair();
    pairs_.pairs.push_back(r.to_next);
    r.top = kNone;
    bdd plant_allows = bddtrue, spec_allows = bddtrue;
    bool spec_participates = false;
    for (std::size_t c : participants[g]) {
      r.top = std::min(r.top, position[c]);
      bdd next_bits = bddtrue;
      for (unsigned b = 0; b < encoding_.bits(c); ++b) {
        const int v = encoding_.current_variable(c, b);
        r.current &= bdd_ithvarpp(v);
        next_bits &= bdd_ithvarpp(v + 1);
        bdd_setpair(r.to_current, v + 1, v);
        bdd_setpair(r.to_next, v, v + 1);
      }
      r.next &= next_bits;
      const EventId local = components_[c]->alphabet().find(alphabet_[g].name);
      bdd moves = bddfalse;
      for (const auto& [source, target] : by_event[c][local])
        moves |= local_state(c, source, false) & local_state(c, target, true);
      const bdd can_move = bdd_exist(moves, next_bits);
      r.transitions &= moves;
      r.enabled &= can_move;
      if (c < num_plants_) {
        plant_allows &= can_move;
      } else {
        spec_allows &= can_move;
        spec_participates = true;
      }
    }
    if (r.uncontrollable && spec_participates) {
      const bdd blocked = plant_allows & !spec_allows;
      if (blocked != bddfalse) {
        blocks_.emplace_back(g, blocked);
        blocking_uncontrollable_ |= blocked;
      }
    }
    relation_of_[g] = relations_.size();
    relations_.push_back(std::move(r));
  }
  participants_ = participants;
  clusters_ = clusters();
  // Chaining from the bottom of the order up: a cluster low in the order changes only
  // the bottom of the BDD, which is cheap, before those above it see the result.
  chain_.resize(clusters_.size());
  for (std::size_t i = 0; i < chain_.size(); ++i) chain_[i] = i;
  std::stable_sort(chain_.begin(), chain_.end(), [&](std::size_t a, std::size_t b) {
    return relations_[clusters_[a].representative].top > relations_[clusters_[b].representative].top;
  });
}

std::vector<SymbolicModel::Cluster> SymbolicModel::clusters(const std::vector<bdd>* restrict_sources) const {
  std::vector<Cluster> result;
  std::map<std::pair<std::vector<std::size_t>, bool>, std::size_t> index;
  for (std::size_t i = 0; i < relations_.size(); ++i) {
    const Relation& r = relations_[i];
    const bdd moves = restrict_sources ? r.transitions & (*restrict_sources)[r.event] : r.transitions;
    const auto [at, added] = index.emplace(std::make_pair(participants_[r.event], r.uncontrollable), result.size());
    if (added)
      result.push_back({r.uncontrollable, moves, i});
    else
      result[at->second].transitions |= moves;
  }
  return result;
}

bdd SymbolicModel::image(const bdd& states, const Cluster& cluster) const {
  const Relation& r = relations_[cluster.representative];
  return bdd_replace(bdd_relprod(states, cluster.transitions, r.current), r.to_current);
}

bdd SymbolicModel::preimage(const bdd& states, const Cluster& cluster) const {
  const Relation& r = relations_[cluster.representative];
  return bdd_relprod(bdd_replace(states, r.to_next), cluster.transitions, r.next);
}

bdd SymbolicModel::blocks(EventId g) const {
  for (const auto& [event, states] : blocks_)
    if (event == g) return states;
  return bddfalse;
}

bdd SymbolicModel::enabled(EventId g) const {
  return relation_of_[g] == kNone ? bddfalse : relations_[relation_of_[g]].enabled;
}

bdd SymbolicModel::image(const bdd& states, EventId g) const {
  if (relation_of_[g] == kNone) return bddfalse;
  const Relation& r = relations_[relation_of_[g]];
  return bdd_replace(bdd_relprod(states, r.transitions, r.current), r.to_current);
}

bdd SymbolicModel::preimage(const bdd& states, EventId g) const {
  if (relation_of_[g] == kNone) return bddfalse;
  const Relation& r = relations_[relation_of_[g]];
  return bdd_relprod(bdd_replace(states, r.to_next), r.transitions, r.next);
}

bdd SymbolicModel::reach(const bdd& from, const bdd& restrict_to, bool backward,
                         bool only_uncontrollable) const {
  const auto step = [&](const bdd& states, const Cluster& r) {
    return backward ? preimage(states, r) & restrict_to : image(states & restrict_to, r);
  };
  bdd reached = from, frontier = from;
  std::size_t sweep = 0;
  while (frontier != bddfalse) {
    throw_if_stop_requested();
    if (options_.schedule == ImageSchedule::breadth_first) {
      bdd found = bddfalse;
      for (const Cluster& r : clusters_)
        if (!only_uncontrollable || r.uncontrollable) found |= step(frontier, r);
      frontier = found & !reached;
      reached |= frontier;
    } else {
      // Sweeps alternate up and down the order: a change that flows along the order in
      // either direction crosses it in one sweep.
      bdd added = bddfalse;
      for (std::size_t j = 0; j < chain_.size(); ++j) {
        const Cluster& r = clusters_[chain_[sweep % 2 == 0 ? j : chain_.size() - 1 - j]];
        if (only_uncontrollable && !r.uncontrollable) continue;
        const bdd found = step(frontier, r) & !reached;
        if (found == bddfalse) continue;
        reached |= found;
        frontier |= found;
        added |= found;
      }
      frontier = added;
      ++sweep;
    }
  }
  return reached;
}

bdd SymbolicModel::forward(const bdd& from, const bdd& expand) const {
  return reach(from, expand, false, false);
}

bdd SymbolicModel::backward(const bdd& to, const bdd& within, bool uncontrollable_only) const {
  return reach(to & within, within, true, uncontrollable_only);
}

std::optional<SymbolicModel::Path> SymbolicModel::shortest_path(const bdd& from, const bdd& expand,
                                                                const bdd& target) const {
  std::vector<bdd> layers{from};
  bdd reached = from;
  while ((layers.back() & target) == bddfalse) {
    bdd found = bddfalse;
    for (const Cluster& r : clusters_) found |= image(layers.back() & expand, r);
    found &= !reached;
    if (found == bddfalse) return std::nullopt;
    reached |= found;
    layers.push_back(found);
  }
  Path path;
  path.end = pick(layers.back() & target);
  bdd at = state(path.end);
  for (std::size_t j = layers.size() - 1; j-- > 0;) {
    for (const Relation& r : relations_) {
      const bdd before = preimage(at, r.event) & layers[j] & expand;
      if (before == bddfalse) continue;
      path.events.push_back(r.event);
      at = state(pick(before));
      break;
    }
  }
  std::reverse(path.events.begin(), path.events.end());
  return path;
}

std::vector<StateId> SymbolicModel::pick(const bdd& states) const {
  std::vector<StateId> local(components_.size(), 0);
  int node = states.id();
  while (node > 1) {
    const int v = bdd_var(node);
    const std::size_t c = encoding_.component_of(v);
    const int high = bdd_high(node);
    if (high != 0) {
      local[c] |= StateId{1} << (encoding_.bits(c) - 1 - encoding_.bit_of(v));
      node = high;
    } else {
      node = bdd_low(node);
    }
  }
  return local;
}

DecisionDiagram SymbolicModel::export_diagram(const std::vector<bdd>& roots,
                                              std::vector<std::uint32_t>& ids) const {
  DecisionDiagram diagram;
  // The current-state variables in the order in force, top first.
  std::vector<int> variables;
  for (int v = 0; v < encoding_.num_variables(); v += 2) variables.push_back(v);
  std::sort(variables.begin(), variables.end(),
            [](int a, int b) { return bdd_var2level(a) < bdd_var2level(b); });
  std::vector<std::uint32_t> index(static_cast<std::size_t>(encoding_.num_variables()), 0);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const int v = variables[i];
    const std::size_t c = encoding_.component_of(v);
    diagram.variables.push_back({c, encoding_.bits(c) - 1 - encoding_.bit_of(v)});
    index[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(i);
  }
  std::unordered_map<int, std::uint32_t> id_of{{0, DecisionDiagram::kFalse}, {1, DecisionDiagram::kTrue}};
  const auto visit = [&](const auto& self, int node) -> std::uint32_t {
    if (auto it = id_of.find(node); it != id_of.end()) return it->second;
    const std::uint32_t low = self(self, bdd_low(node)), high = self(self, bdd_high(node));
    diagram.nodes.push_back({index[static_cast<std::size_t>(bdd_var(node))], low, high});
    const auto id = static_cast<std::uint32_t>(diagram.nodes.size() + 1);
    id_of.emplace(node, id);
    return id;
  };
  ids.clear();
  for (const bdd& root : roots) ids.push_back(visit(visit, root.id()));
  return diagram;
}

std::vector<bdd> SymbolicModel::import_diagram(const DecisionDiagram& diagram,
                                               const std::vector<std::uint32_t>& roots) const {
  std::vector<bdd> variables;
  for (const DecisionDiagram::Variable& v : diagram.variables) {
    if (v.component >= components_.size() || v.bit >= encoding_.bits(v.component))
      throw ModelError("decision diagram: bit " + std::to_string(v.bit) + " of component " +
                       std::to_string(v.component) + " is not one of the model's state bits");
    // The diagram counts bits from the least significant, the encoding from the most.
    const unsigned bit = encoding_.bits(v.component) - 1 - v.bit;
    variables.push_back(bdd_ithvarpp(encoding_.current_variable(v.component, bit)));
  }
  // Children come before their parents, so one pass in node order builds every node.
  std::vector<bdd> node{bddfalse, bddtrue};
  node.reserve(diagram.nodes.size() + 2);
  for (const DecisionDiagram::Node& n : diagram.nodes) {
    if (n.variable >= variables.size() || n.low >= node.size() || n.high >= node.size())
      throw ModelError("decision diagram: node " + std::to_string(node.size()) +
                       " refers to a variable or node that does not precede it");
    node.push_back(bdd_ite(variables[n.variable], node[n.high], node[n.low]));
  }
  std::vector<bdd> sets;
  for (std::uint32_t root : roots) {
    if (root >= node.size()) throw ModelError("decision diagram: no node " + std::to_string(root));
    sets.push_back(node[root]);
  }
  return sets;
}

}  // namespace des::detail
