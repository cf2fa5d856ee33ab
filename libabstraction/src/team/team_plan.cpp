// The prioritised team plan, see abstraction/team/team_plan.h.

#include "abstraction/team/team_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "abstraction/certification/exit_analysis.h"
#include "abstraction/control/actuator.h"
#include "abstraction/partition/sector_distance.h"
#include "abstraction/simulation/simulation.h"
#include "abstraction/team/team_separation.h"
#include "des/synthesis/attractor.h"

namespace abstraction {

TeamPlanner::TeamPlanner(const TeamModel& model) : model_(model) {
  const std::size_t n = model.size();
  for (std::size_t i = 0; i < n; ++i) {
    const TeamFollower& f = model.follower(i);
    const PolarPartition& partition = f.model.partition();
    std::vector<std::vector<RegionId>>& where = occupied_.emplace_back(f.plant.num_states());
    for (RegionId r = 0; r < partition.num_regions(); ++r)
      for (const des::StateId s : region_states(partition, f.layout, r)) where[s].push_back(r);
  }
  conflicting_.resize(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      conflicting_[i * n + j].resize(model.follower(j).model.partition().num_regions());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (const auto& [a, b] : model.conflicts(i, j)) {
        conflicting_[i * n + j][b].push_back(a);
        conflicting_[j * n + i][a].push_back(b);
      }
}

bool TeamPlanner::conflict(std::size_t i, RegionId a, std::size_t j, RegionId b) const {
  for (const RegionId c : conflicting_[i * model_.size() + j][b])
    if (c == a) return true;
  return false;
}

des::StateId TeamPlanner::settle(std::size_t i, des::StateId state) const {
  const des::Automaton& plant = model_.follower(i).plant;
  for (;;) {
    const des::TransitionRange out = plant.transitions_from(state);
    if (out.size() != 1 || plant.alphabet()[out.begin()->event].controllable()) return state;
    state = out.begin()->target;
  }
}

std::vector<Vec2> TeamPlanner::hold_points(std::size_t i, RegionId r, const Vec2& x) const {
  const TeamFollower& f = model_.follower(i);
  if (f.layout.hold[r] == des::kNoState) return {};
  const PolarPartition& partition = f.model.partition();
  Actuator actuator(partition, f.model.scenario().tables);
  actuator.start(r, Label::C0, 0);
  std::vector<Vec2> points{x};
  Vec2 at = x;
  constexpr double kStep = 0.05, kSettled = 1e-7;  // s; m per step
  for (double t = 0; t < kHoldHorizon; t += kStep) {
    const Rk4Step step = rk4_step(partition, actuator, at, t, kStep, 1e-9);
    if (step.crossed) return {};
    const double moved = (step.x - at).norm();
    at = step.x;
    if ((at - points.back()).norm() >= kHoldSpacing) points.push_back(at);
    if (moved < kSettled) {
      points.push_back(at);
      return points;
    }
  }
  return {};
}

des::StateId TeamPlanner::turn(std::size_t i, des::StateId state,
                               const std::vector<std::pair<std::size_t, RegionId>>& regions,
                               const std::vector<RegionId>& held, std::vector<TeamPlanStep>& steps,
                               std::vector<RegionId>& passed) const {
  const TeamFollower& f = model_.follower(i);
  const des::Automaton& plant = f.plant;
  const std::size_t n = model_.size();
  std::vector<std::uint8_t> blocked(f.model.partition().num_regions(), 0);
  for (RegionId r = 0; r < blocked.size(); ++r) blocked[r] = f.model.forbidden(r);
  for (const auto& [j, region] : regions)
    for (const RegionId r : conflicting_[i * n + j][region]) blocked[r] = 1;
  for (const RegionId r : held) blocked[r] = 1;

  // The plant with every state in a blocked region (and beyond the horizon) made an
  // unmarked sink: a controllable move there is never chosen, and a raised event
  // leading there leaves its source unranked.
  const auto sink = [&](des::StateId s) {
    if (s == f.layout.outside) return true;
    for (const RegionId r : occupied_[i][s])
      if (blocked[r]) return true;
    return false;
  };
  des::RowBuilder rows(plant.name(), plant.alphabet().size(), plant.num_states(), plant.num_transitions());
  for (des::StateId s = 0; s < plant.num_states(); ++s) {
    if (sink(s)) continue;
    rows.set_marked(s, plant.is_marked(s));
    for (const des::Transition& t : plant.transitions_from(s)) rows.add(s, t.event, t.target);
  }
  rows.add_initial(plant.initial_state());
  const std::vector<std::size_t> ranks = des::attractor_ranks(std::move(rows).build(plant.alphabet()));
  if (ranks[state] == des::kNoRank) return des::kNoState;

  const auto pass = [&](des::StateId s) {
    passed.insert(passed.end(), occupied_[i][s].begin(), occupied_[i][s].end());
  };
  pass(state);
  while (ranks[state] != 0) {
    std::optional<TeamPlanStep> next;
    for (const Label label : kLabels) {
      const des::EventId e = FormationEvents::label(label);
      const des::StateId to = plant.successor(state, e);
      if (to != des::kNoState && ranks[to] + 1 == ranks[state] &&
          (!next || tie_place(label) < tie_place(*next->label)))
        next = TeamPlanStep{i, e, label};
    }
    if (!next) {
      // The rank is achieved by waiting: the plant's one event here.
      const des::TransitionRange out = plant.transitions_from(state);
      if (out.size() != 1 || plant.alphabet()[out.begin()->event].controllable())
        throw std::logic_error("team plan: " + plant.state_label(state) + " raises more than one event");
      next = TeamPlanStep{i, out.begin()->event, std::nullopt};
    }
    steps.push_back(*next);
    state = plant.successor(state, next->event);
    pass(state);
  }
  return state;
}

std::optional<TeamPlan> TeamPlanner::plan(const std::vector<RegionId>& starts, std::string* why,
                                          std::vector<std::size_t>* blocked,
                                          const std::vector<Vec2>* points, bool reverse) const {
  const std::size_t n = model_.size();
  if (starts.size() != n) throw std::invalid_argument("team plan: one start per follower is needed");
  const auto refuse = [&](std::string reason, std::vector<std::size_t> named) -> std::optional<TeamPlan> {
    if (why) *why = std::move(reason);
    if (blocked) *blocked = std::move(named);
    return std::nullopt;
  };
  // A blocked turn names everyone: any follower's region, waiting or arrived, may block it.
  const auto everyone = [n] {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  };
  const auto where = [&](std::size_t i, RegionId r) {
    return model_.follower(i).name + " in " + model_.follower(i).model.partition().region_name(r);
  };
  // Where each follower holds while it waits at its start, in the leader's frame; empty
  // without points, or where it cannot hold: then its whole region counts.
  std::vector<std::vector<Vec2>> holds(n);
  if (points)
    for (std::size_t i = 0; i < n; ++i) {
      holds[i] = hold_points(i, starts[i], points->at(i));
      for (Vec2& p : holds[i]) p += model_.follower(i).offset;
    }
  const auto holds_apart = [&](std::size_t i, std::size_t j) {
    const double apart = conflict_distance(model_.scenario(), i, j) + 2 * kHoldMargin;
    for (const Vec2& p : holds[i])
      for (const Vec2& q : holds[j])
        if ((p - q).norm() < apart) return false;
    return true;
  };
  TeamPlan plan;
  for (std::size_t i = 0; i < n; ++i) {
    const des::Automaton& plant = model_.follower(i).plant;
    const des::StateId started = plant.successor(plant.initial_state(), model_.start_event(i, starts[i]));
    if (started == des::kNoState) return refuse(where(i, starts[i]) + " starts where the leader forbids", {i});
    // Two that may hold conflict where their holds come close; one that must fly first
    // has its turn kept apart from the other's hold, or both fly and their turns are.
    for (std::size_t j = 0; j < i; ++j)
      if (holds[i].empty() || holds[j].empty() ? !points && conflict(j, starts[j], i, starts[i])
                                                : !holds_apart(j, i))
        return refuse(where(j, starts[j]) + " and " + where(i, starts[i]) + " start in conflict", {j, i});
    plan.start_states.push_back(settle(i, started));
  }
  // [i][j]: follower i's regions too close to where j holds at its start.
  std::vector<std::vector<std::vector<RegionId>>> held_near(n, std::vector<std::vector<RegionId>>(n));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      if (i == j || holds[j].empty()) continue;
      const TeamFollower& f = model_.follower(i);
      const double distance = conflict_distance(model_.scenario(), i, j) + kHoldMargin;
      for (const Vec2& p : holds[j])
        for (const RegionId r : regions_near(f.model.partition(), f.offset, p, distance))
          held_near[i][j].push_back(r);
    }

  std::vector<RegionId> at = starts;
  std::vector<des::StateId> state = plan.start_states;
  std::vector<std::uint8_t> done(n, 0);
  for (std::size_t flown = 0; flown < n;) {
    // Those that cannot hold where they are must fly in this wave: they go first.
    std::vector<std::size_t> candidates;
    for (const bool can_wait : {false, true})
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = reverse ? n - 1 - k : k;
        if (!done[i] && (model_.follower(i).layout.hold[at[i]] != des::kNoState) == can_wait)
          candidates.push_back(i);
      }
    std::vector<TeamPlanTurn>& wave = plan.waves.emplace_back();
    // What the next turn must keep apart from: the present regions of those not flying,
    // every region on the turns of those flying.
    // Those still at their start that can hold there count by their hold points.
    std::vector<std::pair<std::size_t, RegionId>> apart;
    for (std::size_t j = 0; j < n; ++j)
      if (done[j] || holds[j].empty()) apart.emplace_back(j, at[j]);
    std::vector<des::StateId> end(n, des::kNoState);
    for (const std::size_t i : candidates) {
      std::vector<TeamPlanStep> steps;
      std::vector<RegionId> passed, held;
      std::vector<std::pair<std::size_t, RegionId>> others;
      for (const auto& [j, r] : apart)
        if (j != i) others.emplace_back(j, r);
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && !done[j] && !holds[j].empty()) held.insert(held.end(), held_near[i][j].begin(), held_near[i][j].end());
      end[i] = turn(i, state[i], others, held, steps, passed);
      if (end[i] == des::kNoState) {
        if (model_.follower(i).layout.hold[at[i]] == des::kNoState)
          return refuse(where(i, at[i]) + " can neither wait nor fly", everyone());
        continue;
      }
      wave.push_back({i, plan.steps.size(), plan.steps.size() + steps.size()});
      plan.steps.insert(plan.steps.end(), steps.begin(), steps.end());
      for (const RegionId r : passed) apart.emplace_back(i, r);
    }
    if (wave.empty()) {
      std::string stuck;
      for (std::size_t i = 0; i < n; ++i)
        if (!done[i]) stuck += (stuck.empty() ? "" : ", ") + where(i, at[i]);
      return refuse("no turn can be forced for " + stuck + " with the others where they are", everyone());
    }
    for (const TeamPlanTurn& t : wave) {
      state[t.follower] = end[t.follower];
      at[t.follower] = occupied_[t.follower][end[t.follower]].front();
      done[t.follower] = 1;
      ++flown;
    }
  }
  return plan;
}

