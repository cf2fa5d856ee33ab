// des run on one follower, see abstraction/simulation/formation_run.h.

#include "abstraction/simulation/formation_run.h"

#include <nlohmann/json.hpp>

#include "abstraction/control/controller.h"
#include "des/support/number_text.h"

namespace abstraction {

FormationRun run_formation(const FormationModel& model, const FormationRunOptions& options) {
  FormationRun run;
  run.source = options.source;
  SimulationOptions simulation = simulation_options(model.scenario());
  const Vec2 start = flight_start(options.flight, model, simulation);
  run.design = design_supervisor(model, options.source);
  if (run.supervisor_empty()) return run;
  Controller controller(model.plant(), run.design.supervisor);
  run.entry_labels = entry_labels(model, controller);
  run.smoothed = simulate(model, controller, start, simulation);
  simulation.smoothing = false;
  run.unsmoothed = simulate(model, controller, start, simulation);
  run.summary = summarize_run(model, run.smoothed, run.unsmoothed);
  if (run.smoothed.status != SimulationStatus::completed)
    run.failure = "the closed loop stopped at t = " + des::number_text(run.smoothed.stop_time) +
                  " s: " + run.smoothed.stop_reason;
  else if (!run.summary.reach_time || !run.summary.formation_kept || run.summary.entered_forbidden)
    run.failure = "the follower did not reach and keep the formation while avoiding the leader";
  return run;
}

std::string empty_supervisor_reason() {
  return "the supervisor is empty: from some start region the formation cannot be forced "
         "while avoiding the leader";
}

nlohmann::ordered_json to_json(const FormationModel& model, const FormationRun& run) {
  nlohmann::ordered_json summary = to_json(run.summary);
  summary["scenario"] = model.scenario().name;
  summary["supervisor"] = run.source == SupervisorSource::fig3 ? "fig3" : "synthesis";
  summary["supervisor_states"] = run.design.supervisor.num_states();
  summary["supervisor_transitions"] = run.design.supervisor.num_transitions();
  summary["plant_states"] = model.plant().num_states();
  summary["plant_transitions"] = model.plant().num_transitions();
  return summary;
}

nlohmann::ordered_json region_map(const FormationModel& model, const std::vector<std::optional<Label>>& labels) {
  const PolarPartition& partition = model.partition();
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    const RegionIndex index = partition.index(id);
    regions.push_back({{"name", partition.region_name(id)},
                       {"ring", index.ring + 1},
                       {"sector", index.sector + 1},
                       {"forbidden", model.forbidden(id)},
                       {"obstacle", model.obstacle(id)},
                       {"label", labels[id] ? nlohmann::ordered_json(label_name(*labels[id]))
                                            : nlohmann::ordered_json(nullptr)}});
  }
  nlohmann::ordered_json map;
  map["Rm"] = partition.horizon();
  map["nr"] = partition.nr();
  map["ntheta"] = partition.ntheta();
  map["target_ring"] = model.scenario().target_ring + 1;
  map["leader"] = {model.scenario().leader.x(), model.scenario().leader.y()};
  map["safety_radius_m"] = model.scenario().safety_radius;
  map["regions"] = std::move(regions);
  return map;
}

}  // namespace abstraction
