// The prioritised team plan against independent evidence: on two followers, every plan
// from every joint start is a word of the explicit engine's monolithic supervisor (the
// plan's language, with its starts in any order, is controllable and nonblocking under
// the same specifications and separation, so it lies in the supremal one); on three, by
// brute force over every joint start, the followers fly in waves, wait only where
// C0 is offered, stay apart at every joint state of any interleaving of a wave's turns
// (sector_distance, not the conflict list) and form; the controller follows the plan
// and refuses any other event; flights of three keep the separation, and a wider one
// than planned for fails.

#include <catch2/catch.hpp>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "abstraction/partition/sector_distance.h"
#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/team/team_controller.h"
#include "abstraction/team/team_plan.h"
#include "abstraction/team/team_separation.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_synthesis.h"
#include "abstraction/team/team_verifier.h"
#include "des/support/error.h"
#include "des/support/splitmix64.h"
#include "team_fixtures.h"

using namespace abstraction;

namespace {

// The events of follower i's start in `region` up to the plan's first state.
std::vector<des::EventId> start_events(const TeamModel& model, std::size_t i, RegionId region,
                                       des::StateId settled) {
  const des::Automaton& plant = model.follower(i).plant;
  std::vector<des::EventId> events{model.start_event(i, region)};
  des::StateId s = plant.successor(plant.initial_state(), events.back());
  while (s != settled) {
    REQUIRE(plant.transitions_from(s).size() == 1);
    events.push_back(plant.transitions_from(s).begin()->event);
    s = plant.transitions_from(s).begin()->target;
  }
  return events;
}

// The plan's steps with each wave's turns interleaved at random, as their events may
// come in flight.
std::vector<TeamPlanStep> interleaved(const TeamPlan& plan, des::SplitMix64& random) {
  std::vector<TeamPlanStep> steps;
  for (const std::vector<TeamPlanTurn>& wave : plan.waves) {
    std::vector<std::size_t> next;
    for (const TeamPlanTurn& turn : wave) next.push_back(turn.begin);
    for (;;) {
      std::vector<std::size_t> open;
      for (std::size_t k = 0; k < wave.size(); ++k)
        if (next[k] < wave[k].end) open.push_back(k);
      if (open.empty()) break;
      const std::size_t k = open[random.next() % open.size()];
      steps.push_back(plan.steps[next[k]++]);
    }
  }
  return steps;
}

// Whether followers i and j, in team plant states si and sj, lie apart in every pair of
// regions they may occupy, as measured between the regions' footprints.
class Separation {
 public:
  explicit Separation(const TeamModel& model) : model_(model) {
    for (std::size_t i = 0; i < model.size(); ++i) {
      const TeamFollower& f = model.follower(i);
      std::vector<std::vector<RegionId>>& where = where_.emplace_back(f.plant.num_states());
      for (RegionId r = 0; r < f.model.partition().num_regions(); ++r)
        for (const des::StateId s : region_states(f.model.partition(), f.layout, r)) where[s].push_back(r);
    }
  }
  bool apart(std::size_t i, des::StateId si, std::size_t j, des::StateId sj) const {
    const TeamFollower& a = model_.follower(i);
    const TeamFollower& b = model_.follower(j);
    for (const RegionId x : where_[i][si])
      for (const RegionId y : where_[j][sj])
        if (sector_distance(region_sector(a.model.partition(), x, a.offset),
                            region_sector(b.model.partition(), y, b.offset)) < model_.scenario().separation)
          return false;
    return true;
  }
  bool apart(const std::vector<des::StateId>& state) const {
    for (std::size_t i = 0; i < state.size(); ++i)
      for (std::size_t j = i + 1; j < state.size(); ++j)
        if (!apart(i, state[i], j, state[j])) return false;
    return true;
  }
  const std::vector<RegionId>& where(std::size_t i, des::StateId s) const { return where_[i][s]; }

