// Supremal controllable normal and relatively observable sublanguages, see
// des/synthesis/observation_synthesis.h and docs/theory.md ("Partial observation"). Plant x spec H,
// an observer of H, then a greatest fixpoint on H x observer: controllability, the
// observation condition, nonblocking.
//
// In H x observer a string s reaches (h, B) with B the set of H states reachable by
// strings that look like s, so for every h' in B some string that looks like s reaches
// (h', B): conditions on look-alike strings are conditions on the states of one
// estimate B (its cell). Normality removes a whole cell as soon as one of its states is
// outside K̄ (strings leaving K̄ stop there: the first exit suffices, so outside states
// are not expanded). Relative observability tracks only C̄ in the estimates and cuts an
// event from a cell where some state of C̄ that the plant lets do it does not keep it
// in K̄; cuts make membership in K̄ depend on the path, so after each round the product
// is built again with K's own state in it.

#include "des/synthesis/observation_synthesis.h"

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>

#include "des/operations/determinize.h"
#include "des/operations/minimize.h"
#include "des/operations/synchronous_product.h"
#include "des/operations/trim.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"
#include "des/support/interrupt.h"

namespace des {

namespace {

void require_within(std::size_t count, std::size_t bound, const std::string& what) {
  if (bound != 0 && count > bound)
    throw ResourceLimit(what + " exceeds " + std::to_string(bound) + " states");
}

/// Pairs of ids numbered in the order they are met, found again through the id index;
/// the products below are explored breadth-first over them.
class PairNumbering {
 public:
  PairNumbering(std::size_t max_states, std::string what) : max_states_(max_states), what_(std::move(what)) {}
  /// The number of (x, y), appended when new; ResourceLimit beyond max_states (plus
  /// `reserved` states the caller adds later).
  StateId number(StateId x, StateId y, std::size_t reserved = 0) {
    const auto id = static_cast<StateId>(pairs_.size());
    const auto [found, fresh] = index_.insert(detail::mix64((std::uint64_t{x} << 32) | y), id,
                                              [&](std::uint32_t k) { return pairs_[k] == std::make_pair(x, y); });
    if (fresh) {
      pairs_.emplace_back(x, y);
      require_within(pairs_.size() + reserved, max_states_, what_);
    }
    return found;
  }
  std::size_t size() const { return pairs_.size(); }
  const std::pair<StateId, StateId>& operator[](StateId id) const { return pairs_[id]; }
  std::vector<std::pair<StateId, StateId>> take() { return std::move(pairs_); }

