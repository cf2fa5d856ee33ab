// des run on a team: the library's team model, synthesis, flight and summary, written
// out.

#include "team_run.h"

#include <iostream>

#include "abstraction/certification/certification_report.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_plan.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_summary.h"
#include "abstraction/team/team_synthesis.h"
#include "command.h"
#include "des/io/guards_format.h"
#include "des/support/output_directory.h"
#include "formation_files.h"

namespace des::cli {

namespace {

nlohmann::ordered_json team_record(const abstraction::TeamModel& model,
                                   const abstraction::TeamSupervision& supervision,
                                   const abstraction::TeamSimulationResult& run, nlohmann::ordered_json plan) {
  using json = nlohmann::ordered_json;
  json record;
  record["plan"] = std::move(plan);
  json modules = json::array();
  for (const abstraction::TeamModule& module : supervision.modules)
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
  for (const abstraction::TeamStep& step : run.trace) trace.push_back({{"t", step.t}, {"event", step.event}});
  record["trace"] = std::move(trace);
  json waits = json::array();
  for (const abstraction::TeamWait& wait : run.waits)
    waits.push_back({{"t", wait.t},
                     {"follower", model.follower(wait.follower).name},
                     {"region", model.follower(wait.follower).model.partition().region_name(wait.region)}});
  record["waits"] = std::move(waits);
  record["stop"] = run.status == abstraction::SimulationStatus::completed
                       ? json(nullptr)
                       : json({{"t", run.stop_time}, {"reason", run.stop_reason}});
  return record;
}

}  // namespace

abstraction::TeamRoute parse_team_route(const std::string& name) {
  for (const abstraction::TeamRoute route :
       {abstraction::TeamRoute::automatic, abstraction::TeamRoute::modular, abstraction::TeamRoute::monolithic,
        abstraction::TeamRoute::prioritised})
    if (abstraction::team_route_name(route) == name) return route;
  throw InputError("--synthesis", "", "expected automatic, modular, monolithic or prioritised, not \"" + name + "\"");
}

TeamRunOutcome run_team(abstraction::TeamScenario team, const TeamRunArgs& args) {
  const abstraction::TeamRoute route = parse_team_route(args.synthesis);
  std::vector<std::string> names;
  for (const abstraction::TeamMember& member : team.followers) names.push_back(member.name);
  OutputDirectory output(args.out, run_ownership(names));
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  std::vector<abstraction::Vec2> starts;
  for (const abstraction::TeamMember& member : team.followers) {
    if (member.scenario.real_air.declared)
      throw InputError("", "", "a team is flown on the nominal path only: its scenario names real-air keys");
    starts.push_back(member.scenario.follower_start);
  }
  const abstraction::TeamModel model(std::move(team), model_options);
  abstraction::TeamSynthesisOptions synthesis;
  synthesis.route = route;
  const abstraction::TeamSupervision supervision = abstraction::synthesise_team(model, synthesis);
  if (supervision.empty()) {
    std::cerr << "des: error: the team's supervisor is empty: the followers cannot be forced "
                 "into formation apart from each other and from the leader\n";
    return {kPropertyFails, nullptr};
  }
  abstraction::SimulationOptions simulation =
      abstraction::simulation_options(model.follower(0).model.scenario());
  if (args.duration) simulation.duration = *args.duration;
  // Prioritised: the plan from the file's joint start, which the controller follows.
  nlohmann::ordered_json plan_record;
  std::optional<abstraction::PlannedStart> planned;
  if (supervision.planner) {
    planned = supervision.planner->plan_start(starts);
    plan_record = abstraction::to_json(model, *planned);
    if (planned->plan && planned->time_bound > simulation.duration)
      std::cerr << "des: note: the plan may need up to " << planned->time_bound
                << " s of flight, and the run lasts " << simulation.duration
                << " s (duration_s, --duration)\n";
  }
  const abstraction::PlannedStart* plan = planned ? &*planned : nullptr;
  const abstraction::TeamSimulationResult smoothed =
      abstraction::simulate_team(model, supervision, starts, simulation, plan);
  simulation.smoothing = false;
  const abstraction::TeamSimulationResult unsmoothed =
      abstraction::simulate_team(model, supervision, starts, simulation, plan);
  const abstraction::TeamSummary summary = abstraction::summarize_team(model, supervision, smoothed, unsmoothed);

  for (std::size_t i = 0; i < model.size(); ++i) {
    const abstraction::TeamFollower& f = model.follower(i);
    const auto in = [&](const char* name) { return output.stage(f.name + "/" + name); };
    write_result(in("plant.json"), f.plant);
    write_result(in("spec.json"), f.spec);
    write_json(in("certification.json"),
               abstraction::certification_report(f.model.partition(), f.model.certification()));
    // Entry labels are the joint state's, not a region's: none are drawn.
    write_json(in("regions.json"),
               region_map(f.model, std::vector<std::optional<abstraction::Label>>(f.model.partition().num_regions())));
    write_simulation(in("run.csv"), f.model, smoothed.followers[i]);
    write_simulation(in("run.json"), f.model, smoothed.followers[i]);
    write_simulation(in("run_unsmoothed.csv"), f.model, unsmoothed.followers[i]);
    nlohmann::ordered_json single = abstraction::to_json(summary.followers[i]);
    single["name"] = f.name;
    write_json(in("summary.json"), single);
  }
  if (supervision.route == abstraction::TeamRoute::modular) {
    for (const abstraction::TeamModule& module : supervision.modules)
      write_result(output.stage("supervisors/" + module.name + ".json"), module.supervisor);
  } else if (supervision.route == abstraction::TeamRoute::monolithic) {
    output.write("guards.json", [&](std::ostream& stream) {
      write_guards_json(stream, supervision.supervisor, supervision.components);
    });
  }
  write_json(output.stage("team.json"), team_record(model, supervision, smoothed, std::move(plan_record)));

  TeamRunOutcome outcome;
  outcome.summary = abstraction::to_json(summary);
  outcome.summary["scenario"] = model.scenario().name;
  write_json(output.stage("summary.json"), outcome.summary);
  add_figures(output, names);
  output.commit();
  if (!summary.succeeded()) {
    if (smoothed.status != abstraction::SimulationStatus::completed)
      std::cerr << "des: the team's closed loop stopped at t = " << smoothed.stop_time
                << " s: " << smoothed.stop_reason << '\n';
    else if (summary.min_separation < summary.separation)
      std::cerr << "des: two followers came " << summary.min_separation << " m apart, closer than the separation "
                << summary.separation << " m\n";
    else if (summary.entered_forbidden)
      std::cerr << "des: a follower entered a region the leader forbids\n";
    else
      std::cerr << "des: the team did not reach and keep its formation within the run's " << simulation.duration
                << " s\n";
    outcome.code = kPropertyFails;
  }
  return outcome;
}

}  // namespace des::cli
