// Natural projection onto kept events: the erased events are passed to the subset
// construction as silent moves (Cassandras & Lafortune, 2.5.2). Worst case O(2^n) subsets;
// only reachable ones are built.
#include "des/operations/projection.h"

#include <cstdint>

#include "des/operations/determinize.h"
#include "des/support/error.h"

namespace des {

Automaton project(const Automaton& a, const std::vector<std::string>& keep,
                  std::size_t max_states) {
  std::vector<std::uint8_t> silent(a.alphabet().size(), 1);
  for (const std::string& name : keep) {
    const EventId e = a.alphabet().find(name);
    if (e == Alphabet::kNoEvent)
      throw ModelError("project: event '" + name + "' is not in the alphabet of '" + a.name() +
                       "'");
    silent[e] = 0;
  }
  return subset_construction(a, silent, max_states);
}

}  // namespace des