 private:
  std::size_t max_states_;
  std::string what_;
  std::vector<std::pair<StateId, StateId>> pairs_;
  detail::IdIndex index_;
};

Automaton compose(const std::vector<const Automaton*>& components, const std::string& name,
                  std::size_t max_states) {
  if (components.size() == 1) return *components[0];  // its own state names, not "(x)"
  if (components.empty()) {  // no specification: everything is allowed
    AutomatonBuilder builder(name);
    builder.add_initial(builder.add_state(""));
    builder.set_marked(0);
    return std::move(builder).build();
  }
  ProductOptions options;
  options.max_states = max_states;
  options.naming = StateNaming::always;
  return synchronous_product(components, options);
}

/// Plant x spec over the global events, with one absorbing state `refused` for the
/// strings the plant can execute and the specification refuses.
struct PlantSpec {
  Automaton automaton;
  StateId refused = kNoState;
  std::vector<std::uint8_t> plant_marked;
  std::vector<std::pair<StateId, StateId>> pairs;  // (plant, spec) of each other state
};

PlantSpec plant_spec(const Automaton& g, const Automaton& e, const Alphabet& alphabet,
                     std::size_t max_states) {
  const EventId events = static_cast<EventId>(alphabet.size());
  std::vector<EventId> in_g(events), in_e(events);
  for (EventId a = 0; a < events; ++a) {
    in_g[a] = g.alphabet().find(alphabet[a].name);
    in_e[a] = e.alphabet().find(alphabet[a].name);
  }
  PlantSpec h;
  PairNumbering pairs(max_states, "plant x specification");
  std::vector<Transition> row;
  std::vector<std::vector<Transition>> rows;
  if (g.initial_state() == kNoState || e.initial_state() == kNoState) return h;
  pairs.number(g.initial_state(), e.initial_state(), 1);
  bool any_refused = false;
  for (StateId s = 0; s < pairs.size(); ++s) {
    throw_if_stop_requested();
    const auto [x, y] = pairs[s];
    row.clear();
    for (EventId a = 0; a < events; ++a) {
      // A plant without the event self-loops it, and so does a specification.
      const StateId x1 = in_g[a] == Alphabet::kNoEvent ? x : g.successor(x, in_g[a]);
      if (x1 == kNoState) continue;
      const StateId y1 = in_e[a] == Alphabet::kNoEvent ? y : e.successor(y, in_e[a]);
      if (y1 == kNoState) {
        any_refused = true;
        row.push_back({a, kNoState});
      } else {
        row.push_back({a, pairs.number(x1, y1, 1)});
      }
    }
    rows.push_back(row);
  }
  h.pairs = pairs.take();
  const auto n = static_cast<StateId>(h.pairs.size());
  AutomatonBuilder builder("plant x spec", alphabet);
  builder.add_states(n + (any_refused ? 1 : 0));
  if (any_refused) h.refused = n;
  builder.add_initial(0);
  h.plant_marked.assign(std::size_t{n} + (any_refused ? 1 : 0), 0);
  for (StateId s = 0; s < n; ++s) {
    const auto [x, y] = h.pairs[s];
    h.plant_marked[s] = g.is_marked(x);
    builder.set_marked(s, g.is_marked(x) && e.is_marked(y));
    for (const Transition& t : rows[s])
      builder.add_transition(s, t.event, t.target == kNoState ? h.refused : t.target);
  }
  h.automaton = std::move(builder).build();
  return h;
}

/// H x observer: the states (h, B) reachable from the initial pair, with CSR rows in the
/// global events. A target of kNoState is a move out of the candidates, unless
/// `keep_outside` asks for such targets as states of their own (never expanded).
struct EstimateProduct {
  std::vector<std::pair<StateId, StateId>> states;  // (state of H, estimate)
  std::vector<std::uint8_t> candidate;  // its H state may be kept; the others are never expanded
  StateId size() const { return static_cast<StateId>(states.size()); }
  StateId h(StateId s) const { return states[s].first; }
  StateId estimate(StateId s) const { return states[s].second; }
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
};

EstimateProduct estimate_product(const Automaton& h, const std::vector<std::uint8_t>& candidate,
                                 const Automaton& observer, const std::vector<EventId>& to_observer,
                                 bool keep_outside, std::size_t max_states) {
  EstimateProduct p;
  PairNumbering pairs(max_states, "plant x specification x observer");
  if (observer.initial_state() == kNoState) return p;
  pairs.number(h.initial_state(), observer.initial_state());
  for (StateId s = 0; s < pairs.size(); ++s) {
    throw_if_stop_requested();
    const auto [x, estimate] = pairs[s];
    p.candidate.push_back(candidate[x]);
    if (candidate[x])
      for (const Transition& t : h.transitions_from(x)) {
        const EventId seen = to_observer[t.event];
        const StateId b = seen == Alphabet::kNoEvent ? estimate : observer.successor(estimate, seen);
        const bool leaves = b == kNoState || (!candidate[t.target] && !keep_outside);
        p.transitions.push_back({t.event, leaves ? kNoState : pairs.number(t.target, b)});
      }
    p.offsets.push_back(p.transitions.size());
  }
  p.states = pairs.take();
  return p;
}

/// The greatest fixpoint over an EstimateProduct: which states stay, which transitions
/// stay enabled and which states stay marked.
class Fixpoint {
 public:
  /// in_k[h]: the strings that reach h are in the current K̄; marked[h]: in K.
  Fixpoint(const EstimateProduct& p, const std::vector<std::uint8_t>& in_k,
           const std::vector<std::uint8_t>& marked, const std::vector<std::uint8_t>& plant_marked,
           const Alphabet& alphabet, const ObservationSynthesisOptions& options)
      : p_(p), plant_marked_(plant_marked), options_(options), n_(p.size()) {
    alive_.resize(n_);
    enabled_.assign(p.transitions.size(), 1);
    marked_.resize(n_);
    for (StateId s = 0; s < n_; ++s) {
      alive_[s] = p.candidate[s] && in_k[p.h(s)];
      marked_[s] = alive_[s] && marked[p.h(s)];
    }
    uncontrollable_.resize(alphabet.size());
    for (EventId e = 0; e < alphabet.size(); ++e) uncontrollable_[e] = !alphabet[e].controllable();
    build_predecessors();
    build_cells();
  }

