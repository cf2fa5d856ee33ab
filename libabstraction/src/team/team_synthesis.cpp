// The team's supervisor, modular or monolithic, and its closed loop's ranks; see
// abstraction/team/team_synthesis.h.

#include "abstraction/team/team_synthesis.h"

#include <chrono>

#include "des/support/error.h"
#include "des/synthesis/supcon.h"

namespace abstraction {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The modular closed loop needs no guards: the modules restrict the plants themselves.
des::SymbolicSupervisor unguarded(const std::vector<const des::Automaton*>& components,
                                  std::size_t num_plants) {
  des::SymbolicSupervisor supervisor;
  for (const des::Automaton* c : components) {
    supervisor.component_names.push_back(c->name());
    supervisor.component_states.push_back(c->num_states());
  }
  supervisor.num_plants = num_plants;
  supervisor.alphabet = des::union_alphabet(components);
  supervisor.states = des::DecisionDiagram::kTrue;
  return supervisor;
}

std::vector<TeamModule> local_supervisors(const TeamModel& model) {
  std::vector<TeamModule> modules;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const TeamFollower& f = model.follower(i);
    des::SupconResult local = des::supcon({&f.plant}, {&f.spec});
    modules.push_back({f.name, {i}, std::move(local.supervisor)});
  }
  for (const auto& [i, j] : model.interacting_pairs()) {
    const TeamFollower& a = model.follower(i);
    const TeamFollower& b = model.follower(j);
    des::SupconOptions options;
    options.forbidden = model.separation(i, j, 0, 1);
    options.naming = des::StateNaming::never;
    des::SupconResult local = des::supcon({&a.plant, &b.plant}, {}, options);
    modules.push_back({a.name + "|" + b.name, {i, j}, std::move(local.supervisor)});
  }
  return modules;
}

void monolithic(const TeamModel& model, const TeamSynthesisOptions& options, TeamSupervision& result) {
  std::vector<const des::Automaton*> plants, specs;
  for (std::size_t i = 0; i < model.size(); ++i) {
    plants.push_back(&model.follower(i).plant);
    specs.push_back(&model.follower(i).spec);
  }
  des::SymbolicSupconOptions synthesis;
  synthesis.engine = options.engine;
  for (const auto& [i, j] : model.interacting_pairs()) {
    std::vector<des::ForbiddenStates> patterns = model.separation(i, j, i, j);
    synthesis.forbidden.insert(synthesis.forbidden.end(), patterns.begin(), patterns.end());
  }
  auto start = std::chrono::steady_clock::now();
  des::SymbolicSupconResult supcon = des::symbolic_supcon(plants, specs, synthesis);
  result.seconds.monolithic = seconds_since(start);
  result.route = TeamRoute::monolithic;
  result.modules.clear();
  result.components = plants;
  result.components.insert(result.components.end(), specs.begin(), specs.end());
  result.supervisor = std::move(supcon.supervisor);
  result.bdd_nodes_peak = supcon.stats.bdd_nodes_peak;
  start = std::chrono::steady_clock::now();
  result.ranks = des::symbolic_attractor(result.components, result.supervisor, options.engine);
  result.seconds.ranks = seconds_since(start);
  result.states = supcon.stats.states;
}

}  // namespace

std::string team_route_name(TeamRoute route) {
  switch (route) {
    case TeamRoute::automatic: return "automatic";
    case TeamRoute::modular: return "modular";
    case TeamRoute::monolithic: return "monolithic";
    case TeamRoute::prioritised: return "prioritised";
  }
  throw std::invalid_argument("team_route_name: not a route");
}

TeamRoute team_route(const std::string& name, const std::string& source) {
  for (const TeamRoute route :
       {TeamRoute::automatic, TeamRoute::modular, TeamRoute::monolithic, TeamRoute::prioritised})
    if (team_route_name(route) == name) return route;
  throw des::InputError(source, "",
                        "expected automatic, modular, monolithic or prioritised, not \"" + name + "\"");
}

std::string empty_team_supervisor_reason() {
  return "the team's supervisor is empty: the followers cannot be forced into formation apart "
         "from each other and from the leader";
}

TeamSupervision synthesise_team(const TeamModel& model, const TeamSynthesisOptions& options) {
  TeamSupervision result;
  const TeamRoute route = options.route != TeamRoute::automatic ? options.route
                          : model.size() <= 2                   ? TeamRoute::monolithic
                                                                : TeamRoute::prioritised;
  if (route == TeamRoute::prioritised) {
    result.route = route;
    for (std::size_t i = 0; i < model.size(); ++i) result.components.push_back(&model.follower(i).plant);
    const auto start = std::chrono::steady_clock::now();
    result.planner = std::make_unique<TeamPlanner>(model);
    result.seconds.planner = seconds_since(start);
    result.states.clear();
    return result;
  }
  if (route == TeamRoute::monolithic) {
    monolithic(model, options, result);
    return result;
  }
  result.route = TeamRoute::modular;
  auto start = std::chrono::steady_clock::now();
  result.modules = local_supervisors(model);
  result.seconds.modules = seconds_since(start);
  for (const TeamModule& module : result.modules)
    if (module.supervisor.num_states() == 0) {
      // The conjunction is then empty, and so is the monolithic supervisor it contains.
      return result;
    }
  std::vector<const des::Automaton*> modules;
  for (const TeamModule& module : result.modules) modules.push_back(&module.supervisor);
  des::NonconflictOptions check;
  // The modules' states are numbered as supcon found them, which BDDs encode poorly,
  // so the explicit product goes as far as memory comfortably allows.
  check.explicit_states = options.explicit_states;
  check.symbolic = options.engine;
  start = std::chrono::steady_clock::now();
  result.nonconflict = des::check_nonconflict(modules, check);
  result.seconds.nonconflict = seconds_since(start);
  if (result.nonconflict->verdict != des::ConflictVerdict::nonconflicting) {
    monolithic(model, options, result);
    return result;
  }
  for (std::size_t i = 0; i < model.size(); ++i) result.components.push_back(&model.follower(i).plant);
  result.components.insert(result.components.end(), modules.begin(), modules.end());
  result.supervisor = unguarded(result.components, model.size());
  start = std::chrono::steady_clock::now();
  result.ranks = des::symbolic_attractor(result.components, options.engine);
  result.seconds.ranks = seconds_since(start);
  result.states = result.ranks.reachable_states;
  result.bdd_nodes_peak = result.ranks.bdd_nodes_peak;
  return result;
}

}  // namespace abstraction
