#pragma once
// Supervisor reduction: a control-equivalent supervisor with fewer states, as the quotient
// of a control congruence (Su & Wonham, "Supervisor reduction for discrete-event systems",
// DEDS 14, 2004). O(n^3 |Sigma| log n) worst case here (O(n^4) for the paper's), see below.

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"

namespace des {

struct ReductionOptions {
  /// Bound (0 = none) on the states of plant x supervisor; ResourceLimit beyond.
  std::size_t max_states = 0;
  /// When set, the alphabet (with controllability) to use instead of the union of the
  /// inputs' alphabets; it must contain every input event.
  const Alphabet* alphabet = nullptr;
};

struct ReductionStats {
  std::size_t supervisor_states = 0;  // of the input
  std::size_t product_states = 0;     // reachable plant x supervisor states
  std::size_t live_states = 0;        // supervisor states that some product state visits
  std::size_t states = 0;             // of the result
  std::size_t merge_tests = 0;        // pairs of cells tried, in both orders
  std::size_t merges = 0;             // of them accepted
  const char* order = "breadth-first";  // the merge order of the result
};

struct ReductionResult {
  Automaton supervisor;
  /// disabled[r]: sorted ids of the events (controllable ones, for a controllable
  /// supervisor) that state r disables, i.e. condat's control data of the result, which
  /// condat itself cannot compute once R executes strings the plant cannot.
  std::vector<std::vector<EventId>> disabled;
  ReductionStats stats;
};

/// A deterministic supervisor R over the supervisor's alphabet with
/// L(G) ∩ L(R) = L(G) ∩ L(S) and Lm(G) ∩ Lm(R) = Lm(G) ∩ Lm(S), where G is the
/// synchronous product of `plants` and S is `supervisor` (normally from supcon, so that
/// L(S) ⊆ L(G); S self-loops plant events missing from its alphabet, and so does R).
/// Each state of S is paired with the plant states the product reaches together with it;
/// two states may share a state of R only when neither enables an event the other
/// disables (is undefined at while a paired plant state has it) and they agree on
/// marking wherever a paired plant state is marked; merging two states merges their
/// successors under each common event, recursively.
///
/// Merges are tried greedily in the paper's order: states by index (breadth-first
/// from the initial state over the product), each with every later one still leading
/// its cell; then again with every state but the initial one in reverse index order,
/// given up once it needs more merge tests than the first order used (or n), and the
/// smaller result is kept (the paper's on a tie). A minimal result is NP-hard to
/// find; this one is a local minimum: no two of its states can be merged. Each try is a union-find transaction that closes the merge
/// under successors and is undone when it meets an inconsistent pair: at most n - 1
/// unions of O(|Sigma|) each and at most m forced pairs of O(log n) each (m transitions
/// of S), so the O(n^2) tries cost O(n^2 (n |Sigma| + m log n)) = O(n^3 |Sigma| log n)
/// at worst, after the O(m_product) walk of plant x supervisor. A pair whose cells are
/// inconsistent is skipped by one bitset test. States are anonymous, numbered by their
/// least member. Throws ModelError when an input is nondeterministic or the supervisor
/// has an event no plant has; ResourceLimit beyond `max_states`.
ReductionResult reduce_supervisor(const std::vector<const Automaton*>& plants,
                                  const Automaton& supervisor,
                                  const ReductionOptions& options = {});

}  // namespace des
