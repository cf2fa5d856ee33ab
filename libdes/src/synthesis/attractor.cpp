// Attractor ranks with urgent controllable events (see des/synthesis/attractor.h): a breadth-first
// worklist backwards from the marked states over the reverse index, with a count per
// state of its uncontrollable transitions into states not yet ranked.

#include "des/synthesis/attractor.h"

#include <cstdint>

namespace des {

std::vector<std::size_t> attractor_ranks(const Automaton& loop) {
  require_deterministic(loop, "the attractor ranks");
  const Alphabet& events = loop.alphabet();
  const StateId n = loop.num_states();
  // pending[s]: uncontrollable transitions of s into states not ranked yet. Only those
  // transitions decrement it, so a state without any never qualifies by waiting.
  std::vector<std::uint32_t> pending(n, 0);
  for (StateId s = 0; s < n; ++s)
    for (const Transition& t : loop.transitions_from(s))
      if (!events[t.event].controllable()) ++pending[s];
  std::vector<std::size_t> ranks(n, kNoRank);
  // The queue holds ranked states in nondecreasing rank. A state is ranked when first
  // reached by a controllable transition (from a successor of least rank, so at 1 + C)
  // or when its last pending uncontrollable transition is (from one of greatest rank, so
  // at 1 + U), whichever comes first: 1 + min(C, U).
  std::vector<StateId> queue;
  queue.reserve(n);
  for (StateId s = 0; s < n; ++s)
    if (loop.is_marked(s)) {
      ranks[s] = 0;
      queue.push_back(s);
    }
  const ReverseIndex reverse = reverse_index(loop);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const StateId s = queue[head];
    for (std::uint64_t i = reverse.offsets[s]; i < reverse.offsets[s + 1]; ++i) {
      const StateId p = reverse.sources[i];
      if (ranks[p] != kNoRank) continue;
      if (!events[reverse.events[i]].controllable() && --pending[p] != 0) continue;
      ranks[p] = ranks[s] + 1;
      queue.push_back(p);
    }
  }
  return ranks;
}

}  // namespace des