  /// Normality, controllability and nonblocking to their common fixpoint; the rounds.
  std::size_t run_normal() {
    std::size_t rounds = 0;
    while (true) {
      throw_if_stop_requested();
      ++rounds;
      const std::size_t before = changes_;
      enforce_controllability();
      enforce_normality();
      enforce_controllability();
      if (!options_.prefix_closed) enforce_nonblocking();
      if (changes_ == before) return rounds;
    }
  }

  /// One pass of relative observability, decided on the membership the fixpoint started
  /// from (exact: the product tracks K̄'s own state), then controllability and
  /// nonblocking to their fixpoint. Whether anything changed.
  bool run_relative() {
    enforce_relative_observability();
    while (true) {
      throw_if_stop_requested();
      const std::size_t before = changes_;
      enforce_controllability();
      if (!options_.prefix_closed) enforce_nonblocking();
      if (changes_ == before) return changes_ != 0;
    }
  }

  bool alive(StateId s) const { return alive_[s] != 0; }
  bool marked(StateId s) const { return marked_[s] != 0; }
  /// Whether transition i stays: enabled, its target kept.
  bool keeps(std::size_t i) const {
    const StateId t = p_.transitions[i].target;
    return enabled_[i] && t != kNoState && alive_[t];
  }

 private:
  void kill(StateId s) {
    if (!alive_[s]) return;
    alive_[s] = 0;
    marked_[s] = 0;
    ++changes_;
    dead_.push_back(s);
  }

  void build_predecessors() {
    pred_offsets_.assign(std::size_t{n_} + 1, 0);
    for (const Transition& t : p_.transitions)
      if (t.target != kNoState) ++pred_offsets_[t.target + 1];
    for (StateId s = 0; s < n_; ++s) pred_offsets_[s + 1] += pred_offsets_[s];
    pred_edges_.resize(pred_offsets_[n_]);
    std::vector<std::uint64_t> fill(pred_offsets_.begin(), pred_offsets_.end() - 1);
    for (StateId s = 0; s < n_; ++s)
      for (auto i = p_.offsets[s]; i < p_.offsets[s + 1]; ++i)
        if (p_.transitions[i].target != kNoState) pred_edges_[fill[p_.transitions[i].target]++] = i;
    pred_source_.resize(p_.transitions.size());
    for (StateId s = 0; s < n_; ++s)
      for (auto i = p_.offsets[s]; i < p_.offsets[s + 1]; ++i) pred_source_[i] = s;
  }

  void build_cells() {
    StateId estimates = 0;
    for (const auto& state : p_.states) estimates = std::max(estimates, state.second + 1);
    cell_offsets_.assign(std::size_t{estimates} + 1, 0);
    for (const auto& state : p_.states) ++cell_offsets_[state.second + 1];
    for (StateId b = 0; b < estimates; ++b) cell_offsets_[b + 1] += cell_offsets_[b];
    cell_members_.resize(n_);
    std::vector<std::uint64_t> fill(cell_offsets_.begin(), cell_offsets_.end() - 1);
    for (StateId s = 0; s < n_; ++s) cell_members_[fill[p_.estimate(s)]++] = s;
  }

  // A state that some uncontrollable event takes out of K̄ is removed, and so, backwards
  // over uncontrollable edges, is every state from which that can happen.
  void enforce_controllability() {
    dead_.clear();
    for (StateId s = 0; s < n_; ++s)
      if (alive_[s])
        for (auto i = p_.offsets[s]; i < p_.offsets[s + 1]; ++i)
          if (uncontrollable_[p_.transitions[i].event] && !keeps(i)) {
            kill(s);
            break;
          }
    for (std::size_t head = 0; head < dead_.size(); ++head) {
      const StateId s = dead_[head];
      for (auto j = pred_offsets_[s]; j < pred_offsets_[s + 1]; ++j) {
        const std::uint64_t i = pred_edges_[j];
        if (uncontrollable_[p_.transitions[i].event]) kill(pred_source_[i]);
      }
    }
  }

