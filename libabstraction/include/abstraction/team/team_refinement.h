#pragma once
// Refinement where a team's regions are too coarse to separate a joint start: when the
// prioritised plan (abstraction/team/team_plan.h) refuses, the partitions of the
// followers its refusal names are split uniformly, every ring and sector in two, each
// refined partition certified anew (Theorems 1/2, Corollary 2) with its plant built, and
// the start planned again, until it is admitted or no named follower can be refined
// within its max_regions. A follower at one level, a pair's conflicts at two and a team
// at one tuple of levels are each built once and kept.
// O(refinements x (certification of the team + its conflicts + one plan)).

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_plan.h"

namespace abstraction {

struct RefinedStart {
  /// The plan on `model`'s partitions (refused when no refinement admits the start).
  PlannedStart planned;
  /// The team it was planned on: the file's (not owned) when no follower was refined.
  std::shared_ptr<const TeamModel> model;
  /// Per follower: how many times its partition was halved (0: the file's).
  std::vector<int> levels;
  /// Per follower: the refusal that made its partition finer; empty when it was not.
  std::vector<std::string> reasons;
  bool refined() const;
};

class TeamRefiner {
 public:
  /// Kept by reference.
  explicit TeamRefiner(const TeamModel& model);

  /// The plan of the joint start (each follower's position relative to its desired
  /// one), on the file's partitions or the coarsest refinement the refusals led to.
  RefinedStart plan_start(const std::vector<Vec2>& starts);

  /// How often follower i's partition may be halved: never when the file gave vertex
  /// tables, else while it keeps within the follower's max_regions.
  int max_level(std::size_t i) const { return max_levels_[i]; }

 private:
  struct Team {
    std::shared_ptr<const TeamModel> model;
    std::unique_ptr<TeamPlanner> planner;
  };
  const Team& team(const std::vector<int>& levels);
  // The parts of the teams, each built once: a follower at a level, and a pair's
  // conflicts at the levels of both.
  std::shared_ptr<const TeamFollower> follower(std::size_t i, int level);
  std::shared_ptr<const RegionConflicts> conflicts(std::size_t i, int level_i, std::size_t j, int level_j);

  const TeamModel& model_;
  std::vector<int> max_levels_;
  std::map<std::vector<int>, Team> teams_;
  std::vector<std::map<int, std::shared_ptr<const TeamFollower>>> followers_;
  std::map<std::array<std::size_t, 4>, std::shared_ptr<const RegionConflicts>> conflicts_;
};

}  // namespace abstraction
