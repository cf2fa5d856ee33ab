#pragma once
// Supremal controllable and nonblocking supervisor (Wonham & Ramadge 1987) computed on
// BDDs, for products far beyond memory: the product's reachable states by forward
// images from the initial state, then the fixpoint of the explicit engine on sets (bad
// states closed backwards over uncontrollable events, blocking states removed, repeat)
// and the supervisor's states forwards again. Each round is two backward reachability
// computations of event-partitioned images; the cost follows the BDD sizes, not the
// state counts. The supervisor comes as control data: per controllable event the guard,
// the set of composed states where the event stays enabled.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/composition.h"
#include "des/symbolic/symbolic_options.h"
#include "des/symbolic/symbolic_supervisor.h"
#include "des/synthesis/supcon.h"

namespace des {

/// Exact sizes as decimal strings: they exceed 2^64 for large products.
struct SymbolicSupconStats {
  std::string product_states = "0";       // reachable plant x spec states
  std::string product_transitions = "0";  // their transitions (bad states not expanded)
  std::string bad_states = "0";           // reachable, an uncontrollable event blocked or forbidden
  std::string states = "0";               // of the supervisor
  std::string transitions = "0";
  std::string marked = "0";
  std::size_t rounds = 0;
  std::size_t bdd_nodes_peak = 0;
  std::size_t bdd_vars = 0;
  std::size_t guard_nodes = 0;  // nodes of the exported diagram
  /// Components from the top of the variable order down, and their events' total span.
  std::vector<std::size_t> order;
  std::size_t order_span = 0;
};

struct SymbolicSupconOptions {
  bool prefix_closed = false;
  /// The alphabet (with controllability) to use instead of the union of the inputs'.
  const Alphabet* alphabet = nullptr;
  std::vector<ForbiddenStates> forbidden;
  SymbolicOptions engine;
  /// Also build the explicit supervisor when it has at most this many states (0: never).
  std::size_t explicit_states = 0;
  StateNaming naming = StateNaming::automatic;
};

struct SymbolicSupconResult {
  SymbolicSupervisor supervisor;
  /// When asked for and within SymbolicSupconOptions::explicit_states: the supervisor
  /// as an automaton, the same as supcon's up to the numbering of its states.
  std::optional<Automaton> explicit_supervisor;
  bool empty = true;
  SymbolicSupconStats stats;
};

/// The inputs and their refusals are those of des::supcon: nondeterministic components
/// and contradicting controllability throw ModelError with the same messages. A full BDD
/// node table throws ResourceLimit.
SymbolicSupconResult symbolic_supcon(const std::vector<const Automaton*>& plants,
                                     const std::vector<const Automaton*>& specs,
                                     const SymbolicSupconOptions& options = {});

struct SymbolicProductSize {
  std::string states = "0", transitions = "0";  // exact, in decimal
};

/// Reachable states and transitions of the synchronous product of deterministic
/// components, by forward images (ModelError for a nondeterministic one).
SymbolicProductSize symbolic_product_size(const std::vector<const Automaton*>& components,
                                          const SymbolicOptions& options = {});

}  // namespace des