  void enforce_normality() {
    for (std::size_t b = 0; b + 1 < cell_offsets_.size(); ++b) {
      const auto first = cell_members_.begin() + static_cast<std::ptrdiff_t>(cell_offsets_[b]);
      const auto last = cell_members_.begin() + static_cast<std::ptrdiff_t>(cell_offsets_[b + 1]);
      if (std::all_of(first, last, [&](StateId s) { return alive_[s] != 0; })) continue;
      for (auto s = first; s != last; ++s) kill(*s);
    }
  }

  void enforce_relative_observability() {
    std::vector<std::uint8_t> kept(uncontrollable_.size()), lost(uncontrollable_.size());
    std::vector<EventId> touched;
    std::vector<std::uint64_t> cut, doomed;
    std::vector<StateId> unmarked;
    for (std::size_t b = 0; b + 1 < cell_offsets_.size(); ++b) {
      touched.clear();
      bool marks = false, misses_mark = false;
      for (auto k = cell_offsets_[b]; k < cell_offsets_[b + 1]; ++k) {
        const StateId s = cell_members_[k];
        for (auto i = p_.offsets[s]; i < p_.offsets[s + 1]; ++i) {
          const EventId e = p_.transitions[i].event;
          if (!kept[e] && !lost[e]) touched.push_back(e);
          (alive_[s] && keeps(i) ? kept : lost)[e] = 1;
        }
        marks |= marked_[s] != 0;
        misses_mark |= plant_marked_[p_.h(s)] && !marked_[s];
      }
      // A string of K̄ followed by e, and one of C̄ that looks alike and after which the
      // plant can do e but K̄ cannot: e goes from the whole cell.
      for (auto k = cell_offsets_[b]; k < cell_offsets_[b + 1]; ++k) {
        const StateId s = cell_members_[k];
        if (!alive_[s]) continue;
        for (auto i = p_.offsets[s]; i < p_.offsets[s + 1]; ++i) {
          const EventId e = p_.transitions[i].event;
          if (kept[e] && lost[e]) (uncontrollable_[e] ? doomed : cut).push_back(i);
        }
        // A string of K, and one of C̄ ∩ Lm(G) that looks alike but is not in K.
        if (!options_.prefix_closed && marks && misses_mark && marked_[s]) unmarked.push_back(s);
      }
      for (EventId e : touched) kept[e] = lost[e] = 0;
    }
    // Applied only now, so that every cell was judged on the same K.
    for (std::uint64_t i : cut) enabled_[i] = 0;
    for (std::uint64_t i : doomed) kill(pred_source_[i]);
    for (StateId s : unmarked) marked_[s] = 0;
    changes_ += cut.size() + unmarked.size();
  }

  void enforce_nonblocking() {
    std::vector<std::uint8_t> coreachable(n_);
    std::vector<StateId> queue;
    for (StateId s = 0; s < n_; ++s)
      if (alive_[s] && marked_[s]) coreachable[s] = 1, queue.push_back(s);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const StateId s = queue[head];
      for (auto j = pred_offsets_[s]; j < pred_offsets_[s + 1]; ++j) {
        const std::uint64_t i = pred_edges_[j];
        const StateId source = pred_source_[i];
        if (enabled_[i] && alive_[source] && !coreachable[source])
          coreachable[source] = 1, queue.push_back(source);
      }
    }
    for (StateId s = 0; s < n_; ++s)
      if (!coreachable[s]) kill(s);
  }

