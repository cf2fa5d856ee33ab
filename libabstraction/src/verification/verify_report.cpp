// The verifier's verdict and report (see abstraction/verification/verifier.h): names,
// per-label summaries, the step control, the checks' totals and counterexamples.
// O(labels + counterexamples).

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "abstraction/verification/verifier.h"
#include "des/support/number_text.h"
#include "verification/sampling.h"

namespace abstraction {

std::string_view check_name(Check check) {
  switch (check) {
    case Check::region: return "region";
    case Check::finite_exit: return "finite_exit";
    case Check::transition: return "transition";
    case Check::air: return "air";
    case Check::closed_loop: return "closed_loop";
  }
  throw std::invalid_argument("check_name: not a check");
}

std::string verdict(const VerifyResult& result) {
  const std::string samples = std::to_string(result.trajectories()) + " samples";
  if (result.clean()) return "no counterexample in " + samples;
  std::vector<std::string> findings;
  if (!result.bisimilar) findings.push_back("the observed moves are not bisimilar to the abstraction");
  for (const EmptyCheck& empty : result.empty_checks)
    findings.push_back("the " + std::string(check_name(empty.check)) +
                       " check had nothing to sample: " + empty.reason);
  std::string text = result.violations == 0
                         ? "no counterexample in " + samples + ", but "
                         : std::to_string(result.violations) + " violations in " + samples +
                               (findings.empty() ? "" : "; ");
  for (std::size_t k = 0; k < findings.size(); ++k) text += (k ? "; " : "") + findings[k];
  return text;
}

nlohmann::ordered_json verify_report(const FormationModel& model, const VerifyOptions& options,
                                     const VerifyResult& result) {
  const Scenario& scenario = model.scenario();
  using nlohmann::ordered_json;
  const auto number = [](double value) {
    return std::isfinite(value) ? ordered_json(value) : ordered_json(nullptr);
  };
  const PolarPartition& partition = scenario.partition;
  ordered_json report;
  report["scenario"] = scenario.name;
  report["seed"] = options.seed;
  report["samples"] = options.samples;
  report["trajectories"] = result.trajectories();
  report["region_trajectories"] = result.region_trajectories;
  report["transition_trajectories"] = result.transition_trajectories;
  report["equilibria_checked"] = result.equilibria_checked;
  ordered_json labels = ordered_json::object();
  for (Label label : kLabels) {
    const LabelSummary& s = result.labels[static_cast<int>(label)];
    labels[std::string(label_name(label))] = {
        {"regions", s.regions},
        {"trajectories", s.trajectories},
        {"worst_margin", number(s.worst_margin)},
        {"largest_exit_time_bound_s", label == Label::C0 ? ordered_json(nullptr)
                                                         : number(s.largest_bound)},
        {"largest_exit_time_s", s.largest_exit_time},
        {"largest_time_over_bound", s.largest_bound_ratio}};
  }
  report["labels"] = labels;
  const StepControl& step = result.step;
  report["step_control"] = {
      {"integrator", "RK4, fixed step"},
      {"step", "min(ring width, middle arc) / (largest vertex speed x " +
                   std::to_string(step.steps_per_region) + ")"},
      {"crossing", "regula falsi (Illinois) on the sub-step length to " +
                       des::number_text(step.bisection_fraction) + " of the step"},
      {"exit_edges", "the boundary functions above -4 x speed x bracket at the crossing (both "
                     "incident edges near a corner)"},
      {"exit_label_cap", des::number_text(step.cap_factor) + " x the exit-time bound when certified, "
                         "else " + des::number_text(step.uncertified_cap) +
                         " crossing times (ring width plus outer arc over the speed); smooth "
                         "transitions add the transition time"},
      {"invariant_horizon", des::number_text(step.invariant_horizon) +
                                " crossing times under C0, or until a step moves less than " +
                                des::number_text(step.rest_fraction) + " x speed x step"},
      {"entry_invariant_horizon", "C0 entered during a rotation: the transition time plus " +
                                      des::number_text(step.entry_invariant_horizon) +
                                      " crossing times"},
      {"edge_offset", kEdgeOffset},
      {"entry_offset", kEntryOffset}};
  report["bisimulation"] = {{"bisimilar", result.bisimilar},
                            {"blocks", result.blocks},
                            {"explanation", result.bisimulation}};
  report["closed_loop"] = {{"runs", result.closed_loop_runs},
                           {"skipped", result.closed_loop_skipped},
                           {"largest_reach_time_s", result.largest_reach_time},
                           {"largest_reach_bound_s", number(result.largest_reach_bound)},
                           {"largest_control_step", result.largest_control_step},
                           {"largest_step_over_bound", result.largest_step_ratio}};
  if (scenario.real_air.declared)
    report["real_air"] = {
        {"disturbance_bound_mps", scenario.real_air.disturbance_bound},
        {"wind_directions", options.wind_directions},
        {"wind_trajectories", result.wind_trajectories},
        {"largest_time_over_wind_bound", result.largest_wind_bound_ratio},
        {"air_samples", options.air_samples},
        {"air_trajectories", result.air_trajectories},
        {"position_noise_m", scenario.real_air.position_noise},
        {"detector_hysteresis_m", scenario.real_air.hysteresis},
        {"regulation_lag_s", scenario.real_air.regulation_lag},
        {"closed_loop", "each run with its own realisation_seed and noise_seed"}};
  report["violations"] = result.violations;
  ordered_json examples = ordered_json::array();
  for (const Counterexample& c : result.counterexamples) {
    ordered_json example = {{"check", check_name(c.check)},
                            {"region", partition.region_name(c.region)},
                            {"label", label_name(c.label)},
                            {"index", c.index},
                            {"initial", {c.initial.x(), c.initial.y()}},
                            {"trace", c.trace},
                            {"reason", c.reason}};
    if (c.wind) {
      example["wind"] = {c.wind->x(), c.wind->y()};
      example["wind_direction"] = c.wind_direction;
    }
    if (c.realisation_seed) example["realisation_seed"] = *c.realisation_seed;
    if (c.noise_seed) example["noise_seed"] = *c.noise_seed;
    examples.push_back(example);
  }
  report["counterexamples"] = examples;
  ordered_json empty_checks = ordered_json::array();
  for (const EmptyCheck& empty : result.empty_checks)
    empty_checks.push_back({{"check", check_name(empty.check)}, {"reason", empty.reason}});
  report["empty_checks"] = std::move(empty_checks);
  report["verdict"] = verdict(result);
  return report;
}

}  // namespace abstraction
