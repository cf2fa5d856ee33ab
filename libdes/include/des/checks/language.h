#pragma once
// Inclusion and equality of closed and marked languages (Cassandras & Lafortune, 2.2),
// decided by a breadth-first walk of the product of the two deterministic automata, so a
// failing check comes with a shortest counterexample. O((n_a + 1)(n_b + 1) |Sigma|) pairs.

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

struct LanguageOptions {
  /// Bound (0 = none) on the states of each determinized input and on the product pairs
  /// visited; ResourceLimit beyond.
  std::size_t max_states = 0;
};

/// L(a) ⊆ L(b). On failure the witness is a shortest string in one language and not in
/// the other (empty when the empty string already tells them apart), and the
/// explanation says which language holds it and which misses it.
/// Events are matched by name; an event outside b's alphabet never occurs in
/// L(b). Nondeterministic inputs are determinized first.
Verdict closed_language_included(const Automaton& a, const Automaton& b,
                                        const LanguageOptions& options = {});
/// Lm(a) ⊆ Lm(b), with the same conventions.
Verdict marked_language_included(const Automaton& a, const Automaton& b,
                                        const LanguageOptions& options = {});
/// L(a) = L(b) and Lm(a) = Lm(b), with the same conventions.
Verdict languages_equal(const Automaton& a, const Automaton& b,
                               const LanguageOptions& options = {});

}  // namespace des
