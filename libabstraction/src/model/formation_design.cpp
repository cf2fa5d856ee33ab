// The supervisor of a formation model (synthesis or Fig. 3) and the controller's first
// label in each region.

#include "abstraction/model/formation_design.h"

#include "abstraction/control/detector.h"
#include "abstraction/model/fig3_supervisor.h"
#include "des/support/error.h"

namespace abstraction {

FormationSupervisor design_supervisor(const FormationModel& model, SupervisorSource source) {
  FormationSupervisor design;
  const Abstraction& abstraction = model.abstraction();
  if (source == SupervisorSource::fig3) {
    design.supervisor = fig3_supervisor(abstraction);
    return design;
  }
  des::SupconResult result = des::supcon({&abstraction.plant}, {&abstraction.spec});
  design.supervisor = std::move(result.supervisor);
  const std::string& name = model.scenario().name;
  design.supervisor.set_name(name.empty() ? "supervisor" : name + "_supervisor");
  design.synthesis = result.stats;
  return design;
}

void require_abstraction_events(const FormationModel& model, const des::Automaton& supervisor,
                                const std::string& source) {
  for (const des::Event& event : supervisor.alphabet())
    if (!model.plant().alphabet().contains(event.name))
      throw des::InputError(source, "/events",
                            "event \"" + event.name + "\" is not an event of the abstraction");
}

std::vector<std::optional<Label>> entry_labels(const FormationModel& model, Controller& controller) {
  const Detector detector(model);
  std::vector<std::optional<Label>> labels(model.partition().num_regions());
  for (RegionId id = 0; id < labels.size(); ++id) {
    if (model.forbidden(id)) continue;
    controller.reset();
    try {
      for (const des::EventId event : detector.events(id)) controller.observe(event);
    } catch (const des::ModelError&) {
      continue;  // the supervisor does not serve this start
    }
    if (controller.rank()) labels[id] = controller.decide();
  }
  controller.reset();
  return labels;
}

}  // namespace abstraction
