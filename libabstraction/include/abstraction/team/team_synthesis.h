#pragma once
// The team's supervisor, by one of two routes. Modular (de Queiroz & Cury 2000): one
// local supervisor per follower (its plant and formation specification) and one per
// interacting pair (the two plants, their conflicting regions forbidden), proved
// nonconflicting by des::check_nonconflict; their conjunction is then the monolithic
// supervisor. Monolithic: des::symbolic_supcon over all plants and specifications with
// every pair's separation forbidden, the fallback when the modules conflict. Then the
// closed loop's attractor ranks (des/symbolic/symbolic_attractor.h), the team controller's
// progress bound. Cost: the local products (each pair about 1.4 * 10^6 states on the
// paper's partition) or the BDD sizes, plus the nonconflict check. Prioritised: no joint
// supervisor, the team plan of abstraction/team/team_plan.h from each joint start instead.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_plan.h"
#include "des/checks/nonconflict.h"
#include "des/core/automaton.h"
#include "des/symbolic/symbolic_attractor.h"
#include "des/symbolic/symbolic_supcon.h"

namespace abstraction {

enum class TeamRoute { automatic, modular, monolithic, prioritised };

/// "automatic", "modular", "monolithic", "prioritised".
std::string team_route_name(TeamRoute route);
/// The route of that name; throws des::InputError naming `source` (an option, a key)
/// for any other.
TeamRoute team_route(const std::string& name, const std::string& source);

struct TeamSynthesisOptions {
  /// modular: the local supervisors, and the monolithic one when they conflict (or the
  /// check cannot decide), the check kept in the result. prioritised: the followers fly
  /// in waves (abstraction/team/team_plan.h). automatic: monolithic for two followers, since
  /// the modular closed loop's ranks cost more on BDDs (the modules' states are numbered
  /// as supcon found them), and prioritised for three or more, whose joint sets do not
  /// fit (docs/benchmarks.md, "Teams").
  TeamRoute route = TeamRoute::automatic;
  des::SymbolicOptions engine;
  /// The nonconflict check's explicit product bound (des::NonconflictOptions).
  std::size_t explicit_states = 8'000'000;
};

struct TeamModule {
  std::string name;                   // "<follower>" or "<follower>|<follower>"
  std::vector<std::size_t> followers;  // whose plants it was synthesised over
  des::Automaton supervisor;
};

/// Refers to the model's plants and specifications and to its own modules: moved, never
/// copied.
struct TeamSupervision {
  TeamSupervision() = default;
  TeamSupervision(TeamSupervision&&) = default;
  TeamSupervision& operator=(TeamSupervision&&) = default;
  TeamSupervision(const TeamSupervision&) = delete;
  TeamSupervision& operator=(const TeamSupervision&) = delete;

  TeamRoute route = TeamRoute::modular;  // the one used: modular, monolithic or prioritised
  std::vector<TeamModule> modules;       // modular: the local supervisors
  /// The closed loop as components: the followers' team plants (component i is
  /// follower i), then the modules (modular) or the specifications (monolithic).
  std::vector<const des::Automaton*> components;
  /// Guards over the components: the synthesis's (monolithic), none (modular, where the
  /// modules already restrict the plants).
  des::SymbolicSupervisor supervisor;
  des::SymbolicRanks ranks;
  /// The modular route's nonconflict check, also when it failed and the monolithic
  /// supervisor replaced the modules.
  std::optional<des::NonconflictResult> nonconflict;
  /// Prioritised: the plans' planner (the components are the plants, no guards, no
  /// ranks).
  std::unique_ptr<TeamPlanner> planner;
  /// The closed loop's reachable states, exact decimal; not counted (empty) when
  /// prioritised, where each joint start has its own plan.
  std::string states = "0";
  /// No joint start is admitted (never known in advance when prioritised).
  bool empty() const { return states == "0"; }
  std::size_t bdd_nodes_peak = 0;
  /// Wall-clock seconds of each stage (0 for a stage not run).
  struct Seconds {
    double modules = 0, nonconflict = 0, monolithic = 0, ranks = 0, planner = 0;
  } seconds;
};

/// The refusal of a run or a verification whose team supervisor is empty.
std::string empty_team_supervisor_reason();

/// An empty local supervisor gives an empty result (the conjunction, which holds the
/// monolithic supervisor, is empty). Throws what the engines throw (des::ResourceLimit
/// for a full node table).
TeamSupervision synthesise_team(const TeamModel& model, const TeamSynthesisOptions& options = {});

}  // namespace abstraction
