// Minimal partial DFA preserving closed and marked languages, after Valmari & Lehtinen,
// "Efficient minimization of DFAs with partial transition functions" (STACS 2008): state
// blocks and transition cords in two refinable partitions, Hopcroft's smaller-half rule.
// O(m log n) time, O(n + m) memory.
#include "des/minimize.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "des/error.h"

namespace des {

namespace {

/// A partition of {0, ..., size-1} into sets that can only be split. Every set is a
/// contiguous slice of `elements_`; marking moves an element to the front part of its
/// slice, and split() detaches the marked or the unmarked part, whichever is smaller, so
/// that each element changes set O(log size) times.
class RefinablePartition {
 public:
  /// The initial sets are the nonempty classes of `key` (values below num_keys), numbered
  /// in increasing key order.
  RefinablePartition(const std::vector<std::uint32_t>& key, std::uint32_t num_keys)
      : elements_(key.size()), slots_(key.size()) {
    std::vector<std::uint32_t> start(static_cast<std::size_t>(num_keys) + 1, 0);
    for (std::uint32_t k : key) ++start[k + 1];
    for (std::uint32_t k = 0; k < num_keys; ++k) start[k + 1] += start[k];
    std::vector<std::uint32_t> set_of_key(num_keys, 0);
    for (std::uint32_t k = 0; k < num_keys; ++k) {
      if (start[k] == start[k + 1]) continue;
      set_of_key[k] = num_sets();
      sets_.push_back({start[k], start[k], start[k + 1]});
    }
    for (std::uint32_t e = 0; e < key.size(); ++e) {
      const std::uint32_t at = start[key[e]]++;
      elements_[at] = e;
      slots_[e] = {set_of_key[key[e]], at};
    }
  }

  std::uint32_t num_sets() const { return static_cast<std::uint32_t>(sets_.size()); }
  std::uint32_t set_of(std::uint32_t e) const { return slots_[e].set; }
  std::uint32_t first(std::uint32_t set) const { return sets_[set].first; }
  std::uint32_t past(std::uint32_t set) const { return sets_[set].past; }
  std::uint32_t element(std::uint32_t at) const { return elements_[at]; }

  void mark(std::uint32_t e) {
    Slot& slot = slots_[e];
    Range& range = sets_[slot.set];
    const std::uint32_t boundary = range.mid;
    if (slot.location < boundary) return;
    if (slot.location != boundary) {
      const std::uint32_t other = elements_[boundary];
      elements_[slot.location] = other;
      slots_[other].location = slot.location;
      elements_[boundary] = e;
      slot.location = boundary;
    }
    if (boundary == range.first) touched_.push_back(slot.set);
    range.mid = boundary + 1;
  }

  /// Splits every set with marked elements into its marked and unmarked parts (a fully
  /// marked set stays whole); new sets get the next ids. Clears all marks.
  void split() {
    for (std::uint32_t set : touched_) {
      Range range = sets_[set];
      if (range.mid == range.past) {
        sets_[set].mid = range.first;
        continue;
      }
      const std::uint32_t fresh = num_sets();
      Range part;
      if (range.mid - range.first <= range.past - range.mid) {
        part = {range.first, range.first, range.mid};
        sets_[set] = {range.mid, range.mid, range.past};
      } else {
        part = {range.mid, range.mid, range.past};
        sets_[set] = {range.first, range.first, range.mid};
      }
      sets_.push_back(part);
      for (std::uint32_t at = part.first; at < part.past; ++at) slots_[elements_[at]].set = fresh;
    }
    touched_.clear();
  }

