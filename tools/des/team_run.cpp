// des run on a team: the library's team model, synthesis, flight and summary, written
// out.

#include "team_run.h"

#include <iostream>

#include "abstraction/simulation/run_directory.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_run.h"
#include "command.h"
#include "des/support/output_directory.h"
#include "formation_files.h"

namespace des::cli {

TeamRunOutcome run_team(abstraction::TeamScenario team, const TeamRunArgs& args) {
  abstraction::TeamRunOptions options;
  options.route = abstraction::team_route(args.synthesis, "--synthesis");
  options.duration = args.duration;
  std::vector<std::string> names;
  for (const abstraction::TeamMember& member : team.followers) names.push_back(member.name);
  OutputDirectory output(args.out, abstraction::run_ownership(names));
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
  TeamRunOutcome outcome{run.failure.empty() ? kSuccess : kPropertyFails, abstraction::to_json(model, run)};
  abstraction::stage_team_run(output, model, run);
  output.commit();
  if (!run.failure.empty()) std::cerr << "des: " << run.failure << '\n';
  return outcome;
}

}  // namespace des::cli
