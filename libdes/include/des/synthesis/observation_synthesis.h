#pragma once
// Synthesis under partial observation: the supremal controllable, nonblocking and
// prefix-normal sublanguage of a specification (Lin & Wonham 1988; the nonblocking form
// of libFAUDES's SupConNormNB), and the supremal controllable, nonblocking and relatively
// observable one (Cai, Zhang & Wonham 2015, TCT's supconrobs). Both are fixpoints on
// plant x spec x observer, a state-partition automaton (Cho & Marcus 1989) in which any
// two strings that look alike reach the same estimate: O(r (n' + m')) for its n' states,
// m' transitions and r rounds, n' at most n 2^n for the n states of plant x spec; the
// relative one rebuilds that product on (spec x K) after each of its rounds.

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/composition.h"

namespace des {

enum class Observation {
  /// K̄ = P^-1 P(K̄) ∩ L(G): a supervisor that sees P can keep K, and every string of
  /// the plant that looks like one of K̄ is in K̄.
  normal,
  /// K is C-observable for the ambient C = Lm(G) ∩ Lm(E) (the specification's own
  /// language): look-alike strings of C̄, not of all L(G), must get the same control
  /// decision. Contains the normal one, and is observable.
  relative,
};

struct ObservationSynthesisOptions {
  Observation observation = Observation::normal;
  bool prefix_closed = false;  // closed variant: no nonblocking, no marking condition
  std::size_t max_states = 0;  // bound on each of the automata built; ResourceLimit beyond
  StateNaming naming = StateNaming::automatic;
  /// When set, the alphabet (controllability and observability) to use instead of the
  /// union of the inputs' alphabets; it must contain every input event.
  const Alphabet* alphabet = nullptr;
};

struct ObservationSynthesisStats {
  std::size_t plant_states = 0;     // the composed plant G
  std::size_t product_states = 0;   // plant x spec, with one state for the strings it refuses
  std::size_t observer_states = 0;  // the estimates: sets of plant x spec states
  std::size_t estimate_states = 0;  // plant x spec x observer, what the fixpoint runs on
  std::size_t rounds = 0;           // fixpoint rounds
};

struct ObservationSynthesisResult {
  /// Over the union alphabet; its states are pairs of a plant x spec state and an
  /// estimate, named "(plant,spec)#estimate". No states when the supremal language is
  /// empty.
  Automaton supervisor;
  ObservationSynthesisStats stats;
};

/// The supremal sublanguage K of Lm(G) ∩ Lm(E) (L(G) ∩ L(E) when prefix_closed) that is
/// controllable with respect to L(G) and normal or relatively observable as
/// `options.observation` says, for the composed `plants` G and `specs` E (which
/// self-loop each other's private events, as in supcon). Throws ModelError for a
/// nondeterministic input or contradicting controllability.
ObservationSynthesisResult supcon_observed(const std::vector<const Automaton*>& plants,
                                           const std::vector<const Automaton*>& specs,
                                           const ObservationSynthesisOptions& options = {});

}  // namespace des
