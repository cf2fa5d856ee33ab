#pragma once
// A deterministic control policy from a supervisor: in each state of the closed loop
// (plant || supervisor), the enabled label of least attractor rank toward the marked
// states, or waiting when the worst uncontrollable successor is nearer, so that the loop
// provably reaches the marked states. Ranks by des::attractor_ranks, O(states +
// transitions), once per supervisor; each step of a run is then O(degree).

#include <cstddef>
#include <memory>
#include <string>
#include <optional>
#include <vector>

#include "abstraction/partition/control_label.h"
#include "des/core/automaton.h"
#include "des/synthesis/attractor.h"

namespace abstraction {

/// The closed loop plant || supervisor and its attractor ranks, built once and shared by
/// any number of controllers (one per thread of the verifier).
class ControlPolicy {
 public:
  /// Builds the closed loop (des::synchronous_product) and its ranks (des::attractor_ranks):
  /// marked states have rank 0; any other has rank 1 + the smaller of the least rank of
  /// its controllable successors (a decision is instantaneous, so a label can be issued
  /// before any uncontrollable event occurs) and the largest rank of its uncontrollable
  /// successors (waiting, which counts only when it has some and all of them are ranked).
  /// Throws des::ModelError when the supervisor uses an event the plant lacks.
  ControlPolicy(const des::Automaton& plant, const des::Automaton& supervisor);

  const des::Automaton& closed_loop() const { return closed_loop_; }
  const std::vector<std::size_t>& ranks() const { return ranks_; }
  /// The closed loop's id of a plant event; des::Alphabet::kNoEvent when the supervisor
  /// removed it from the loop (it has no transition there).
  des::EventId loop_event(des::EventId plant_event) const { return loop_event_[plant_event]; }
  std::size_t num_plant_events() const { return loop_event_.size(); }
  const std::string& plant_event_name(des::EventId plant_event) const {
    return plant_event_names_[plant_event];
  }
  /// The label a closed-loop event issues; nullopt for the others.
  std::optional<Label> label(des::EventId loop_event) const { return label_of_event_[loop_event]; }
  /// The transition Controller::decide takes in closed-loop state `s`: the label of
  /// least rank, ties to the first of C0, Cr-, Ctheta+, Ctheta-, Cr+; nullptr (wait) when
  /// `s` has no ranked label or its rank is achieved by waiting, that is the largest rank
  /// of its uncontrollable successors is below the least rank of its labels' (on a tie
  /// the label is issued). O(out-degree).
  const des::Transition* decision(des::StateId s) const;

  static constexpr std::size_t kNoRank = des::kNoRank;

 private:
  des::Automaton closed_loop_;
  std::vector<std::size_t> ranks_;
  std::vector<std::optional<Label>> label_of_event_;
  std::vector<des::EventId> loop_event_;
  std::vector<std::string> plant_event_names_;
};

/// A run of the policy: the closed loop's current state, driven by the plant's events.
class Controller {
 public:
  explicit Controller(std::shared_ptr<const ControlPolicy> policy);
  /// A controller with a policy of its own (ControlPolicy(plant, supervisor)).
  Controller(const des::Automaton& plant, const des::Automaton& supervisor);

  /// Back to the closed loop's initial state.
  void reset();
  /// Takes an uncontrollable event, by its id in the plant (a detection or Ob). Throws
  /// des::ModelError naming the event and the state when the closed loop does not allow
  /// it here.
  void observe(des::EventId plant_event);
  /// Takes the label ControlPolicy::decision chooses and returns it (the label of least
  /// rank, ties to the first of C0, Cr-, Ctheta+, Ctheta-, Cr+); nullopt when the state
  /// waits for an uncontrollable event (waiting is shorter) or has no ranked label.
  std::optional<Label> decide();
  /// The rank of the current state; nullopt when the marked states cannot be forced.
  std::optional<std::size_t> rank() const;
  /// The closed loop's current state.
  des::StateId state() const { return state_; }
  const des::Automaton& closed_loop() const { return policy_->closed_loop(); }
  const std::vector<std::size_t>& ranks() const { return policy_->ranks(); }
  const std::shared_ptr<const ControlPolicy>& policy() const { return policy_; }

  static constexpr std::size_t kNoRank = ControlPolicy::kNoRank;

 private:
  std::shared_ptr<const ControlPolicy> policy_;
  des::StateId state_ = des::kNoState;
};

}  // namespace abstraction
