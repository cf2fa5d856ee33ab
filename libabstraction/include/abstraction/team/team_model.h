#pragma once
// A team of followers (Karimoddini, Karimadini & Lin, decentralised formation control):
// one leader, N followers, each abstracted over its own polar partition centred on its
// desired offset. Per follower: its formation model, its team plant (the single plant
// whose start the supervisor admits) and its specification, with events named
// "<follower>.<event>"; per pair: the region pairs closer than the separation.
// O(N regions + pairs x target-ring and conflict evaluations).

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "des/core/automaton.h"
#include "des/core/composition.h"

namespace abstraction {

struct TeamFollower {
  std::string name;
  Vec2 offset = Vec2::Zero();  // desired position relative to the leader, m
  FormationModel model;        // positions relative to the desired position
  /// The model's plant with its initial detections replaced: I offers the controllable
  /// start_i_j into P_i_j (the supervisor admits the start), whose one event is d_i_j
  /// into D_i_j. Event ids are the model's (FormationEvents), then start_i_j by region.
  des::Automaton plant;
  des::Automaton spec;  // the model's specification, its events renamed alike
  PlantLayout layout;   // the model's layout, with `started`
};

/// Follower `member`'s model, team plant and specification (throws as FormationModel
/// does).
TeamFollower team_follower(const TeamMember& member, const ModelOptions& options);

/// Region pairs closer than `distance` of two followers (conflicting_regions at their
/// offsets).
using RegionConflicts = std::vector<std::pair<RegionId, RegionId>>;
RegionConflicts follower_conflicts(const TeamFollower& first, const TeamFollower& second, double distance);

class TeamRefiner;

class TeamModel {
 public:
  /// Builds every follower's model (throws as FormationModel does) and the conflicts of
  /// every pair at conflict_distance.
  explicit TeamModel(TeamScenario scenario, const ModelOptions& options = {});

  const TeamScenario& scenario() const { return scenario_; }
  /// The options every follower's model was built with.
  const ModelOptions& options() const { return options_; }
  std::size_t size() const { return followers_.size(); }
  const TeamFollower& follower(std::size_t i) const { return *followers_[i]; }

  /// The team plant's id of follower i's start event into `region`.
  des::EventId start_event(std::size_t i, RegionId region) const {
    return static_cast<des::EventId>(followers_[i]->model.events().size() + region);
  }
  /// Region pairs (a of follower i, b of follower j), i < j, whose footprints in the
  /// leader's frame come closer than conflict_distance(i, j); sorted.
  const RegionConflicts& conflicts(std::size_t i, std::size_t j) const;
  /// The composed states of a synthesis in which followers i and j (plant components
  /// first and second) occupy conflicting regions, as forbidden patterns.
  std::vector<des::ForbiddenStates> separation(std::size_t i, std::size_t j, std::size_t first,
                                               std::size_t second) const;
  /// The pairs (i, j), i < j, with at least one conflicting region pair.
  std::vector<std::pair<std::size_t, std::size_t>> interacting_pairs() const;

 private:
  friend class TeamRefiner;
  /// A team of parts built already (for `scenario`'s followers and their pairs, by
  /// pair_index), shared with other teams that have them in common.
  TeamModel(TeamScenario scenario, const ModelOptions& options,
            std::vector<std::shared_ptr<const TeamFollower>> followers,
            std::vector<std::shared_ptr<const RegionConflicts>> conflicts);

  TeamScenario scenario_;
  ModelOptions options_;
  std::vector<std::shared_ptr<const TeamFollower>> followers_;
  std::vector<std::shared_ptr<const RegionConflicts>> conflicts_;  // by pair_index, i < j
  std::size_t pair_index(std::size_t i, std::size_t j) const;
};

/// Throws des::InputError when a follower's scenario names real-air keys: a team is
/// `what` ("flown", "verified") on the nominal path only.
void require_nominal_team(const TeamScenario& team, const std::string& what);

}  // namespace abstraction
