#pragma once
// Whether the synchronous product of several automata is nonblocking (nonconflict, de
// Queiroz & Cury 2000; Wonham 3.6): explicit product, O(n + m), within a bound; else
// composed pairwise over observation-equivalence abstractions (Flordal & Malik 2009);
// what those leave open (a verdict beyond their bounds, a witness beyond the explicit
// one) goes to the symbolic check of des/symbolic/symbolic_checks.h, whose cost follows BDD sizes.

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"
#include "des/symbolic/symbolic_options.h"

namespace des {

enum class ConflictVerdict { nonconflicting, conflicting, unknown };

/// Which checks decide, in which order. The symbolic check needs deterministic
/// components and is skipped for a set with a nondeterministic one.
enum class NonconflictEngines {
  /// The explicit product within explicit_states, else the compositional check; the
  /// symbolic check decides what those leave unknown and gives the shortest blocking
  /// string when the explicit product is too large for one.
  staged,
  /// The explicit and compositional checks only.
  without_symbolic,
  /// The symbolic check first; the explicit and compositional ones when it cannot run
  /// (its node table fills, or a component is nondeterministic).
  symbolic_first,
};

struct NonconflictOptions {
  /// Bound (0 = none) on the states of any one product explored, explicit or
  /// compositional; reaching it everywhere (and the symbolic check's node limit, when
  /// it runs) gives `unknown`.
  std::size_t max_states = 0;
  /// The explicit product is tried up to this many states (and max_states when that is
  /// smaller) before the compositional check takes over; 0 skips it.
  std::size_t explicit_states = 200000;
  /// The explicit product for a witness, once the compositional check found a conflict,
  /// goes up to max_states, or to this bound when max_states is 0.
  std::size_t witness_states = 2000000;
  /// When the components conflict, look for a small subset that conflicts by itself.
  bool find_subset = true;
  NonconflictEngines engines = NonconflictEngines::staged;
  /// The symbolic check's settings; its node limit bounds it, not max_states.
  SymbolicOptions symbolic;
};

struct NonconflictResult {
  ConflictVerdict verdict = ConflictVerdict::nonconflicting;
  /// holds iff nonconflicting; when conflicting a shortest blocking string of the whole
  /// product if the explicit product was within bounds or the symbolic check ran (else
  /// no witness), and the explanation; when unknown the explanation says which bounds
  /// were reached.
  Verdict detail;
  /// False when a conflict was found but its product was too large for a witness.
  bool witness_known = true;
  /// "explicit", "compositional" or "symbolic": what decided the verdict ("compositional"
  /// when undecided).
  std::string method;
  /// Largest product (explicit or intermediate) explored, in states.
  std::size_t largest_product = 0;
  /// Most BDD nodes in use in one run of the symbolic check (0 when none completed).
  std::size_t bdd_nodes_peak = 0;
  /// When conflicting and find_subset: indices of a conflicting subset of the inputs, the
  /// smallest found (a blocking component, else a conflicting pair, else the inputs
  /// reduced one by one while they still conflict), with its own witness when known.
  std::vector<std::size_t> subset;
  Verdict subset_detail;
};

NonconflictResult check_nonconflict(const std::vector<const Automaton*>& components,
                                    const NonconflictOptions& options = {});

/// The compositional check alone (no explicit product, no subset search, no witness);
/// exposed for tests against the explicit product. Throws ResourceLimit beyond
/// max_states states in one intermediate product.
ConflictVerdict compositional_nonconflict(const std::vector<const Automaton*>& components,
                                          std::size_t max_states = 0,
                                          std::size_t* largest_product = nullptr);

/// The observation-equivalence quotient of `a` after hiding every event not in `keep`
/// (all hidden events become one fresh event named `tau`): conflict-equivalent to `a`
/// in any composition with automata over `keep`. Exposed for tests.
Automaton hide_and_merge(const Automaton& a, const std::vector<std::string>& keep,
                         const std::string& tau);

}  // namespace des
