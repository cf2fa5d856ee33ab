#pragma once
// Observability of the language K = Lm(G || S) of a supervised plant (Lin & Wonham 1988;
// Cassandras & Lafortune 2008, 3.7.1) with respect to L(G), Lm(G), the projection P onto
// observable events and the controllable events: for all s, s' in the closed behaviour
// with P(s) = P(s'), (closed condition) no controllable sigma has s sigma in it while
// s' sigma is in L(G) outside it, and (marking condition) s in K and s' in Lm(G) imply
// s' in K. Breadth-first over pairs of runs of the closed loop that look alike (the
// M_obs construction): O((n_G n_S)^2 |Sigma| log d).

#include <vector>

#include "des/checks/normality.h"
#include "des/core/automaton.h"
#include "des/core/verdict.h"

namespace des {

/// Whether K = Lm(plants || supervisor) is observable; the closed behaviour is
/// L(plants || supervisor), the closure of K when the closed loop is nonblocking. Both
/// conditions are checked unless options.closed_only. A closed-condition failure has as
/// witness s' sigma (in L(G) outside the closed behaviour) and as look_alike s sigma
/// (inside it), with P(s) = P(s'); both end with sigma. A marking-condition failure has
/// as witness s' (in Lm(G) \ K, inside the closed behaviour) and as look_alike s (in K),
/// P(s) = P(s'); its explanation names the marking condition. Whichever violation the
/// breadth-first search meets first is reported. Deterministic inputs only, every
/// supervisor event a plant event (ModelError otherwise).
Verdict is_observable(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                      const ObservationOptions& options = {});

}  // namespace des
