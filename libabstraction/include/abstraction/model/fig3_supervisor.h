#pragma once
// The supervisor of the paper's Fig. 3 (Karimoddini et al., Section IV), generated for
// any partition from its rules: C0 in the target ring, Cr- elsewhere, Ctheta+ after Ob.
// O(plant states + transitions).

#include "abstraction/model/plant_builder.h"
#include "des/core/automaton.h"

namespace abstraction {

/// The part of the plant reachable when each decision state keeps only its rule's label
/// (a rule whose label is unavailable leaves that decision state without events).
des::Automaton fig3_supervisor(const Abstraction& abstraction);

}  // namespace abstraction