  const EstimateProduct& p_;
  const std::vector<std::uint8_t>& plant_marked_;
  const ObservationSynthesisOptions& options_;
  const StateId n_;
  std::vector<std::uint8_t> alive_, enabled_, marked_, uncontrollable_;
  std::vector<std::uint64_t> pred_offsets_, pred_edges_, cell_offsets_;
  std::vector<StateId> pred_source_, cell_members_, dead_;
  std::size_t changes_ = 0;
};

/// The specification side of a relative round: E x K̂, for K̂ the current K completed by
/// a state `out` that takes every event; marked as E is, so that plant x (E x K̂) still
/// recognises C, with which states are in K̄ and which in K.
struct SpecWithK {
  Automaton automaton;
  std::vector<std::uint8_t> in_k, k_marked;
};

SpecWithK spec_with_k(const Automaton& e, const Automaton& k, const Alphabet& alphabet,
                      std::size_t max_states) {
  const EventId events = static_cast<EventId>(alphabet.size());
  std::vector<EventId> in_e(events), in_k(events);
  for (EventId a = 0; a < events; ++a) {
    in_e[a] = e.alphabet().find(alphabet[a].name);
    in_k[a] = k.alphabet().find(alphabet[a].name);
  }
  SpecWithK side;
  PairNumbering pairs(max_states, "specification x supervisor");  // (E state, K state or kNoState: out)
  AutomatonBuilder builder(e.name(), alphabet);
  std::vector<std::tuple<StateId, EventId, StateId>> transitions;
  if (e.initial_state() != kNoState) pairs.number(e.initial_state(), k.initial_state());
  for (StateId s = 0; s < pairs.size(); ++s) {
    const auto [x, y] = pairs[s];
    for (EventId a = 0; a < events; ++a) {
      const StateId x1 = in_e[a] == Alphabet::kNoEvent ? x : e.successor(x, in_e[a]);
      if (x1 == kNoState) continue;
      const StateId y1 = y == kNoState || in_k[a] == Alphabet::kNoEvent ? y : k.successor(y, in_k[a]);
      transitions.emplace_back(s, a, pairs.number(x1, y1));
    }
  }
  for (const auto& [x, y] : pairs.take()) {
    const StateId id = builder.add_state(e.state_label(x) + "/" + (y == kNoState ? "out" : std::to_string(y)));
    builder.set_marked(id, e.is_marked(x));
    side.in_k.push_back(y != kNoState);
    side.k_marked.push_back(y != kNoState && k.is_marked(y));
  }
  if (builder.num_states() > 0) builder.add_initial(0);
  for (const auto& [from, a, to] : transitions) builder.add_transition(from, a, to);
  side.automaton = std::move(builder).build();
  return side;
}

struct Round {
  Automaton kept;
  bool changed = false;
};

/// One synthesis round on plant x `spec` x observer: the whole fixpoint for normality,
/// one relative pass and its consequences for relative observability. With `side`, the
/// current K is the spec's K component; else K = C. Sizes go into `stats`.
Round synthesis_round(const Automaton& g, const Automaton& spec, const SpecWithK* side,
                      const Alphabet& alphabet, const ObservationSynthesisOptions& options,
                      const std::string& name, ObservationSynthesisStats& stats) {
  Round round;
  round.kept = AutomatonBuilder(name, alphabet).build();
  const PlantSpec h = plant_spec(g, spec, alphabet, options.max_states);
  const StateId nh = h.automaton.num_states();
  stats.product_states = std::max<std::size_t>(stats.product_states, nh);
  if (nh == 0) return round;

  // Candidates: the states of C̄, those that may stay. The observer tracks them all for
  // relative observability, and for normality every state of L(G), the others absorbing.
  std::vector<std::uint8_t> candidate =
      options.prefix_closed ? std::vector<std::uint8_t>(nh, 1) : coaccessible_states(h.automaton);
  if (h.refused != kNoState) candidate[h.refused] = 0;
  const bool relative = options.observation == Observation::relative;
  AutomatonBuilder tracked("tracked", alphabet);
  tracked.add_states(nh);
  if (candidate[0] || !relative) tracked.add_initial(0);
  for (StateId s = 0; s < nh; ++s)
    if (candidate[s])
      for (const Transition& t : h.automaton.transitions_from(s))
        if (!relative || candidate[t.target]) tracked.add_transition(s, t.event, t.target);
  std::vector<std::uint8_t> silent(alphabet.size());
  for (EventId a = 0; a < alphabet.size(); ++a) silent[a] = !alphabet[a].observable;
  const Automaton observer = subset_construction(std::move(tracked).build(), silent, options.max_states);
  stats.observer_states = std::max<std::size_t>(stats.observer_states, observer.num_states());
  std::vector<EventId> to_observer(alphabet.size(), Alphabet::kNoEvent);
  for (EventId a = 0; a < alphabet.size(); ++a)
    if (!silent[a]) to_observer[a] = observer.alphabet().find(alphabet[a].name);

  const EstimateProduct p = estimate_product(h.automaton, candidate, observer, to_observer, !relative, options.max_states);
  const StateId n = p.size();
  stats.estimate_states = std::max<std::size_t>(stats.estimate_states, n);
  if (n == 0) return round;
  std::vector<std::uint8_t> in_k(nh, 1), marked(nh);
  for (StateId s = 0; s < nh; ++s) {
    marked[s] = h.automaton.is_marked(s);
    if (side && s != h.refused) {
      in_k[s] = side->in_k[h.pairs[s].second];
      marked[s] = marked[s] && side->k_marked[h.pairs[s].second];
    }
  }
  Fixpoint fixpoint(p, in_k, marked, h.plant_marked, alphabet, options);
  if (relative) {
    round.changed = fixpoint.run_relative();
    ++stats.rounds;
  } else {
    stats.rounds += fixpoint.run_normal();
  }

  // The kept states reachable through kept transitions, numbered breadth-first.
  std::vector<StateId> number(n, kNoState), order;
  if (fixpoint.alive(0)) number[0] = 0, order.push_back(0);
  for (std::size_t head = 0; head < order.size(); ++head)
    for (auto i = p.offsets[order[head]]; i < p.offsets[order[head] + 1]; ++i)
      if (fixpoint.keeps(i) && number[p.transitions[i].target] == kNoState) {
        number[p.transitions[i].target] = static_cast<StateId>(order.size());
        order.push_back(p.transitions[i].target);
      }
  const bool named = options.naming == StateNaming::always ||
                     (options.naming == StateNaming::automatic && order.size() <= kMaxNamedSubsets);
  AutomatonBuilder builder(name, alphabet);
  if (named) {
    for (StateId s : order) {
      const auto [x, y] = h.pairs[p.h(s)];
      const StateId local[] = {x, y};
      builder.add_state(tuple_name({&g, &spec}, local) + "#" + std::to_string(p.estimate(s)));
    }
  } else {
    builder.add_states(static_cast<StateId>(order.size()));
  }
  for (StateId s : order) builder.set_marked(number[s], fixpoint.marked(s));
  if (!order.empty()) builder.add_initial(0);
  for (StateId s : order)
    for (auto i = p.offsets[s]; i < p.offsets[s + 1]; ++i)
      if (fixpoint.keeps(i)) builder.add_transition(number[s], p.transitions[i].event, number[p.transitions[i].target]);
  round.kept = std::move(builder).build();
  return round;
}

}  // namespace

