#pragma once
// The team's controller: it runs the closed loop of a TeamSupervision (the components'
// local states, des::GuardedSupervisor) and, from the joint state, decides one label at
// a time: the enabled label whose successor has the least attractor rank, taken when it
// achieves the state's rank, and none (every follower waits for a detection) when the
// rank is achieved by waiting. Ties go to the follower listed first, then to tie_place.
// Each decision is O(followers x labels) steps and rank queries (bits x log layers).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/control_label.h"
#include "abstraction/team_model.h"
#include "abstraction/team_synthesis.h"
#include "des/supervisor.h"

namespace abstraction {

class TeamController {
 public:
  /// Both are kept by reference.
  TeamController(const TeamModel& model, const TeamSupervision& supervision);

  /// Back to the initial joint state, every follower before its start.
  void reset();
  /// Whether the supervisor admits follower i's start in `region` now (start_i_j is
  /// enabled); takes it when it does.
  bool admit(std::size_t follower, RegionId region);
  /// Takes follower i's uncontrollable event (its plant's id: a detection or Ob).
  /// Throws des::ModelError naming the follower, the event and the joint state when the
  /// closed loop does not allow it here.
  void observe(std::size_t follower, des::EventId plant_event);

  struct Decision {
    std::size_t follower = 0;
    Label label = Label::C0;
  };
  /// The next decision, already taken; nullopt when the state's rank is achieved by
  /// waiting for detections (or it has none).
  std::optional<Decision> decide();
  /// The joint state's attractor rank; nullopt when unranked.
  std::optional<std::size_t> rank() const;
  /// Whether every follower holds in its target ring (the joint state is marked).
  bool formed() const { return loop_.is_marked(); }
  /// The joint state as its components' state names, for diagnostics.
  std::string state_text() const;

 private:
  des::EventId global(std::size_t follower, des::EventId plant_event) const {
    return global_[follower][plant_event];
  }
  std::size_t rank_of(const std::vector<des::StateId>& local_states) const;

  const TeamModel& model_;
  const TeamSupervision& supervision_;
  des::GuardedSupervisor loop_;
  std::vector<std::vector<des::EventId>> global_;  // [follower][team plant event]
};

}  // namespace abstraction
