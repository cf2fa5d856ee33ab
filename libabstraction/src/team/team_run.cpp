// des run on a team, see abstraction/team/team_run.h.

#include "abstraction/team/team_run.h"

#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/simulation/run_directory.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/team/team_refinement.h"
#include "des/io/automaton_io.h"
#include "des/io/guards_format.h"
#include "des/support/number_text.h"

namespace abstraction {

TeamRun run_team_formation(const TeamModel& model, const TeamRunOptions& options) {
  require_nominal_team(model.scenario(), "flown");
  std::vector<Vec2> starts;
  for (const TeamMember& member : model.scenario().followers) starts.push_back(member.scenario.follower_start);
  TeamRun run;
  TeamSynthesisOptions synthesis;
  synthesis.route = options.route;
  run.supervision = synthesise_team(model, synthesis);
  if (run.supervisor_empty()) return run;
  SimulationOptions simulation = simulation_options(model.follower(0).model.scenario());
  if (options.duration) simulation.duration = *options.duration;
  run.duration = simulation.duration;
  // Prioritised: the plan from the file's joint start, which both flights follow, on
  // finer partitions where the file's cannot separate it.
  if (run.supervision.planner) {
    RefinedStart refined = TeamRefiner(model).plan_start(starts);
    run.planned = std::move(refined.planned);
    run.refined_reasons = std::move(refined.reasons);
    if (refined.refined()) {
      run.refined = std::move(refined.model);
      run.supervision = synthesise_team(*run.refined, synthesis);
    }
    if (run.planned->plan && run.planned->time_bound > simulation.duration)
      run.note = "the plan may need up to " + des::number_text(run.planned->time_bound) +
                 " s of flight, and the run lasts " + des::number_text(simulation.duration) +
                 " s (duration_s, --duration)";
  }
  const PlannedStart* plan = run.planned ? &*run.planned : nullptr;
  const TeamModel& flown = run.flown(model);
  run.smoothed = simulate_team(flown, run.supervision, starts, simulation, plan);
  simulation.smoothing = false;
  run.unsmoothed = simulate_team(flown, run.supervision, starts, simulation, plan);
  run.summary = summarize_team(flown, run.supervision, run.smoothed, run.unsmoothed);
  if (run.summary.succeeded()) return run;
  const TeamSummary& s = run.summary;
  if (run.smoothed.status != SimulationStatus::completed)
    run.failure = "the team's closed loop stopped at t = " + des::number_text(run.smoothed.stop_time) +
                  " s: " + run.smoothed.stop_reason;
  else if (s.min_separation < s.separation)
    run.failure = "two followers came " + des::number_text(s.min_separation) +
                  " m apart, closer than the separation " + des::number_text(s.separation) + " m";
  else if (s.entered_forbidden)
    run.failure = "a follower entered a region the leader forbids";
  else
    run.failure = "the team did not reach and keep its formation within the run's " +
                  des::number_text(run.duration) + " s";
  return run;
}

nlohmann::ordered_json to_json(const TeamModel& file_model, const TeamRun& run) {
  nlohmann::ordered_json summary = to_json(run.summary);
  summary["scenario"] = file_model.scenario().name;
  return summary;
}

nlohmann::ordered_json follower_summary(const TeamModel& file_model, const TeamRun& run, std::size_t i) {
  nlohmann::ordered_json single = to_json(run.summary.followers[i]);
  single["name"] = file_model.follower(i).name;
  return single;
}

nlohmann::ordered_json team_record(const TeamModel& file_model, const TeamRun& team_run) {
  using json = nlohmann::ordered_json;
  const TeamModel& model = team_run.flown(file_model);
  const TeamSupervision& supervision = team_run.supervision;
  const TeamSimulationResult& run = team_run.smoothed;
  json record;
  record["plan"] = team_run.planned ? to_json(model, *team_run.planned) : json(nullptr);
  // What flew, or would have: enough to draw a refused team.
  json followers = json::array();
  for (std::size_t i = 0; i < model.size(); ++i) {
    const TeamFollower& f = model.follower(i);
    const TeamMember& member = model.scenario().followers[i];
    const PolarPartition& partition = f.model.partition();
    const std::optional<RegionId> start = partition.locate(member.scenario.follower_start);
    followers.push_back({{"name", f.name},
                         {"offset", {f.offset.x(), f.offset.y()}},
                         {"start", {member.start.x(), member.start.y()}},
                         {"start_region", start ? json(partition.region_name(*start)) : json(nullptr)},
                         {"partition", {{"Rm", partition.horizon()}, {"nr", partition.nr()}, {"ntheta", partition.ntheta()}}},
                         {"refined", i < team_run.refined_reasons.size() && !team_run.refined_reasons[i].empty()
                                         ? json(team_run.refined_reasons[i]) : json(nullptr)}});
  }
  record["followers"] = std::move(followers);
  json modules = json::array();
  for (const TeamModule& module : supervision.modules)
    modules.push_back({{"name", module.name},
                       {"states", module.supervisor.num_states()},
                       {"transitions", module.supervisor.num_transitions()}});
  record["modules"] = std::move(modules);
  record["seconds"] = {{"modules", supervision.seconds.modules},
                       {"nonconflict", supervision.seconds.nonconflict},
                       {"monolithic", supervision.seconds.monolithic},
                       {"ranks", supervision.seconds.ranks},
                       {"planner", supervision.seconds.planner}};
  record["ranks"] = {{"layers", supervision.ranks.layers.size()},
                     {"ranked_states", supervision.ranks.ranked_states},
                     {"bdd_nodes_peak", supervision.bdd_nodes_peak}};
  if (supervision.nonconflict) {
    const des::NonconflictResult& check = *supervision.nonconflict;
    record["nonconflict"] = {
        {"verdict", check.verdict == des::ConflictVerdict::nonconflicting ? "nonconflicting"
                    : check.verdict == des::ConflictVerdict::conflicting  ? "conflicting"
                                                                          : "unknown"},
        {"method", check.method},
        {"witness", check.detail.witness},
        {"explanation", check.detail.explanation}};
  }
  json pairs = json::array();
  for (const auto& [i, j] : model.interacting_pairs())
    pairs.push_back({{"followers", {model.follower(i).name, model.follower(j).name}},
                     {"conflicting_region_pairs", model.conflicts(i, j).size()}});
  record["interacting_pairs"] = std::move(pairs);
  json trace = json::array();
  for (const TeamStep& step : run.trace) trace.push_back({{"t", step.t}, {"event", step.event}});
  record["trace"] = std::move(trace);
  json waits = json::array();
  for (const TeamWait& wait : run.waits)
    waits.push_back({{"t", wait.t},
                     {"follower", model.follower(wait.follower).name},
                     {"region", model.follower(wait.follower).model.partition().region_name(wait.region)}});
  record["waits"] = std::move(waits);
  record["stop"] = run.status == SimulationStatus::completed
                       ? json(nullptr)
                       : json({{"t", run.stop_time}, {"reason", run.stop_reason}});
  return record;
}

void stage_team_run(des::OutputDirectory& output, const TeamModel& file_model, const TeamRun& run) {
  const TeamModel& model = run.flown(file_model);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const TeamFollower& f = model.follower(i);
    names.push_back(f.name);
    // Entry labels are the joint state's, not a region's: none are drawn.
    stage_follower_files(output, f.name + "/", f.model, f.plant, f.spec, nullptr,
                         std::vector<std::optional<Label>>(f.model.partition().num_regions()),
                         run.smoothed.followers[i], run.unsmoothed.followers[i]);
    stage_json(output, f.name + "/summary.json", follower_summary(model, run, i));
  }
  const TeamSupervision& supervision = run.supervision;
  if (supervision.route == TeamRoute::modular) {
    for (const TeamModule& module : supervision.modules)
      des::write_automaton_file(output.stage("supervisors/" + module.name + ".json"), module.supervisor);
  } else if (supervision.route == TeamRoute::monolithic) {
    output.write("guards.json", [&](std::ostream& stream) {
      des::write_guards_json(stream, supervision.supervisor, supervision.components);
    });
  }
  stage_json(output, "team.json", team_record(file_model, run));
  stage_json(output, "summary.json", to_json(file_model, run));
  add_figures(output, names);
}

}  // namespace abstraction
