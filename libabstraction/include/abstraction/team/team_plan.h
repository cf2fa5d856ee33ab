#pragma once
// The prioritised team plan: followers fly in waves, each to its target ring where it
// holds, while the others wait in their regions under C0 (a decision not taken). A turn is
// the follower's attractor (des/synthesis/attractor.h) on its own team plant with every region
// forbidden that conflicts with another follower's present region or with a region on the
// turn of one flying in the same wave. A wave takes, in file order (those that cannot
// wait first), every follower whose turn can then be forced. Never builds a joint state
// set: O(N^2 turns x (plant states + transitions)) per joint start.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/partition/control_label.h"
#include "abstraction/team/team_model.h"
#include "des/core/automaton.h"

namespace abstraction {

/// One abstract step of the plan: a label (controllable) or an event the plant raises.
struct TeamPlanStep {
  std::size_t follower = 0;
  des::EventId event = 0;      // follower's team plant event
  std::optional<Label> label;  // set for a label
};

/// One follower's turn: the plan's steps [begin, end).
struct TeamPlanTurn {
  std::size_t follower = 0;
  std::size_t begin = 0, end = 0;
};

struct TeamPlan {
  /// Each follower's team plant state once its start is admitted and detected: the
  /// plan's first joint state.
  std::vector<des::StateId> start_states;
  /// The followers that fly together, wave after wave; every follower once. The steps
  /// of one wave's turns may interleave in any order.
  std::vector<std::vector<TeamPlanTurn>> waves;
  std::vector<TeamPlanStep> steps;  // every label and event after the starts' detections
};

/// A joint start and its plan, made once and shared by everything that flies it: the
/// run's record and its two flights, and the verifier's flight.
struct PlannedStart {
  std::vector<RegionId> regions;  // each follower's start region
  std::optional<TeamPlan> plan;   // nullopt: refused, for `refusal`
  std::string refusal;
  /// Refused: the followers whose partitions a refinement would split: the two whose
  /// starts conflict, the one the leader forbids or beyond its horizon, and everyone for
  /// a blocked turn (any follower's region may block it).
  std::vector<std::size_t> blocked;
  double time_bound = 0;  // s, TeamPlanner::time_bound of the plan; 0 without one
};

/// {"waves": [[follower names]], "steps", "time_bound_s" (null when unbounded)}, or
/// {"refused": why}: the plan of team.json.
nlohmann::ordered_json to_json(const TeamModel& model, const PlannedStart& planned);

class TeamPlanner {
 public:
  /// Kept by reference. O(followers x plant states + conflicting region pairs).
  explicit TeamPlanner(const TeamModel& model);

  /// The plan from the joint start (one region per follower), or nullopt with `why` set:
  /// a start the leader forbids, two starts in conflicting regions, a follower that would
  /// have to wait where C0 is not offered, or a point where no remaining follower's turn
  /// can be forced. `blocked`, when given, receives the followers the refusal names.
  /// With `points` (each follower's start in its own frame, inside its start region), a
  /// follower that waits at its start is kept apart by the points it visits while it
  /// holds (hold_points) instead of its whole region, and two that both can hold start
  /// in conflict only when those points come too close.
  /// `reverse` offers each wave's turns in reverse file order, so that another follower
  /// takes the first free way.
  std::optional<TeamPlan> plan(const std::vector<RegionId>& starts, std::string* why = nullptr,
                               std::vector<std::size_t>* blocked = nullptr,
                               const std::vector<Vec2>* points = nullptr, bool reverse = false) const;

  /// The points follower i passes while it holds under C0 from x (its own frame) in
  /// region r, every kHoldSpacing m along the nominal orbit of the C0 field, which
  /// converges to the field's rest point inside r (Corollary 2 keeps it in r); empty
  /// when r offers no C0 or the orbit does not settle within kHoldHorizon.
  std::vector<Vec2> hold_points(std::size_t i, RegionId r, const Vec2& x) const;
  static constexpr double kHoldSpacing = 0.25;  // m
  static constexpr double kHoldHorizon = 3600;  // s
  /// What a hold point stands for: the orbit between samples, and the integration and
  /// the flight's sampling about it (m).
  static constexpr double kHoldMargin = kHoldSpacing / 2 + 0.25;

  /// A bound on the plan's flight time, s: per wave, the longest turn's exit-time bounds
  /// (abstraction/certification/exit_analysis.h) and transition times; the waves one after another.
  /// Infinite where a label's margin is not positive or a follower's model is not
  /// certified.
  double time_bound(const TeamPlan& plan) const;

  /// The plan of the joint start at `starts` (each follower's position relative to its
  /// desired one), kept apart by where the waiting followers hold or, when that refuses,
  /// by their whole regions, each with the turns offered in file order and then in
  /// reverse (the waves are chosen greedily); a start outside a follower's partition is
  /// refused, and a refusal is the first attempt's.
  PlannedStart plan_start(const std::vector<Vec2>& starts) const;

  /// Whether follower i in region a and follower j in region b conflict (i != j).
  bool conflict(std::size_t i, RegionId a, std::size_t j, RegionId b) const;
  /// The regions follower i may occupy in team plant state s (none, one or two).
  const std::vector<RegionId>& occupied(std::size_t i, des::StateId s) const { return occupied_[i][s]; }

 private:
  /// Follower i's turn from `state`, kept apart from the other followers' `regions`
  /// (each a follower and a region it may occupy) and out of its regions `held` (too
  /// close to where others hold): appends its steps and the regions it passes, and
  /// returns its final state, or kNoState when it cannot be forced.
  des::StateId turn(std::size_t i, des::StateId state,
                    const std::vector<std::pair<std::size_t, RegionId>>& regions,
                    const std::vector<RegionId>& held, std::vector<TeamPlanStep>& steps,
                    std::vector<RegionId>& passed) const;
  /// Follows the events the plant raises by itself (P's detection, Ob) from `state`.
  des::StateId settle(std::size_t i, des::StateId state) const;

  const TeamModel& model_;
  std::vector<std::vector<std::vector<RegionId>>> occupied_;  // [follower][state]
  /// [i * N + j][b]: the regions of follower i that conflict with region b of follower j.
  std::vector<std::vector<std::vector<RegionId>>> conflicting_;
};

}  // namespace abstraction