ObservationSynthesisResult supcon_observed(const std::vector<const Automaton*>& plants,
                                           const std::vector<const Automaton*>& specs,
                                           const ObservationSynthesisOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.insert(components.end(), specs.begin(), specs.end());
  for (const Automaton* c : components) require_deterministic(*c, "synthesis under partial observation");
  const Alphabet alphabet = options.alphabet ? *options.alphabet : union_alphabet(components);
  for (const Automaton* c : components)
    for (EventId e = 0; e < c->alphabet().size(); ++e)
      if (alphabet.find(c->alphabet()[e].name) == Alphabet::kNoEvent)
        throw ModelError("synthesis under partial observation: event '" + c->alphabet()[e].name +
                         "' of '" + c->name() + "' is not in the given alphabet");

  ObservationSynthesisResult result;
  const Automaton g = compose(plants, "plant", options.max_states);
  const Automaton e = compose(specs, "spec", options.max_states);
  result.stats.plant_states = g.num_states();
  std::string name = "supcon_observed(";
  for (std::size_t c = 0; c < components.size(); ++c)
    name += (c == 0 ? "" : c == plants.size() ? ", " : "||") + components[c]->name();
  name += ")";
  Round round = synthesis_round(g, e, nullptr, alphabet, options, name, result.stats);
  // Relative observability: each round cuts what the current K shows, then the product
  // is built again on the smaller K, until a round changes nothing.
  while (round.changed && round.kept.num_states() > 0) {
    const SpecWithK side = spec_with_k(e, minimize(round.kept), alphabet, options.max_states);
    round = synthesis_round(g, side.automaton, &side, alphabet, options, name, result.stats);
  }
  result.supervisor = std::move(round.kept);
  return result;
}

}  // namespace des
