// des verify on a team: the library's per-follower verifier and team verifier, printed.

#include "team_verify.h"

#include <iostream>
#include <optional>
#include <vector>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_synthesis.h"
#include "abstraction/team/team_verifier.h"
#include "abstraction/verification/verifier.h"
#include "command.h"
#include "formation_files.h"
#include "team_run.h"

namespace des::cli {

int verify_team_command(abstraction::TeamScenario team, const TeamVerifyArgs& args) {
  abstraction::ModelOptions model_options;
  model_options.assume_certified = args.assume_certified;
  for (const abstraction::TeamMember& member : team.followers)
    if (member.scenario.real_air.declared)
      throw InputError("", "", "a team is verified on the nominal path only: its scenario names real-air keys");
  const abstraction::TeamModel model(std::move(team), model_options);
  abstraction::TeamSynthesisOptions synthesis;
  synthesis.route = parse_team_route(args.synthesis);
  const Stopwatch clock;
  const abstraction::TeamSupervision supervision = abstraction::synthesise_team(model, synthesis);
  if (supervision.empty()) {
    std::cerr << "des: error: the team's supervisor is empty: the followers cannot be forced "
                 "into formation apart from each other and from the leader\n";
    return kPropertyFails;
  }

  abstraction::VerifyOptions regions;
  regions.samples = args.samples;
  regions.seed = args.seed;
  regions.threads = args.threads;
  regions.closed_loop = false;  // the team's flights below are the closed loop
  regions.wind_directions = args.wind_directions;
  regions.air_samples = args.air_samples;
  nlohmann::ordered_json report;
  nlohmann::ordered_json followers = nlohmann::ordered_json::array();
  bool clean = true;
  // A follower whose region checks read what an earlier one's read shares its result.
  std::vector<abstraction::VerifyResult> results;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const abstraction::TeamFollower& f = model.follower(i);
    std::optional<std::size_t> same;
    for (std::size_t j = 0; j < i && !same; ++j)
      if (abstraction::same_region_checks(model.follower(j).model, f.model)) same = j;
    results.push_back(same ? results[*same] : abstraction::verify(f.model, nullptr, regions));
    const abstraction::VerifyResult& result = results.back();
    clean = clean && result.clean();
    nlohmann::ordered_json one = abstraction::verify_report(f.model, regions, result);
    one["name"] = f.name;
    one["shared_with"] = same ? nlohmann::ordered_json(model.follower(*same).name) : nlohmann::ordered_json(nullptr);
    followers.push_back(std::move(one));
    std::cout << f.name << ": " << abstraction::verdict(result)
              << (same ? " (the checks of " + model.follower(*same).name + ", which read the same)" : "") << '\n';
    for (const abstraction::Counterexample& c : result.counterexamples)
      std::cout << "  " << abstraction::check_name(c.check) << ' ' << f.model.partition().region_name(c.region)
                << ' ' << abstraction::label_name(c.label) << " #" << c.index << " from (" << c.initial.x()
                << ", " << c.initial.y() << "): " << c.reason << '\n';
  }

  abstraction::TeamVerifyOptions flights;
  flights.runs = args.samples;
  flights.seed = args.seed;
  flights.threads = args.threads;
  const abstraction::TeamVerifyResult result = abstraction::verify_team(model, supervision, flights);
  clean = clean && result.clean();
  std::cout << "team: " << abstraction::team_verdict(result) << '\n';
  for (const abstraction::TeamCounterexample& c : result.counterexamples) {
    std::cout << "  run #" << c.index << " from";
    for (std::size_t i = 0; i < c.starts.size(); ++i)
      std::cout << (i ? ", " : " ") << model.follower(i).name << " (" << c.starts[i].x() << ", "
                << c.starts[i].y() << ")";
    std::cout << ": " << c.reason << '\n';
  }
  std::cout.flush();

  report["followers"] = std::move(followers);
  report["team"] = abstraction::team_verify_report(model, result);
  report["synthesis"] = abstraction::team_route_name(supervision.route);
  // Not counted when prioritised: each joint start has its own plan.
  report["supervisor_states"] = supervision.states.empty() ? nlohmann::ordered_json(nullptr)
                                                           : nlohmann::ordered_json(supervision.states);
  report["assume_certified"] = args.assume_certified;
  report["threads"] = args.threads;
  report["seconds"] = clock.elapsed_ms() / 1000;
  if (!args.report.empty()) write_json(args.report, report);
  return clean ? kSuccess : kPropertyFails;
}

}  // namespace des::cli
