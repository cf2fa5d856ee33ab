#pragma once
// The supervisor of a formation model: Ramadge-Wonham synthesis over its plant and
// specification, or the rules of the paper's Fig. 3; and the label the controller
// applies first in each region. O(plant) plus the synthesis over plant x spec.

#include <optional>
#include <vector>

#include "abstraction/control/controller.h"
#include "abstraction/model/formation_model.h"
#include "des/synthesis/supcon.h"

namespace abstraction {

enum class SupervisorSource { synthesis, fig3 };

struct FormationSupervisor {
  des::Automaton supervisor;
  des::SupconStats synthesis;  // zeros for the Fig. 3 supervisor
};

FormationSupervisor design_supervisor(const FormationModel& model,
                                      SupervisorSource source = SupervisorSource::synthesis);

/// Throws des::InputError naming `source` (a file, an argument) at "/events" when
/// `supervisor` uses an event the model's plant lacks.
void require_abstraction_events(const FormationModel& model, const des::Automaton& supervisor,
                                const std::string& source);

/// For each region, the label the controller applies when a run starts there (after the
/// region's detection and, in obstacle regions, Ob); nullopt in forbidden regions and
/// where the start has no rank. Leaves the controller reset.
std::vector<std::optional<Label>> entry_labels(const FormationModel& model, Controller& controller);

}  // namespace abstraction
