#pragma once
// The team's controller, one label at a time from the joint state. Over a supervisor's
// closed loop (des::GuardedSupervisor over the components' local states): the enabled
// label whose successor has the least attractor rank, taken when it achieves the state's
// rank, none (every follower waits for a detection) when waiting achieves it; ties go to
// the follower listed first, then to tie_place; O(followers x labels) steps and rank
// queries (bits x log layers) per decision. Prioritised: the next step of the team plan.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "abstraction/partition/control_label.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_synthesis.h"

namespace abstraction {

class TeamController {
 public:
  virtual ~TeamController() = default;

  /// Back to the initial joint state, every follower before its start.
  virtual void reset() = 0;
  /// Whether the supervisor admits follower i's start in `region` now, the followers
  /// before it admitted already; takes it when it does.
  virtual bool admit(std::size_t follower, RegionId region) = 0;
  /// Takes follower i's uncontrollable event (its plant's id: a detection or Ob).
  /// Throws des::ModelError naming the follower, the event and the joint state when the
  /// closed loop does not allow it here.
  virtual void observe(std::size_t follower, des::EventId plant_event) = 0;

  struct Decision {
    std::size_t follower = 0;
    Label label = Label::C0;
  };
  /// The next decision, already taken; nullopt when the state's rank is achieved by
  /// waiting for detections (or it has none).
  virtual std::optional<Decision> decide() = 0;
  /// The joint state's rank (the abstract steps still to come at most); nullopt when
  /// unranked.
  virtual std::optional<std::size_t> rank() const = 0;
  /// Whether every follower holds in its target ring.
  virtual bool formed() const = 0;
  /// The joint state as its components' state names, for diagnostics.
  virtual std::string state_text() const = 0;
  /// Why the last admit() refused, when the controller can tell; else empty.
  virtual std::string refusal() const { return {}; }
};

/// The controller of the supervision's route: least attractor rank over its closed loop
/// (modular, monolithic), or the plan of abstraction/team/team_plan.h followed step by
/// step (prioritised): `planned`'s when its regions are the admitted starts, else one
/// computed once every start is admitted. All are kept by reference.
std::unique_ptr<TeamController> make_team_controller(const TeamModel& model, const TeamSupervision& supervision,
                                                     const PlannedStart* planned = nullptr);

}  // namespace abstraction
