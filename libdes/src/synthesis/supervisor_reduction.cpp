// Supervisor reduction by control congruence (Su & Wonham, DEDS 14, 2004), see
// des/synthesis/supervisor_reduction.h: control data from one walk of plant x supervisor, then
// greedy merges in index order, each a union-find transaction undone on inconsistency.

#include "des/synthesis/supervisor_reduction.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"
#include "operations/product_explorer.h"

namespace des {

namespace {

// What each live supervisor state must keep from the paper's control data: the events
// it enables (E), the events it disables (D), and whether, at a marked plant state, it
// is marked (bit kMarkedHere) or not (bit kUnmarkedHere). Both bits in one cell would
// mark or unmark some marked plant state wrongly.
constexpr std::uint8_t kMarkedHere = 1, kUnmarkedHere = 2;

// Indexed by live state: the supervisor states that plant x supervisor reaches.
struct ReductionData {
  StateId num_states = 0;
  std::size_t words = 1;                      // per event bitset
  std::vector<std::uint64_t> enabled;         // E, words per state
  std::vector<std::uint64_t> disabled;        // D, words per state
  std::vector<std::uint8_t> marking;          // kMarkedHere | kUnmarkedHere
  std::vector<std::vector<Transition>> next;  // by event, to live states
  std::size_t product_states = 0;
};

ReductionData reduction_data(const std::vector<const Automaton*>& plants,
                             const Automaton& supervisor, const ReductionOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.push_back(&supervisor);
  for (const Automaton* c : components) require_deterministic(*c, "supervisor reduction");
  const Alphabet& sup_events = supervisor.alphabet();
  const std::size_t k = plants.size();
  // plant_event[e * k + c]: component c's id of supervisor event e (kNoEvent: c lacks it).
  std::vector<EventId> plant_event(sup_events.size() * k);
  for (EventId e = 0; e < sup_events.size(); ++e) {
    bool in_plant = false;
    for (std::size_t c = 0; c < k; ++c) {
      plant_event[e * k + c] = plants[c]->alphabet().find(sup_events[e].name);
      in_plant |= plant_event[e * k + c] != Alphabet::kNoEvent;
    }
    // The product would let the supervisor execute such an event alone, outside L(G).
    if (!in_plant)
      throw ModelError("supervisor '" + supervisor.name() + "' has the event '" +
                       sup_events[e].name + "', which no plant component has");
  }

  // Every component counts as plant, so that nothing is pruned as bad: the reduction
  // keeps whatever the supervisor does, controllable or not.
  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  detail::ProductExplorer explorer(components, components.size(),
                                   options.alphabet ? *options.alphabet : union_alphabet(components),
                                   explore);
  explorer.run();
  std::vector<EventId> to_sup(explorer.alphabet().size());
  for (EventId g = 0; g < to_sup.size(); ++g) to_sup[g] = sup_events.find(explorer.alphabet()[g].name);

  ReductionData data;
  data.product_states = explorer.num_states();
  data.words = std::max<std::size_t>(1, (sup_events.size() + 63) / 64);
  // Live states are numbered in the product's breadth-first order of discovery, which
  // puts the initial state first and is the state order the merges follow.
  std::vector<StateId> live(supervisor.num_states(), kNoState);
  std::vector<StateId> original;
  for (StateId p = 0; p < explorer.num_states(); ++p) {
    const StateId x = explorer.local_state(p, k);
    if (live[x] == kNoState) live[x] = static_cast<StateId>(original.size()), original.push_back(x);
  }
  const StateId n = data.num_states = static_cast<StateId>(original.size());
  data.enabled.assign(std::size_t{n} * data.words, 0);
  data.disabled.assign(std::size_t{n} * data.words, 0);
  data.marking.assign(n, 0);
  data.next.resize(n);
  const auto set_bit = [&](std::vector<std::uint64_t>& bits, StateId s, EventId e) {
    bits[s * data.words + e / 64] |= std::uint64_t{1} << (e % 64);
  };
  const auto has_bit = [&](const std::vector<std::uint64_t>& bits, StateId s, EventId e) {
    return (bits[s * data.words + e / 64] >> (e % 64) & 1u) != 0;
  };
  const std::vector<std::uint64_t>& offsets = explorer.offsets();
  const std::vector<Transition>& transitions = explorer.transitions();
  std::vector<StateId> local(k);
  for (StateId p = 0; p < explorer.num_states(); ++p) {
    const StateId x = explorer.local_state(p, k), s = live[x];
    bool plant_marked = true;
    for (std::size_t c = 0; c < k; ++c) {
      local[c] = explorer.local_state(p, c);
      plant_marked &= plants[c]->is_marked(local[c]);
    }
    if (plant_marked) data.marking[s] |= supervisor.is_marked(x) ? kMarkedHere : kUnmarkedHere;
    for (std::uint64_t t = offsets[p]; t < offsets[p + 1]; ++t)
      if (to_sup[transitions[t].event] != Alphabet::kNoEvent)
        set_bit(data.enabled, s, to_sup[transitions[t].event]);
    // The plant's own events at this tuple: those the supervisor lacks here are disabled.
    for (EventId e = 0; e < sup_events.size(); ++e) {
      if (supervisor.successor(x, e) != kNoState || has_bit(data.disabled, s, e)) continue;
      bool plant_has = true;
      for (std::size_t c = 0; c < k && plant_has; ++c) {
        const EventId pe = plant_event[e * k + c];
        plant_has = pe == Alphabet::kNoEvent || plants[c]->successor(local[c], pe) != kNoState;
      }
      if (plant_has) set_bit(data.disabled, s, e);
    }
  }
  // The supervisor's transitions that the plant never lets happen constrain nothing.
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : supervisor.transitions_from(original[s]))
      if (has_bit(data.enabled, s, t.event)) data.next[s].push_back({t.event, live[t.target]});
  return data;
}

// A partition of the live states into cells, grown by merges that either close under
// successors consistently or are undone entirely. Union by size without path
// compression keeps each union a single undoable change.
class CongruenceBuilder {
 public:
  explicit CongruenceBuilder(ReductionData& data)
      : d_(data), parent_(data.num_states), size_(data.num_states, 1), least_(data.num_states) {
    for (StateId s = 0; s < data.num_states; ++s) parent_[s] = least_[s] = s;
  }

