// Refinement of a team's partitions, see abstraction/team/team_refinement.h.

#include "abstraction/team/team_refinement.h"

#include <utility>

namespace abstraction {

bool RefinedStart::refined() const {
  for (const int level : levels)
    if (level > 0) return true;
  return false;
}

TeamRefiner::TeamRefiner(const TeamModel& model) : model_(model), followers_(model.size()) {
  for (const TeamMember& member : model.scenario().followers) {
    int level = 0;
    if (!member.scenario.tables_given) {
      const PolarPartition& p = member.scenario.partition;
      std::size_t rings = static_cast<std::size_t>(p.nr() - 1), sectors = static_cast<std::size_t>(p.ntheta() - 1);
      while ((rings *= 2) * (sectors *= 2) <= member.max_regions) ++level;
    }
    max_levels_.push_back(level);
  }
}

std::shared_ptr<const TeamFollower> TeamRefiner::follower(std::size_t i, int level) {
  if (level == 0) return model_.followers_[i];
  std::shared_ptr<const TeamFollower>& part = followers_[i][level];
  if (!part) {
    TeamMember member = model_.scenario().followers[i];
    member.scenario = refined_scenario(member.scenario, 1 << level);
    part = std::make_shared<const TeamFollower>(team_follower(member, model_.options()));
  }
  return part;
}

std::shared_ptr<const RegionConflicts> TeamRefiner::conflicts(std::size_t i, int level_i, std::size_t j,
                                                              int level_j) {
  if (level_i == 0 && level_j == 0) return model_.conflicts_[model_.pair_index(i, j)];
  std::shared_ptr<const RegionConflicts>& part =
      conflicts_[{i, static_cast<std::size_t>(level_i), j, static_cast<std::size_t>(level_j)}];
  if (!part)
    part = std::make_shared<const RegionConflicts>(follower_conflicts(
        *follower(i, level_i), *follower(j, level_j), conflict_distance(model_.scenario(), i, j)));
  return part;
}

const TeamRefiner::Team& TeamRefiner::team(const std::vector<int>& levels) {
  Team& team = teams_[levels];
  if (team.planner) return team;
  const std::size_t n = levels.size();
  bool refined = false;
  TeamScenario scenario = model_.scenario();
  std::vector<std::shared_ptr<const TeamFollower>> followers;
  for (std::size_t i = 0; i < n; ++i) {
    if (levels[i] > 0) {
      scenario.followers[i].scenario = refined_scenario(scenario.followers[i].scenario, 1 << levels[i]);
      refined = true;
    }
    followers.push_back(follower(i, levels[i]));
  }
  std::vector<std::shared_ptr<const RegionConflicts>> pairs(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) pairs[model_.pair_index(i, j)] = conflicts(i, levels[i], j, levels[j]);
  // The file's team is the caller's: shared without being owned.
  team.model = refined ? std::shared_ptr<const TeamModel>(new TeamModel(std::move(scenario), model_.options(),
                                                                        std::move(followers), std::move(pairs)))
                       : std::shared_ptr<const TeamModel>(&model_, [](const TeamModel*) {});
  team.planner = std::make_unique<TeamPlanner>(*team.model);
  return team;
}

RefinedStart TeamRefiner::plan_start(const std::vector<Vec2>& starts) {
  const std::size_t n = model_.size();
  RefinedStart result;
  result.levels.assign(n, 0);
  result.reasons.assign(n, {});
  for (;;) {
    const Team& current = team(result.levels);
    result.model = current.model;
    result.planned = current.planner->plan_start(starts);
    if (result.planned.plan) return result;
    // Split the partitions the refusal names; when none of them can be split further,
    // whichever can, since a region of any follower may stand in the way.
    std::vector<std::size_t> split;
    for (const std::size_t i : result.planned.blocked)
      if (result.levels[i] < max_levels_[i]) split.push_back(i);
    if (split.empty())
      for (std::size_t i = 0; i < n; ++i)
        if (result.levels[i] < max_levels_[i]) split.push_back(i);
    if (split.empty()) {
      result.planned.refusal += result.refined() ? "; so still with the partitions refined as far as max_regions allows"
                                                 : "; no partition it names can be refined within max_regions";
      return result;
    }
    for (const std::size_t i : split) {
      ++result.levels[i];
      if (result.reasons[i].empty()) result.reasons[i] = result.planned.refusal;
    }
  }
}

}  // namespace abstraction
