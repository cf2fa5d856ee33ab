#pragma once
// Code generation for the on-board formation controller (Karimoddini et al., Section
// III-A): the closed loop plant || supervisor, the controller's label choice, the
// detector and the actuator with Theorem 3's smoothing, as C99 that computes what
// libabstraction computes, operation for operation. O(regions + closed loop) to generate.

#include <string>
#include <vector>

#include "abstraction/model/formation_model.h"
#include "des/codegen/codegen.h"
#include "des/core/automaton.h"

namespace abstraction {

/// formation_loop.h and formation_loop.c, the closed loop of the model's plant and
/// `supervisor` as des::generate_c writes it (prefix formation_loop), and formation.h
/// and formation.c, whose formation_step(state, t, x, y, &ux, &uy) is the detector,
/// Controller and Actuator (smoothing on, the scenario's transition time) that simulate
/// drives, with every table read from the model and the policy (docs/cli.md, des codegen
/// --formation). Throws des::ModelError when the supervisor is empty, nondeterministic
/// or uses an event the plant lacks, or a table holds a value that is not finite.
std::vector<des::GeneratedFile> generate_formation_c(const FormationModel& model,
                                                     const des::Automaton& supervisor);

}  // namespace abstraction