  StateId find(StateId s) const {
    while (parent_[s] != s) s = parent_[s];
    return s;
  }
  StateId least(StateId root) const { return least_[root]; }

  bool consistent(StateId a, StateId b) const {
    if ((d_.marking[a] | d_.marking[b]) == (kMarkedHere | kUnmarkedHere)) return false;
    const std::uint64_t* ea = &d_.enabled[a * d_.words];
    const std::uint64_t* eb = &d_.enabled[b * d_.words];
    const std::uint64_t* da = &d_.disabled[a * d_.words];
    const std::uint64_t* db = &d_.disabled[b * d_.words];
    for (std::size_t w = 0; w < d_.words; ++w)
      if ((ea[w] & db[w]) | (eb[w] & da[w])) return false;
    return true;
  }

  /// Merges the cells of a and b and every pair of cells this forces, or nothing when
  /// one of the forced pairs is inconsistent.
  bool try_merge(StateId a, StateId b) {
    pending_.assign(1, {a, b});
    while (!pending_.empty()) {
      const auto [x, y] = pending_.back();
      pending_.pop_back();
      const StateId rx = find(x), ry = find(y);
      if (rx == ry) continue;
      if (!consistent(rx, ry)) {
        rollback();
        return false;
      }
      unite(rx, ry);
    }
    undo_.clear();
    undo_words_.clear();
    return true;
  }

 private:
  struct Undo {
    StateId absorbed, root;
    StateId size, least;
    std::uint8_t marking;
    std::vector<Transition> next;
  };

