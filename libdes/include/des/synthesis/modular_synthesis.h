#pragma once
// Local modular supervisors (de Queiroz & Cury 2000, "Modular supervisory control of
// large scale discrete event systems"): supcon of each specification with respect to its
// local plant. O(sum of the local plant x spec products), never the whole plant.

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/synthesis/supcon.h"

namespace des {

struct LocalSupervisor {
  std::size_t spec = 0;             // index into the specifications
  std::vector<std::size_t> plants;  // indices of the local plant's components, ascending
  Automaton supervisor;             // over the local plant's and the spec's events
  SupconStats stats;
};

struct ModularOptions {
  bool prefix_closed = false;
  std::size_t max_states = 0;  // per local product; 0: unbounded
  StateNaming naming = StateNaming::automatic;
  /// Controllability of every event (of all plants and specs); the union of the inputs'
  /// alphabets when null.
  const Alphabet* alphabet = nullptr;
  unsigned threads = 1;  // 0: one per hardware thread
};

/// One local supervisor per specification, in specification order, each named after its
/// specification. Throws ModelError when a specification shares no event with any plant
/// component (it would constrain nothing a plant does), plus what supcon throws.
std::vector<LocalSupervisor> modular_supcon(const std::vector<const Automaton*>& plants,
                                            const std::vector<const Automaton*>& specs,
                                            const ModularOptions& options = {});

}  // namespace des