 private:
  /// Kept together so that marking an element touches one cache line for it and one for
  /// its set: on large automata these accesses are random and dominate the running time.
  struct Slot {
    std::uint32_t set, location;
  };
  struct Range {
    std::uint32_t first, mid, past;  // marked elements occupy [first, mid)
  };
  std::vector<std::uint32_t> elements_;
  std::vector<Slot> slots_;
  std::vector<Range> sets_;
  std::vector<std::uint32_t> touched_;
};

}  // namespace

Automaton minimize(const Automaton& a) {
  require_deterministic(a, "minimize");
  const StateId start = a.initial_state();
  if (start == kNoState) return Automaton(a.name(), a.alphabet(), 0, {0}, {}, {}, {});

  // Reachable states in breadth-first order; `index` maps a's ids to positions in `order`.
  std::vector<StateId> index(a.num_states(), kNoState);
  std::vector<StateId> order{start};
  index[start] = 0;
  std::size_t num_transitions = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const Transition& t : a.transitions_from(order[i])) {
      ++num_transitions;
      if (index[t.target] == kNoState) {
        index[t.target] = static_cast<StateId>(order.size());
        order.push_back(t.target);
      }
    }
  }
  if (num_transitions >= std::numeric_limits<std::uint32_t>::max())
    throw ResourceLimit("minimize: '" + a.name() + "' has more than 2^32 - 2 transitions");
  const auto n = static_cast<std::uint32_t>(order.size());
  const auto m = static_cast<std::uint32_t>(num_transitions);

  // Transitions of the reachable part, grouped by tail in the order of `order`.
  std::vector<std::uint32_t> out_offsets(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::uint32_t> tail(m), head(m), label(m);
  std::vector<std::uint32_t> marked_key(n);
  {
    std::uint32_t t = 0;
    for (std::uint32_t s = 0; s < n; ++s) {
      for (const Transition& tr : a.transitions_from(order[s])) {
        tail[t] = s;
        head[t] = index[tr.target];
        label[t] = tr.event;
        ++t;
      }
      out_offsets[s + 1] = t;
      marked_key[s] = a.is_marked(order[s]) ? 1 : 0;
    }
  }
  index.clear();
  index.shrink_to_fit();

  // Incoming transitions of each state, to find the cords entering a block.
  std::vector<std::uint32_t> in_offsets(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::uint32_t> incoming(m);
  for (std::uint32_t t = 0; t < m; ++t) ++in_offsets[head[t] + 1];
  for (std::uint32_t s = 0; s < n; ++s) in_offsets[s + 1] += in_offsets[s];
  {
    std::vector<std::uint32_t> cursor(in_offsets.begin(), in_offsets.end() - 1);
    for (std::uint32_t t = 0; t < m; ++t) incoming[cursor[head[t]]++] = t;
  }

  // Marked and unmarked states differ in the marked language; with partial transitions,
  // having or lacking an event differs in the closed language, which the label cords
  // expose. Nothing else is assumed, so blocking states are kept.
  RefinablePartition blocks(marked_key, 2);
  RefinablePartition cords(label, static_cast<std::uint32_t>(a.alphabet().size()));

  // Block 0 never needs to split cords: a cord entering blocks 0 and b is split by b.
  std::uint32_t next_block = 1;
  for (std::uint32_t c = 0; c < cords.num_sets(); ++c) {
    for (std::uint32_t at = cords.first(c); at < cords.past(c); ++at)
      blocks.mark(tail[cords.element(at)]);
    blocks.split();
    for (; next_block < blocks.num_sets(); ++next_block) {
      for (std::uint32_t at = blocks.first(next_block); at < blocks.past(next_block); ++at) {
        const std::uint32_t s = blocks.element(at);
        for (std::uint32_t j = in_offsets[s]; j < in_offsets[s + 1]; ++j) cords.mark(incoming[j]);
      }
      cords.split();
    }
  }

  // Quotient automaton, numbered breadth-first from the initial block for canonicity.
  std::vector<StateId> number(blocks.num_sets(), kNoState);
  std::vector<std::uint32_t> queue{blocks.set_of(0)};
  number[queue.front()] = 0;
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  std::vector<std::uint8_t> marked;
  offsets.reserve(static_cast<std::size_t>(blocks.num_sets()) + 1);
  marked.reserve(blocks.num_sets());
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const std::uint32_t representative = blocks.element(blocks.first(queue[i]));
    for (std::uint32_t t = out_offsets[representative]; t < out_offsets[representative + 1]; ++t) {
      const std::uint32_t target = blocks.set_of(head[t]);
      if (number[target] == kNoState) {
        number[target] = static_cast<StateId>(queue.size());
        queue.push_back(target);
      }
      transitions.push_back({label[t], number[target]});
    }
    offsets.push_back(transitions.size());
    marked.push_back(static_cast<std::uint8_t>(marked_key[representative]));
  }
  const auto count = static_cast<StateId>(queue.size());
  return Automaton(a.name(), a.alphabet(), count, std::move(offsets), std::move(transitions),
                   {0}, std::move(marked));
}

}  // namespace des
