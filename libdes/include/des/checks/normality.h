#pragma once
// Normality of a supervised closed language K with respect to the plant's L(G) and the
// natural projection P onto the observable events (Lin & Wonham 1988): K = P^-1(P(K)) ∩ L(G).
// Breadth-first over pairs of runs (a plant run, a run of K) with equal projections:
// O((n_G n_S)^2 |Sigma| log d) for the composed plant's n_G and the supervisor's n_S states.

#include <cstddef>
#include <vector>

#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

struct ObservationOptions {
  std::size_t max_states = 0;          // bound on the run pairs; ResourceLimit beyond
  const Alphabet* alphabet = nullptr;  // overrides observability and controllability by name
  bool closed_only = false;  // is_observable: the closed-language condition alone, not the marking one
};

/// Whether K = L(plants || supervisor) is normal with respect to L(plants) and P. On
/// failure the witness is a string s of L(G) \ K and look_alike a string t of K with
/// P(s) = P(t), found breadth-first over steps that extend s, t or both (an observable
/// event extends both). Deterministic inputs
/// only, and every supervisor event must be a plant event (ModelError otherwise).
Verdict is_normal(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                  const ObservationOptions& options = {});

}  // namespace des
