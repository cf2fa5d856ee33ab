// The design chain of des run / des abstract: certification, abstraction, supervisor.

#include "abstraction/formation_design.h"

#include <string>
#include <vector>

#include "des/error.h"

namespace abstraction {

ScenarioAbstraction abstract_scenario(const Scenario& scenario, const DesignOptions& options) {
  ScenarioAbstraction result;
  result.certification = certify(scenario.partition, scenario.tables, scenario.bound);
  if (options.assume_certified) result.certification.assume_certified(scenario.partition);
  AbstractionOptions abstraction_options;
  abstraction_options.target_ring = scenario.target_ring;
  abstraction_options.state_names = options.state_names;
  result.abstraction = build_abstraction(
      scenario.partition, result.certification,
      forbidden_regions(scenario.partition, scenario.leader, scenario.safety_radius),
      abstraction_options);
  return result;
}

FormationDesign design_formation(const Scenario& scenario, const DesignOptions& options) {
  FormationDesign design;
  static_cast<ScenarioAbstraction&>(design) = abstract_scenario(scenario, options);
  if (options.source == SupervisorSource::fig3) {
    design.supervisor = fig3_supervisor(design.abstraction);
  } else {
    const std::vector<const des::Automaton*> plant{&design.abstraction.plant};
    const std::vector<const des::Automaton*> spec{&design.abstraction.spec};
    des::SupconResult result = des::supcon(plant, spec);
    design.supervisor = std::move(result.supervisor);
    design.supervisor.set_name(scenario.name.empty() ? "supervisor" : scenario.name + "_supervisor");
    design.synthesis = result.stats;
  }
  return design;
}

std::vector<std::optional<Label>> entry_labels(const Abstraction& abstraction,
                                               const PolarPartition& partition,
                                               Controller& controller) {
  std::vector<std::optional<Label>> labels(partition.num_regions());
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    if (abstraction.forbidden[id]) continue;
    controller.reset();
    try {
      controller.observe(detection_event(partition, id));
      if (abstraction.obstacle[id]) controller.observe(kObstacleEvent);
    } catch (const des::ModelError&) {
      continue;  // the supervisor does not serve this start
    }
    if (controller.rank()) labels[id] = controller.decide();
  }
  controller.reset();
  return labels;
}

}  // namespace abstraction