 private:
  const TeamModel& model_;
  std::vector<std::vector<std::vector<RegionId>>> where_;  // [follower][state]
};

// Checks one plan wave by wave: each turn is a run of its follower's plant, those not
// flying wait where C0 is offered, and every joint state of every interleaving of a
// wave's turns keeps all apart; every follower forms at the end. Returns the waits.
std::size_t check_waves(const TeamModel& model, const Separation& separation, const TeamPlan& plan) {
  const std::size_t n = model.size();
  std::size_t waits = 0;
  std::vector<des::StateId> state = plan.start_states;
  for (const std::vector<TeamPlanTurn>& wave : plan.waves) {
    // The states each turn passes: every interleaving of the wave's turns has its
    // joint states among their combinations with the others' present states.
    std::vector<std::vector<des::StateId>> passes(n);
    for (const TeamPlanTurn& turn : wave) {
      const des::Automaton& plant = model.follower(turn.follower).plant;
      des::StateId s = state[turn.follower];
      passes[turn.follower].push_back(s);
      for (std::size_t k = turn.begin; k < turn.end; ++k) {
        const TeamPlanStep& next = plan.steps[k];
        REQUIRE(next.follower == turn.follower);
        CHECK(plant.alphabet()[next.event].controllable() == next.label.has_value());
        s = plant.successor(s, next.event);
        REQUIRE(s != des::kNoState);
        passes[turn.follower].push_back(s);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!passes[i].empty() || model.follower(i).plant.is_marked(state[i])) continue;
      // Waiting: where C0 is offered.
      const std::vector<RegionId>& at = separation.where(i, state[i]);
      REQUIRE(at.size() == 1);
      CHECK(model.follower(i).layout.hold[at[0]] != des::kNoState);
      ++waits;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const std::vector<des::StateId> one = passes[i].empty() ? std::vector<des::StateId>{state[i]} : passes[i];
        const std::vector<des::StateId> two = passes[j].empty() ? std::vector<des::StateId>{state[j]} : passes[j];
        for (const des::StateId x : one)
          for (const des::StateId y : two) REQUIRE(separation.apart(i, x, j, y));
      }
    for (std::size_t i = 0; i < n; ++i)
      if (!passes[i].empty()) state[i] = passes[i].back();
  }
  for (std::size_t i = 0; i < n; ++i) CHECK(model.follower(i).plant.is_marked(state[i]));
  return waits;
}

TeamSupervision prioritised(const TeamModel& model) {
  TeamSynthesisOptions options;
  options.route = TeamRoute::prioritised;
  return synthesise_team(model, options);
}

// The three of kThree on the prioritised route, with their scenario's flight options.
struct PrioritisedThree {
  TeamModel model = small_team(kThree);
  TeamSupervision supervision = prioritised(model);
  SimulationOptions simulation = simulation_options(model.follower(0).model.scenario());
};

}  // namespace

TEST_CASE("team plan: every plan of two is a word of the monolithic supervisor") {
  const TeamModel model = two_followers();
  const TeamFollower& a = model.follower(0);
  const TeamFollower& b = model.follower(1);
  const des::Automaton supervisor = explicit_monolithic(model);
  REQUIRE(supervisor.num_states() > 0);
  const TeamPlanner planner(model);
  des::SplitMix64 random(3);
  const auto step = [&](des::StateId s, std::size_t i, des::EventId e) {
    return supervisor.successor(s, supervisor.alphabet().find(model.follower(i).plant.alphabet()[e].name));
  };
  std::size_t planned = 0, admitted = 0, together = 0;
  for (RegionId ra = 0; ra < a.model.partition().num_regions(); ++ra)
    for (RegionId rb = 0; rb < b.model.partition().num_regions(); ++rb) {
      if (a.model.forbidden(ra) || b.model.forbidden(rb)) continue;
      INFO(a.model.partition().region_name(ra) << " and " << b.model.partition().region_name(rb));
      // Admitted by the supervisor: both starts enabled, one after the other.
      const des::StateId both =
          step(step(supervisor.initial_state(), 0, model.start_event(0, ra)), 1, model.start_event(1, rb));
      admitted += both != des::kNoState;
      const std::optional<TeamPlan> plan = planner.plan({ra, rb});
      if (!plan) continue;
      ++planned;
      // Start b, then a's detections before b's: another interleaving of the starts.
      des::StateId s = supervisor.initial_state();
      s = step(s, 1, model.start_event(1, rb));
      for (const des::EventId e : start_events(model, 0, ra, plan->start_states[0])) s = step(s, 0, e);
      const std::vector<des::EventId> of_b = start_events(model, 1, rb, plan->start_states[1]);
      for (std::size_t k = 1; k < of_b.size(); ++k) s = step(s, 1, of_b[k]);
      REQUIRE(s != des::kNoState);
      for (const TeamPlanStep& next : interleaved(*plan, random)) {
        s = step(s, next.follower, next.event);
        REQUIRE(s != des::kNoState);
      }
      CHECK(supervisor.is_marked(s));
      together += plan->waves.front().size() == 2;
    }
  CHECK(planned > 100);
  CHECK(planned <= admitted);
  CHECK(together > 0);
}

