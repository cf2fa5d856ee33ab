// Minimal partial DFA preserving closed and marked languages, after Valmari & Lehtinen,
// "Efficient minimization of DFAs with partial transition functions" (STACS 2008): state
// blocks and transition cords in two refinable partitions, Hopcroft's smaller-half rule.
// O(m log n) time, O(n + m) memory.
#include "des/operations/minimize.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "des/support/error.h"
#include "des/support/interrupt.h"
#include "operations/refinable_partition.h"

namespace des {

using detail::RefinablePartition;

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
    if (c % 4096 == 0) throw_if_stop_requested();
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
