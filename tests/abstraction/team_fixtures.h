#pragma once
// Small teams for the team tests: coarse partitions (every label assumed certified) whose
// horizons overlap around the leader, and the regions a team plant state lies in, found
// through region_states by brute force.

#include <algorithm>
#include <vector>

#include "abstraction/team/team_model.h"
#include "abstraction/team/team_separation.h"
#include "des/support/json_input.h"
#include "des/synthesis/supcon.h"

namespace abstraction {

// Two followers 8 m apart whose partitions (radius 10 m) overlap around the leader.
inline const char* const kTwo = R"({
  "name": "two",
  "Rm": 10, "nr": 4, "ntheta": 7, "vertex_speed": 1, "safety_radius_m": 1,
  "separation_m": 2, "duration_s": 80, "sample_rate_hz": 100,
  "leader_path": {"type": "line", "start": [0, 0], "velocity": [0.2, 0]},
  "followers": [
    {"name": "a", "offset": [-4, 0], "start": [3, 1]},
    {"name": "b", "offset": [4, 0], "start": [-3, -1]}
  ]
})";

// Three followers on a triangle of sides about 8 m, on the same partition.
inline const char* const kThree = R"({
  "name": "three",
  "Rm": 10, "nr": 4, "ntheta": 7, "vertex_speed": 1, "safety_radius_m": 1,
  "separation_m": 2, "duration_s": 200, "sample_rate_hz": 100,
  "leader_path": {"type": "line", "start": [0, 0], "velocity": [0.2, 0]},
  "followers": [
    {"name": "a", "offset": [-4, 0], "start": [3, 1]},
    {"name": "b", "offset": [4, 0], "start": [-3, -1]},
    {"name": "c", "offset": [0, 7], "start": [-1, 3]}
  ]
})";

inline TeamModel small_team(const char* text, double separation = 2) {
  ModelOptions options;
  options.assume_certified = true;  // the paper's tables certify little on this coarse grid
  TeamScenario team = read_team_scenario(des::parse_json(text, "team.json"), "team.json");
  team.separation = separation;
  return TeamModel(std::move(team), options);
}

inline TeamModel two_followers(double separation = 2) { return small_team(kTwo, separation); }

// The explicit engine's monolithic supervisor of a team of two: both plants under both
// formation specifications, the pair's separation patterns forbidden.
inline des::Automaton explicit_monolithic(const TeamModel& model) {
  des::SupconOptions options;
  options.forbidden = model.separation(0, 1, 0, 1);
  const TeamFollower& a = model.follower(0);
  const TeamFollower& b = model.follower(1);
  return des::supcon({&a.plant, &b.plant}, {&a.spec, &b.spec}, options).supervisor;
}

// The regions follower f may occupy in team-plant state s: the inverse of region_states.
inline std::vector<RegionId> occupied(const TeamFollower& f, des::StateId s) {
  std::vector<RegionId> where;
  for (RegionId r = 0; r < f.model.partition().num_regions(); ++r) {
    const std::vector<des::StateId> states = region_states(f.model.partition(), f.layout, r);
    if (std::binary_search(states.begin(), states.end(), s)) where.push_back(r);
  }
  return where;
}

}  // namespace abstraction