TEST_CASE("team plan: three fly in waves, wait where C0 is offered, stay apart and form") {
  const TeamModel model = small_team(kThree);
  REQUIRE(model.interacting_pairs().size() == 3);
  const TeamPlanner planner(model);
  const Separation separation(model);
  const std::size_t regions = model.follower(0).model.partition().num_regions();
  std::size_t planned = 0, refused = 0, conflicting = 0, waited = 0, sequential = 0, together = 0;
  for (RegionId r0 = 0; r0 < regions; ++r0)
    for (RegionId r1 = 0; r1 < regions; ++r1)
      for (RegionId r2 = 0; r2 < regions; ++r2) {
        const std::vector<RegionId> starts{r0, r1, r2};
        bool forbidden = false;
        for (std::size_t i = 0; i < 3; ++i) forbidden = forbidden || model.follower(i).model.forbidden(starts[i]);
        if (forbidden) {
          CHECK_FALSE(planner.plan(starts));
          continue;
        }
        std::string why;
        const std::optional<TeamPlan> plan = planner.plan(starts, &why);
        std::vector<des::StateId> state;
        for (std::size_t i = 0; i < 3; ++i) {
          const des::Automaton& plant = model.follower(i).plant;
          state.push_back(plant.successor(plant.initial_state(), model.start_event(i, starts[i])));
        }
        if (!separation.apart(state)) {
          ++conflicting;
          CHECK_FALSE(plan);
          continue;
        }
        if (!plan) {
          ++refused;
          CHECK_FALSE(why.empty());
          continue;
        }
        ++planned;
        std::multiset<std::size_t> flying;
        for (const std::vector<TeamPlanTurn>& wave : plan->waves) {
          REQUIRE_FALSE(wave.empty());
          for (const TeamPlanTurn& turn : wave) flying.insert(turn.follower);
        }
        CHECK(flying == std::multiset<std::size_t>{0, 1, 2});
        sequential += plan->waves.size() == 3;
        together += plan->waves.size() == 1;
        waited += check_waves(model, separation, *plan);
      }
  CHECK(planned > 1000);
  CHECK(conflicting > 0);
  CHECK(waited > 0);
  CHECK(sequential > 0);
  CHECK(together > 0);
  // The plan is more conservative than the monolithic supervisor: some separable starts
  // have no order of turns.
  CHECK(refused > 0);
}

