#pragma once
// Observability of a supervised closed language K with respect to the plant's L(G), the
// projection P onto observable events and the controllable events (Lin & Wonham 1988;
// Cassandras & Lafortune 2008, 3.7.1): no s, s' in K with P(s) = P(s') and controllable
// sigma such that s sigma is in K while s' sigma is in L(G) \ K. Breadth-first over pairs
// of runs of K that look alike (the M_obs construction): O((n_G n_S)^2 |Sigma| log d).

#include <vector>

#include "des/automaton.h"
#include "des/normality.h"
#include "des/verdict.h"

namespace des {

/// Whether K = L(plants || supervisor) is observable. This is the closed-language
/// condition; the marking condition on Lm is not checked. On failure the witness is
/// s' sigma (in L(G) \ K) and look_alike is s sigma (in K), with P(s) = P(s'); both end
/// with sigma. Deterministic inputs only, every supervisor event a plant event
/// (ModelError otherwise).
Verdict is_observable(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                      const ObservationOptions& options = {});

}  // namespace des
