// Figures of merit of a closed-loop run, from its samples and its switch log.

#include "abstraction/simulation/run_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>


namespace abstraction {

double max_control_step(const SimulationResult& result) {
  double step = 0;
  for (std::size_t k = 1; k < result.samples.size(); ++k)
    step = std::max(step, (result.samples[k].u - result.samples[k - 1].u).norm());
  return step;
}

FormationReach formation_reach(const FormationModel& model, const SimulationResult& run) {
  FormationReach reach;
  for (const LabelSwitch& change : run.switches)
    if (change.label == Label::C0 && model.in_target(change.region)) {
      reach.time = change.t;
      break;
    }
  if (!reach.time) return reach;
  for (const Sample& sample : run.samples)
    if (sample.t > *reach.time && !(sample.region && model.in_target(*sample.region))) {
      reach.left_at = sample.t;
      break;
    }
  return reach;
}

std::string formation_failure(const FormationModel& model, const SimulationResult& run,
                              const FormationReach& reach) {
  std::ostringstream reason;
  if (run.status != SimulationStatus::completed) {
    reason << status_name(run.status) << " at " << run.stop_time << " s: " << run.stop_reason;
    return reason.str();
  }
  for (const Sample& s : run.samples)
    if (s.region && model.forbidden(*s.region)) {
      reason << "entered the forbidden region " << model.partition().region_name(*s.region)
             << " at " << s.t << " s";
      return reason.str();
    }
  if (!reach.time) return "never settled in the target ring";
  if (reach.left_at) reason << "left the target ring at " << *reach.left_at << " s";
  return reason.str();
}

RunSummary summarize_run(const FormationModel& model, const SimulationResult& smoothed,
                         const SimulationResult& unsmoothed) {
  const PolarPartition& partition = model.partition();
  const Vec2& leader = model.scenario().leader;
  RunSummary summary;
  summary.status = std::string(status_name(smoothed.status));
  const FormationReach reach = formation_reach(model, smoothed);
  summary.reach_time = reach.time;
  summary.formation_kept = reach.kept();
  summary.min_leader_distance = std::numeric_limits<double>::infinity();
  for (const Sample& sample : smoothed.samples) {
    if (sample.region && model.forbidden(*sample.region)) summary.entered_forbidden = true;
    summary.min_leader_distance =
        std::min(summary.min_leader_distance, (sample.relative - leader).norm());
  }
  if (!smoothed.samples.empty()) summary.final_distance = smoothed.samples.back().relative.norm();
  summary.max_control_step = max_control_step(smoothed);
  summary.max_control_step_unsmoothed = max_control_step(unsmoothed);
  const des::EventId ob = model.events().obstacle();
  for (const TimedEvent& event : smoothed.events)
    if (event.event == ob) ++summary.ob_events;
  for (const LabelSwitch& change : smoothed.switches) {
    summary.regions.push_back(partition.region_name(change.region));
    summary.labels.emplace_back(label_name(change.label));
  }
  summary.real_air = model.scenario().real_air.declared;
  summary.max_disturbance = model.certified() ? model.certification().least_max_disturbance()
                                              : std::numeric_limits<double>::quiet_NaN();
  if (!smoothed.declarations.empty()) summary.detections = smoothed.declarations.size() - 1;
  summary.chatter = count_chatter(smoothed.declarations);
  return summary;
}

nlohmann::ordered_json to_json(const RunSummary& summary) {
  nlohmann::ordered_json out;
  out["status"] = summary.status;
  out["reach_time_s"] = summary.reach_time ? nlohmann::ordered_json(*summary.reach_time)
                                           : nlohmann::ordered_json(nullptr);
  out["formation_kept"] = summary.formation_kept;
  out["final_distance_m"] = summary.final_distance;
  out["min_leader_distance_m"] = summary.min_leader_distance;
  out["entered_forbidden"] = summary.entered_forbidden;
  out["max_control_step"] = summary.max_control_step;
  out["max_control_step_unsmoothed"] = summary.max_control_step_unsmoothed;
  out["ob_events"] = summary.ob_events;
  out["regions"] = summary.regions;
  out["labels"] = summary.labels;
  if (summary.real_air) {
    out["max_disturbance_mps"] = std::isnan(summary.max_disturbance)
                                     ? nlohmann::ordered_json(nullptr)
                                     : nlohmann::ordered_json(summary.max_disturbance);
    out["detections"] = summary.detections;
    out["chatter"] = summary.chatter;
  }
  return out;
}

nlohmann::ordered_json simulation_line(const FormationModel& model, const SimulationResult& result) {
  nlohmann::ordered_json line;
  line["status"] = std::string(status_name(result.status));
  line["samples"] = result.samples.size();
  line["events"] = result.events.size();
  line["switches"] = result.switches.size();
  line["max_control_step"] = max_control_step(result);
  if (model.scenario().real_air.declared) {
    line["detections"] = result.declarations.empty() ? 0 : result.declarations.size() - 1;
    line["chatter"] = count_chatter(result.declarations);
  }
  return line;
}

}  // namespace abstraction