TEST_CASE("team plan: two whose straight paths cross fly in two waves") {
  const TeamModel model(read_team_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/team_two_crossing.json"));
  const TeamPlanner planner(model);
  const Separation separation(model);
  std::vector<RegionId> starts;
  for (std::size_t i = 0; i < 2; ++i) {
    const TeamFollower& f = model.follower(i);
    starts.push_back(*f.model.partition().locate(f.model.scenario().follower_start));
  }
  const std::optional<TeamPlan> plan = planner.plan(starts);
  REQUIRE(plan);
  CHECK(plan->waves.size() == 2);
  CHECK(check_waves(model, separation, *plan) > 0);
  // Keyed joint starts over both horizons.
  std::size_t planned = 0, together = 0;
  for (std::uint64_t k = 0; k < 300; ++k) {
    std::vector<RegionId> regions;
    for (std::size_t i = 0; i < 2; ++i) {
      const PolarPartition& p = model.follower(i).model.partition();
      regions.push_back(p.locate(disc_start(p, des::splitmix64(2 * k + i))).value_or(0));
    }
    const std::optional<TeamPlan> one = planner.plan(regions);
    if (!one) continue;
    ++planned;
    together += one->waves.size() == 1;
    check_waves(model, separation, *one);
  }
  CHECK(planned > 200);
  CHECK(together > 100);
}

TEST_CASE("team plan controller: follows the plan, refuses any other event") {
  const TeamModel model = small_team(kThree);
  TeamSynthesisOptions options;
  CHECK(synthesise_team(model, options).route == TeamRoute::prioritised);  // automatic, three
  options.route = TeamRoute::prioritised;
  const TeamSupervision supervision = synthesise_team(model, options);
  REQUIRE(supervision.planner);
  CHECK_FALSE(supervision.empty());
  const PolarPartition& p = model.follower(0).model.partition();
  // The first joint start whose plan has two waves, one of them with two turns.
  std::vector<RegionId> starts;
  std::optional<TeamPlan> plan;
  for (RegionId r0 = 0; r0 < p.num_regions() && !plan; ++r0)
    for (RegionId r1 = 0; r1 < p.num_regions() && !plan; ++r1)
      for (RegionId r2 = 0; r2 < p.num_regions() && !plan; ++r2) {
        starts = {r0, r1, r2};
        plan = supervision.planner->plan(starts);
        if (plan && (plan->waves.size() != 2 || plan->waves[0].size() + plan->waves[1].size() != 3)) plan.reset();
      }
  REQUIRE(plan);
  const std::unique_ptr<TeamController> controller = make_team_controller(model, supervision);
  for (std::size_t i = 0; i < 3; ++i) REQUIRE(controller->admit(i, starts[i]));
  for (std::size_t i = 0; i < 3; ++i)
    for (const des::EventId e : start_events(model, i, starts[i], plan->start_states[i]))
      if (e != model.start_event(i, starts[i])) controller->observe(i, e);
  REQUIRE(controller->rank() == plan->steps.size());
  // Like a flight: every decision due, then one pending event of a random follower.
  std::vector<std::size_t> next(3, 0);
  for (const std::vector<TeamPlanTurn>& wave : plan->waves)
    for (const TeamPlanTurn& turn : wave) next[turn.follower] = turn.begin;
  des::SplitMix64 random(5);
  std::size_t k = 0;
  while (!controller->formed()) {
    REQUIRE(k < plan->steps.size());
    if (const std::optional<TeamController::Decision> decision = controller->decide()) {
      const TeamPlanStep& planned = plan->steps[next[decision->follower]++];
      CHECK(planned.follower == decision->follower);
      REQUIRE(planned.label);
      CHECK(*planned.label == decision->label);
    } else {
      std::vector<std::size_t> moving;
      for (std::size_t i = 0; i < 3; ++i)
        if (next[i] < plan->steps.size() && plan->steps[next[i]].follower == i && !plan->steps[next[i]].label)
          moving.push_back(i);
      REQUIRE_FALSE(moving.empty());
      const std::size_t i = moving[random.next() % moving.size()];
      // Any other event is refused, and changes nothing.
      CHECK_THROWS_AS(controller->observe(i, model.follower(i).model.events().detection(starts[i])),
                      des::ModelError);
      controller->observe(i, plan->steps[next[i]++].event);
    }
    ++k;
    CHECK(controller->rank() == plan->steps.size() - k);
  }
  CHECK(k == plan->steps.size());

  // A start in conflict with one admitted before is refused, with the reason.
  controller->reset();
  REQUIRE(controller->admit(0, starts[0]));
  REQUIRE(controller->admit(1, starts[1]));
  const TeamPlanner& planner = *supervision.planner;
  std::optional<RegionId> clash;
  for (RegionId r = 0; r < p.num_regions() && !clash; ++r)
    if (!model.follower(2).model.forbidden(r) && planner.conflict(0, starts[0], 2, r)) clash = r;
  REQUIRE(clash);
  CHECK_FALSE(controller->admit(2, *clash));
  CHECK(controller->refusal().find("start in conflict") != std::string::npos);
}

TEST_CASE("team plan flights: three keep the separation and form, the verifier finds them clean") {
  const TeamModel model = small_team(kThree);
  TeamSynthesisOptions options;
  options.route = TeamRoute::prioritised;
  const TeamSupervision supervision = synthesise_team(model, options);
  TeamVerifyOptions verify;
  verify.runs = 40;
  const TeamVerifyResult result = verify_team(model, supervision, verify);
  INFO(team_verdict(result));
  for (const TeamCounterexample& c : result.counterexamples) INFO(c.reason);
  CHECK(result.runs == 40);
  CHECK(result.clean());
  CHECK(result.min_separation >= model.scenario().separation);
  CHECK(result.max_abstract_steps <= result.max_progress_bound);

  // The same plans judged against a separation three times theirs: the flights come
  // closer than that, and the verifier says so.
  const TeamModel wide = small_team(kThree, 6);
  const TeamVerifyResult strict = verify_team(wide, supervision, verify);
  CHECK(strict.failures > 0);
  REQUIRE_FALSE(strict.counterexamples.empty());
  CHECK(strict.counterexamples[0].reason.find("closer than the separation 6") != std::string::npos);
}

TEST_CASE("team plan: a start is planned once and that plan is the one flown") {
  const PrioritisedThree three;
  const TeamModel& model = three.model;
  const TeamSupervision& supervision = three.supervision;
  const TeamPlanner& planner = *supervision.planner;
  SimulationOptions simulation = three.simulation;
  // Keyed starts until one has a plan: its flight with the shared plan is the flight
  // that plans for itself.
  std::vector<Vec2> starts;
  PlannedStart planned;
  for (std::uint64_t key = 1; !planned.plan; ++key) {
    REQUIRE(key < 1000);
    starts.clear();
    for (std::size_t i = 0; i < model.size(); ++i)
      starts.push_back(disc_start(model.follower(i).model.partition(), des::splitmix64(key * 7 + i)));
    planned = planner.plan_start(starts);
  }
  CHECK(planned.regions.size() == model.size());
  CHECK(planned.time_bound == planner.time_bound(*planned.plan));
  const TeamSimulationResult alone = simulate_team(model, supervision, starts, simulation);
  const TeamSimulationResult shared = simulate_team(model, supervision, starts, simulation, &planned);
  REQUIRE(alone.trace.size() == shared.trace.size());
  for (std::size_t k = 0; k < alone.trace.size(); ++k) CHECK(alone.trace[k].event == shared.trace[k].event);
  CHECK(alone.status == shared.status);
  CHECK(to_json(model, planned)["steps"] == planned.plan->steps.size());

  // The controller flies the plan it is given, not one of its own: a refusal handed in
  // for these very starts is the refusal the flight reports.
  PlannedStart refused;
  refused.regions = planned.regions;
  refused.refusal = "the refusal handed in";
  const TeamSimulationResult stopped = simulate_team(model, supervision, starts, simulation, &refused);
  CHECK(stopped.status == SimulationStatus::no_rank_at_start);
  CHECK(stopped.stop_reason.find("the refusal handed in") != std::string::npos);
  CHECK(to_json(model, refused)["refused"] == "the refusal handed in");
  // A start beyond a follower's horizon has no plan.
  std::vector<Vec2> outside = starts;
  outside[1] = Vec2(1e6, 0);
  const PlannedStart beyond = planner.plan_start(outside);
  CHECK_FALSE(beyond.plan);
  CHECK(beyond.refusal.find("beyond its horizon") != std::string::npos);
}

TEST_CASE("team plan: a follower waiting at its start is kept apart by where it holds") {
  // Against the flights: each follower that waits at its start stays, while it waits,
  // within the margin of the points the planner says it holds at, and every flight keeps
  // the separation. The hold points admit at least the starts the regions admit.
  const PrioritisedThree three;
  const TeamModel& model = three.model;
  const TeamSupervision& supervision = three.supervision;
  const TeamPlanner& planner = *supervision.planner;
  SimulationOptions simulation = three.simulation;
  std::size_t by_regions = 0, by_holds = 0, waited = 0;
  for (std::uint64_t key = 1; key <= 150; ++key) {
    std::vector<Vec2> starts;
    for (std::size_t i = 0; i < model.size(); ++i)
      starts.push_back(disc_start(model.follower(i).model.partition(), des::splitmix64(key * 11 + i)));
    const PlannedStart planned = planner.plan_start(starts);
    const bool regions_admit = planner.plan(planned.regions).has_value();
    by_regions += regions_admit;
    if (!planned.plan) {
      INFO("key " << key << ": " << planned.refusal);
      CHECK_FALSE(regions_admit);
      continue;
    }
    ++by_holds;
    const TeamSimulationResult flight = simulate_team(model, supervision, starts, simulation, &planned);
    INFO("key " << key << ": " << flight.stop_reason);
    REQUIRE(flight.status == SimulationStatus::completed);
    CHECK(flight.min_separation >= model.scenario().separation);
    for (const TeamWait& wait : flight.waits) {
      if (wait.t != 0) continue;  // a wait at the start, before any label of its own
      const std::size_t i = wait.follower;
      const std::vector<Vec2> holds = planner.hold_points(i, planned.regions[i], starts[i]);
      REQUIRE_FALSE(holds.empty());
      ++waited;
      for (const Sample& sample : flight.followers[i].samples) {
        if (sample.label != Label::C0 || sample.region != planned.regions[i]) break;
        double nearest = INFINITY;
        for (const Vec2& p : holds) nearest = std::min(nearest, (sample.relative - p).norm());
        CHECK(nearest <= TeamPlanner::kHoldMargin);
      }
    }
  }
  CHECK(by_holds >= by_regions);
  CHECK(by_holds > by_regions);  // the hold points admit starts the regions refuse
  CHECK(waited > 10);
}
