#pragma once
// The figures of merit of a closed-loop formation run (Karimoddini et al., Section V):
// when the follower reaches the target ring, how close it ends, how close it comes to
// the leader, and the largest control step with and without Theorem 3's smoothing.
// O(samples).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/simulation.h"

namespace abstraction {

/// When a run forms: the first time the controller applies C0 in a region of the
/// target ring (the specification's "formed"), and whether every sample after it stays
/// in the target ring. The one definition that the summary and the verifier share.
struct FormationReach {
  std::optional<double> time;     // s; nullopt when the run never forms
  std::optional<double> left_at;  // s: the first later sample outside the target ring
  bool kept() const { return time && !left_at; }
};
FormationReach formation_reach(const FormationModel& model, const SimulationResult& run);

/// Why a run failed to form, in des verify's words (stopped, entered a forbidden region,
/// never settled in the target ring, left it); empty when it formed and kept it.
std::string formation_failure(const FormationModel& model, const SimulationResult& run,
                              const FormationReach& reach);

struct RunSummary {
  std::string status;                      // status_name() of the smoothed run
  std::optional<double> reach_time;        // s: FormationReach::time
  bool formation_kept = false;             // FormationReach::kept()
  double final_distance = 0;               // m: |x| at the last sample
  double min_leader_distance = 0;          // m: least |x - leader| over the samples
  bool entered_forbidden = false;          // a sample lay in a forbidden region
  double max_control_step = 0;             // m/s: largest |u_{k+1} - u_k|, smoothing on
  double max_control_step_unsmoothed = 0;  // the same run with smoothing off
  std::size_t ob_events = 0;
  std::vector<std::string> regions;        // the region of each label switch, in order
  std::vector<std::string> labels;         // the label of each switch, in order
  /// Only for a scenario in real air (and only then in the JSON):
  bool real_air = false;
  double max_disturbance = 0;  // m/s: Certification::least_max_disturbance (NaN: none)
  std::size_t detections = 0;  // region changes the detector declared after t = 0
  std::size_t chatter = 0;     // count_chatter of the declarations
};

/// `smoothed` and `unsmoothed` are the same run of the model with smoothing on and off.
RunSummary summarize_run(const FormationModel& model, const SimulationResult& smoothed,
                         const SimulationResult& unsmoothed);

/// The largest |u_{k+1} - u_k| between consecutive samples.
double max_control_step(const SimulationResult& result);

/// The line des simulate prints: status, samples, events, switches, max_control_step;
/// in real air then detections (region changes declared after t = 0) and chatter.
nlohmann::ordered_json simulation_line(const FormationModel& model, const SimulationResult& result);

/// The summary.json object: reach_time_s (null when never reached), formation_kept,
/// final_distance_m, min_leader_distance_m, entered_forbidden, max_control_step,
/// max_control_step_unsmoothed, ob_events, regions, labels, status; in real air then
/// max_disturbance_mps (null when no label is certified), detections, chatter.
nlohmann::ordered_json to_json(const RunSummary& summary);

}  // namespace abstraction