nlohmann::ordered_json to_json(const TeamModel& model, const PlannedStart& planned) {
  using json = nlohmann::ordered_json;
  if (!planned.plan) return {{"refused", planned.refusal}};
  json waves = json::array();
  for (const std::vector<TeamPlanTurn>& wave : planned.plan->waves) {
    json names = json::array();
    for (const TeamPlanTurn& turn : wave) names.push_back(model.follower(turn.follower).name);
    waves.push_back(std::move(names));
  }
  return {{"waves", std::move(waves)},
          {"steps", planned.plan->steps.size()},
          {"time_bound_s", std::isfinite(planned.time_bound) ? json(planned.time_bound) : json(nullptr)}};
}

PlannedStart TeamPlanner::plan_start(const std::vector<Vec2>& starts) const {
  PlannedStart planned;
  for (std::size_t i = 0; i < model_.size(); ++i) {
    const std::optional<RegionId> region = model_.follower(i).model.partition().locate(starts.at(i));
    if (!region) {
      planned.refusal = model_.follower(i).name + " starts beyond its horizon";
      planned.blocked = {i};
      return planned;
    }
    planned.regions.push_back(*region);
  }
  planned.plan = plan(planned.regions, &planned.refusal, &planned.blocked, &starts);
  // The waves are chosen greedily, so keeping fewer regions apart, or another order, can
  // lead them where the first attempt would not: any plan flies.
  for (const auto& [points, reverse] : {std::pair<const std::vector<Vec2>*, bool>{&starts, true},
                                        {nullptr, false}, {nullptr, true}}) {
    if (planned.plan) break;
    if ((planned.plan = plan(planned.regions, nullptr, nullptr, points, reverse))) {
      planned.refusal.clear();
      planned.blocked.clear();
    }
  }
  if (planned.plan) planned.time_bound = time_bound(*planned.plan);
  return planned;
}

double TeamPlanner::time_bound(const TeamPlan& plan) const {
  std::vector<des::StateId> state = plan.start_states;
  double total = 0;
  for (const std::vector<TeamPlanTurn>& wave : plan.waves) {
    double longest = 0;
    for (const TeamPlanTurn& turn : wave) {
      const FormationModel& m = model_.follower(turn.follower).model;
      if (!m.certified()) return std::numeric_limits<double>::infinity();
      double time = 0;
      for (std::size_t k = turn.begin; k < turn.end; ++k) {
        const TeamPlanStep& step = plan.steps[k];
        des::StateId& s = state[turn.follower];
        if (step.label && *step.label != Label::C0) {
          const RegionId region = occupied_[turn.follower][s].front();
          time += exit_time_bound(m.partition(), region, *step.label,
                                  m.certification().margin(region, *step.label)) +
                  m.scenario().transition_time;
        }
        s = model_.follower(turn.follower).plant.successor(s, step.event);
      }
      longest = std::max(longest, time);
    }
    total += longest;
  }
  return total;
}

}  // namespace abstraction