  void unite(StateId a, StateId b) {
    if (size_[a] < size_[b]) std::swap(a, b);
    Undo undo{b, a, size_[a], least_[a], d_.marking[a], std::move(d_.next[a])};
    std::uint64_t* ea = &d_.enabled[a * d_.words];
    std::uint64_t* da = &d_.disabled[a * d_.words];
    undo_words_.insert(undo_words_.end(), ea, ea + d_.words);
    undo_words_.insert(undo_words_.end(), da, da + d_.words);
    parent_[b] = a;
    size_[a] += size_[b];
    least_[a] = std::min(least_[a], least_[b]);
    d_.marking[a] |= d_.marking[b];
    for (std::size_t w = 0; w < d_.words; ++w) {
      ea[w] |= d_.enabled[b * d_.words + w];
      da[w] |= d_.disabled[b * d_.words + w];
    }
    // The merged cell's transitions, by event; a common event forces its targets to merge.
    const std::vector<Transition>& p = undo.next;
    const std::vector<Transition>& q = d_.next[b];
    std::vector<Transition>& merged = d_.next[a];
    merged.clear();
    merged.reserve(p.size() + q.size());
    std::size_t i = 0, j = 0;
    while (i < p.size() || j < q.size()) {
      if (j == q.size() || (i < p.size() && p[i].event < q[j].event)) {
        merged.push_back(p[i++]);
      } else if (i == p.size() || q[j].event < p[i].event) {
        merged.push_back(q[j++]);
      } else {
        if (p[i].target != q[j].target) pending_.push_back({p[i].target, q[j].target});
        merged.push_back(p[i++]);
        ++j;
      }
    }
    undo_.push_back(std::move(undo));
  }

  void rollback() {
    while (!undo_.empty()) {
      Undo& u = undo_.back();
      const StateId a = u.root, b = u.absorbed;
      parent_[b] = b;
      size_[a] = u.size;
      least_[a] = u.least;
      d_.marking[a] = u.marking;
      d_.next[a] = std::move(u.next);
      const std::uint64_t* saved = &undo_words_[undo_words_.size() - 2 * d_.words];
      std::copy(saved, saved + d_.words, &d_.enabled[a * d_.words]);
      std::copy(saved + d_.words, saved + 2 * d_.words, &d_.disabled[a * d_.words]);
      undo_words_.resize(undo_words_.size() - 2 * d_.words);
      undo_.pop_back();
    }
    pending_.clear();
  }

