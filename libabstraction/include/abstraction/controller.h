#pragma once
// A deterministic control policy from a supervisor: in each decision state of the closed
// loop (plant || supervisor), the enabled label of least attractor rank toward the marked
// states, with uncontrollable successors taken in the worst case, so that the loop
// provably reaches the marked states. Ranks by a backward worklist, O(states + transitions).

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "abstraction/control_label.h"
#include "des/automaton.h"

namespace abstraction {

class Controller {
 public:
  /// Builds the closed loop plant || supervisor (des::synchronous_product) and its ranks:
  /// marked states have rank 0; a state with uncontrollable transitions has rank
  /// 1 + the largest rank of its uncontrollable successors once all of them are ranked
  /// (its controllable transitions are not the policy's to take); a state with only
  /// controllable transitions has rank 1 + the least rank of its successors. Ties go to
  /// the first of C0, Cr-, Ctheta+, Ctheta-, Cr+. Throws des::ModelError when the
  /// supervisor uses an event the plant lacks.
  Controller(const des::Automaton& plant, const des::Automaton& supervisor);

  /// Back to the closed loop's initial state.
  void reset();
  /// Takes an uncontrollable event (a detection or Ob). Throws des::ModelError naming
  /// the event and the state when the closed loop does not allow it here.
  void observe(std::string_view event);
  /// In a state without uncontrollable transitions: takes the label of least rank and
  /// returns it. nullopt when the state waits for an uncontrollable event or has no
  /// ranked label.
  std::optional<Label> decide();
  /// The rank of the current state; nullopt when the marked states cannot be forced.
  std::optional<std::size_t> rank() const;
  /// The closed loop's current state and its name.
  des::StateId state() const { return state_; }
  const des::Automaton& closed_loop() const { return closed_loop_; }

  static constexpr std::size_t kNoRank = static_cast<std::size_t>(-1);
  const std::vector<std::size_t>& ranks() const { return ranks_; }

 private:
  des::Automaton closed_loop_;
  std::vector<std::size_t> ranks_;
  std::vector<std::optional<Label>> label_of_event_;
  des::StateId state_ = des::kNoState;
};

}  // namespace abstraction
