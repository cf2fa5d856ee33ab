// des run on a team: the library's team model, synthesis, flight and summary, written
// out.

#include "team_run.h"

#include <iostream>

#include "abstraction/certification/certification_report.h"
#include "abstraction/simulation/formation_run.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_run.h"
#include "command.h"
#include "des/io/guards_format.h"
#include "des/support/output_directory.h"
#include "formation_files.h"

namespace des::cli {

TeamRunOutcome run_team(abstraction::TeamScenario team, const TeamRunArgs& args) {
  abstraction::TeamRunOptions options;
  options.route = abstraction::team_route(args.synthesis, "--synthesis");
  options.duration = args.duration;
  std::vector<std::string> names;
  for (const abstraction::TeamMember& member : team.followers) names.push_back(member.name);
  OutputDirectory output(args.out, run_ownership(names));
  abstraction::require_nominal_team(team, "flown");
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  const abstraction::TeamModel model(std::move(team), model_options);
  const abstraction::TeamRun run = abstraction::run_team_formation(model, options);
  if (run.supervisor_empty()) {
    std::cerr << "des: error: " << abstraction::empty_team_supervisor_reason() << '\n';
    return {kPropertyFails, nullptr};
  }
  if (!run.note.empty()) std::cerr << "des: note: " << run.note << '\n';
  for (std::size_t i = 0; i < model.size(); ++i) {
    const abstraction::TeamFollower& f = model.follower(i);
    const auto in = [&](const char* name) { return output.stage(f.name + "/" + name); };
    write_result(in("plant.json"), f.plant);
    write_result(in("spec.json"), f.spec);
    write_json(in("certification.json"),
               abstraction::certification_report(f.model.partition(), f.model.certification()));
    // Entry labels are the joint state's, not a region's: none are drawn.
    write_json(in("regions.json"),
               abstraction::region_map(f.model, std::vector<std::optional<abstraction::Label>>(f.model.partition().num_regions())));
    write_simulation(in("run.csv"), f.model, run.smoothed.followers[i]);
    write_simulation(in("run.json"), f.model, run.smoothed.followers[i]);
    write_simulation(in("run_unsmoothed.csv"), f.model, run.unsmoothed.followers[i]);
    write_json(in("summary.json"), abstraction::follower_summary(model, run, i));
  }
  const abstraction::TeamSupervision& supervision = run.supervision;
  if (supervision.route == abstraction::TeamRoute::modular) {
    for (const abstraction::TeamModule& module : supervision.modules)
      write_result(output.stage("supervisors/" + module.name + ".json"), module.supervisor);
  } else if (supervision.route == abstraction::TeamRoute::monolithic) {
    output.write("guards.json", [&](std::ostream& stream) {
      write_guards_json(stream, supervision.supervisor, supervision.components);
    });
  }
  write_json(output.stage("team.json"), abstraction::team_record(model, run));
  TeamRunOutcome outcome{run.failure.empty() ? kSuccess : kPropertyFails, abstraction::to_json(model, run)};
  write_json(output.stage("summary.json"), outcome.summary);
  add_figures(output, names);
  output.commit();
  if (!run.failure.empty()) std::cerr << "des: " << run.failure << '\n';
  return outcome;
}

}  // namespace des::cli