  ReductionData& d_;
  std::vector<StateId> parent_, size_, least_;
  std::vector<std::pair<StateId, StateId>> pending_;
  std::vector<Undo> undo_;
  std::vector<std::uint64_t> undo_words_;  // enabled then disabled words per undo entry
};

/// `data` with live state s renumbered to order[s] (a permutation that keeps 0 first).
ReductionData permuted(const ReductionData& data, const std::vector<StateId>& order) {
  ReductionData p;
  p.num_states = data.num_states;
  p.words = data.words;
  p.product_states = data.product_states;
  p.enabled.resize(data.enabled.size());
  p.disabled.resize(data.disabled.size());
  p.marking.resize(data.marking.size());
  p.next.resize(data.next.size());
  for (StateId s = 0; s < data.num_states; ++s) {
    const StateId t = order[s];
    std::copy_n(&data.enabled[s * data.words], data.words, &p.enabled[t * data.words]);
    std::copy_n(&data.disabled[s * data.words], data.words, &p.disabled[t * data.words]);
    p.marking[t] = data.marking[s];
    for (const Transition& x : data.next[s]) p.next[t].push_back({x.event, order[x.target]});
  }
  return p;
}

/// The greedy merges in index order on `data` (which the merges change): the quotient,
/// its control data, and the merge counts and state count of its stats. Nothing when
/// more than `max_tests` merge tests (0: no bound) would be needed.
std::optional<ReductionResult> merge_greedily(ReductionData& data, const Automaton& supervisor,
                                              const ReductionOptions& options, std::size_t max_tests) {
  ReductionResult result;
  const StateId n = data.num_states;

  CongruenceBuilder cells(data);
  for (StateId i = 0; i < n; ++i) {
    throw_if_stop_requested();
    if (cells.least(cells.find(i)) != i) continue;
    for (StateId j = i + 1; j < n; ++j) {
      const StateId rj = cells.find(j);
      if (cells.least(rj) != j) continue;
      // Most pairs fail here, before any transaction begins.
      if (!cells.consistent(cells.find(i), rj)) continue;
      if (max_tests != 0 && result.stats.merge_tests == max_tests) return std::nullopt;
      ++result.stats.merge_tests;
      if (cells.try_merge(i, j)) ++result.stats.merges;
    }
  }

  std::vector<StateId> cell_id(n, kNoState);
  StateId num_cells = 0;
  // Cells numbered by their least member: the initial state's cell is state 0.
  std::vector<StateId> root_of_cell;
  for (StateId s = 0; s < n; ++s) {
    const StateId r = cells.find(s);
    if (cells.least(r) == s) cell_id[r] = num_cells++, root_of_cell.push_back(r);
  }
  RowBuilder rows(supervisor.name(), supervisor.alphabet().size(), num_cells);
  for (StateId c = 0; c < num_cells; ++c) {
    const StateId r = root_of_cell[c];
    for (const Transition& t : data.next[r]) rows.add(c, t.event, cell_id[cells.find(t.target)]);
    if (data.marking[r] & kMarkedHere) rows.set_marked(c);
    std::vector<EventId>& disabled = result.disabled.emplace_back();
    for (EventId e = 0; e < supervisor.alphabet().size(); ++e)
      if (data.disabled[r * data.words + e / 64] >> (e % 64) & 1u) disabled.push_back(e);
  }
  if (num_cells > 0) rows.add_initial(0);
  Alphabet alphabet = supervisor.alphabet();
  if (options.alphabet)
    for (EventId e = 0; e < alphabet.size(); ++e) {
      const EventId g = options.alphabet->find(alphabet[e].name);
      if (g != Alphabet::kNoEvent) alphabet[e].control = (*options.alphabet)[g].control;
    }
  result.supervisor = std::move(rows).build(std::move(alphabet));
  result.stats.states = num_cells;
  return result;
}

}  // namespace

ReductionResult reduce_supervisor(const std::vector<const Automaton*>& plants,
                                  const Automaton& supervisor, const ReductionOptions& options) {
  ReductionData data = reduction_data(plants, supervisor, options);
  const StateId n = data.num_states;
  // The paper's order, then the same with every state but the initial one in reverse,
  // which the measurements found better on some families (docs/benchmarks.md): the
  // smaller result is kept, the paper's on a tie. The second order may try as many
  // merges as the first did, and is given up beyond: on transfer lines it would need
  // hundreds of times more for no gain.
  std::vector<StateId> reverse(n);
  for (StateId s = 0; s < n; ++s) reverse[s] = s == 0 ? 0 : n - s;
  ReductionData reversed = permuted(data, reverse);
  ReductionResult result = *merge_greedily(data, supervisor, options, 0);
  const std::size_t budget = std::max<std::size_t>(result.stats.merge_tests, n);
  std::optional<ReductionResult> other = merge_greedily(reversed, supervisor, options, budget);
  const std::size_t tests = result.stats.merge_tests + (other ? other->stats.merge_tests : budget);
  const std::size_t merges = result.stats.merges + (other ? other->stats.merges : 0);
  if (other && other->stats.states < result.stats.states) {
    other->stats.order = "reverse breadth-first";
    std::swap(result, *other);
  }
  result.stats.merge_tests = tests;
  result.stats.merges = merges;
  result.stats.supervisor_states = supervisor.num_states();
  result.stats.product_states = data.product_states;
  result.stats.live_states = n;
  return result;
}

}  // namespace des
