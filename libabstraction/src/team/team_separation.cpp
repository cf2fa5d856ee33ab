// Separation patterns of two followers, see abstraction/team/team_separation.h.

#include "abstraction/team/team_separation.h"

#include <algorithm>

#include "abstraction/partition/control_label.h"

namespace abstraction {

std::vector<des::StateId> region_states(const PolarPartition& partition, const PlantLayout& layout,
                                        RegionId region) {
  std::vector<des::StateId> states;
  const auto add = [&](des::StateId s) {
    if (s != des::kNoState) states.push_back(s);
  };
  add(layout.decision[region]);
  add(layout.after_ob[region]);
  add(layout.hold[region]);
  if (!layout.started.empty()) add(layout.started[region]);
  for (des::StateId s : layout.moving[region]) add(s);
  // A neighbour's moving state whose exit edge leads here: the follower is crossing in.
  for (const Edge edge : kEdges) {
    const std::optional<RegionId> from = partition.neighbour(region, edge);
    if (!from) continue;
    for (const Label label : kLabels) {
      const std::optional<Edge> exit = exit_edge(label);
      if (exit && partition.neighbour(*from, *exit) == region) add(layout.moving[*from][static_cast<int>(label)]);
    }
  }
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  return states;
}

std::vector<des::ForbiddenStates> separation_patterns(
    const PolarPartition& first, const PlantLayout& first_layout, std::size_t first_component,
    const PolarPartition& second, const PlantLayout& second_layout, std::size_t second_component,
    const std::vector<std::pair<RegionId, RegionId>>& conflicts) {
  std::vector<std::vector<des::StateId>> first_states(first.num_regions()), second_states(second.num_regions());
  std::vector<des::ForbiddenStates> patterns;
  for (const auto& [a, b] : conflicts) {
    if (first_states[a].empty()) first_states[a] = region_states(first, first_layout, a);
    if (second_states[b].empty()) second_states[b] = region_states(second, second_layout, b);
    for (des::StateId x : first_states[a])
      for (des::StateId y : second_states[b])
        patterns.push_back({{first_component, x}, {second_component, y}});
  }
  // A moving state lies in two regions, so two conflicting pairs can name the same
  // state pair.
  std::sort(patterns.begin(), patterns.end());
  patterns.erase(std::unique(patterns.begin(), patterns.end()), patterns.end());
  return patterns;
}

}  // namespace abstraction
