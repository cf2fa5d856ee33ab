// A team of two followers end to end on a small partition: the team plant admits starts,
// the modular route's conjunction has the monolithic supervisor's languages (de Queiroz
// & Cury 2000, Theorem 4.1, checked against the explicit engine), the controller's rank
// falls by one at every abstract step from every admitted joint start whatever order the
// detections come in, no joint state it reaches puts the two in conflicting regions
// (measured by sector_distance, not through the conflict list), and a flight keeps the
// separation.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "abstraction/partition/sector_distance.h"
#include "abstraction/team/team_controller.h"
#include "abstraction/team/team_model.h"
#include "abstraction/team/team_separation.h"
#include "abstraction/team/team_simulation.h"
#include "abstraction/team/team_summary.h"
#include "abstraction/team/team_synthesis.h"
#include "abstraction/team/team_verifier.h"
#include "abstraction/verification/verifier.h"
#include "des/checks/language.h"
#include "des/operations/synchronous_product.h"
#include "des/support/json_input.h"
#include "des/support/splitmix64.h"
#include "des/symbolic/symbolic_supcon.h"
#include "team_fixtures.h"

using namespace abstraction;


TEST_CASE("team plant: the supervisor admits the start, then the detection follows") {
  const TeamModel model = two_followers();
  const TeamFollower& a = model.follower(0);
  const PolarPartition& p = a.model.partition();
  const RegionId r = p.id({1, 2});
  const des::EventId start = model.start_event(0, r);
  CHECK(a.plant.alphabet()[start].name == "a.start_2_3");
  CHECK(a.plant.alphabet()[start].controllable());
  const des::StateId started = a.plant.successor(a.plant.initial_state(), start);
  REQUIRE(started == a.layout.started[r]);
  CHECK(a.plant.state_label(started) == "P_2_3");
  CHECK(a.plant.successor(started, a.model.events().detection(r)) == a.layout.decision[r]);
  // The initial state raises no detection any more.
  CHECK(a.plant.successor(a.plant.initial_state(), a.model.events().detection(r)) == des::kNoState);
  for (RegionId q = 0; q < p.num_regions(); ++q)
    CHECK((a.layout.started[q] == des::kNoState) == a.model.forbidden(q));
}

TEST_CASE("team: the modules' conjunction is the monolithic supervisor") {
  const TeamModel model = two_followers();
  REQUIRE(model.interacting_pairs().size() == 1);
  TeamSynthesisOptions options;
  options.route = TeamRoute::modular;
  const TeamSupervision modular = synthesise_team(model, options);
  REQUIRE(modular.nonconflict);
  CHECK(modular.nonconflict->verdict == des::ConflictVerdict::nonconflicting);
  REQUIRE(modular.modules.size() == 3);
  CHECK(modular.modules[2].name == "a|b");

  // The explicit engine's monolithic supervisor, from the same plants, specifications
  // and separation patterns.
  const des::Automaton monolithic = explicit_monolithic(model);
  REQUIRE(monolithic.num_states() > 0);
  std::vector<const des::Automaton*> modules;
  for (const TeamModule& m : modular.modules) modules.push_back(&m.supervisor);
  const des::Automaton conjunction = des::synchronous_product(modules);
  const des::Verdict same = des::languages_equal(conjunction, monolithic);
  INFO(same.explanation);
  CHECK(same.holds);

  options.route = TeamRoute::monolithic;
  const TeamSupervision symbolic = synthesise_team(model, options);
  CHECK(symbolic.states == std::to_string(monolithic.num_states()));
  CHECK(symbolic.ranks.initial_rank == modular.ranks.initial_rank);
}

TEST_CASE("team controller: the rank falls by one per step and the two stay apart") {
  const TeamModel model = two_followers();
  const TeamSupervision supervision = synthesise_team(model);
  REQUIRE_FALSE(supervision.empty());
  const TeamFollower& a = model.follower(0);
  const TeamFollower& b = model.follower(1);
  const double separation = model.scenario().separation;
  des::SplitMix64 random(7);
  std::size_t admitted = 0, waits = 0;
  for (RegionId ra = 0; ra < a.model.partition().num_regions(); ++ra)
    for (RegionId rb = 0; rb < b.model.partition().num_regions(); ++rb) {
      if (a.model.forbidden(ra) || b.model.forbidden(rb)) continue;
      const std::unique_ptr<TeamController> controller = make_team_controller(model, supervision);
      if (!controller->admit(0, ra) || !controller->admit(1, rb)) continue;
      controller->observe(0, a.model.events().detection(ra));
      controller->observe(1, b.model.events().detection(rb));
      std::optional<std::size_t> rank = controller->rank();
      if (!rank) continue;
      ++admitted;
      INFO(a.model.partition().region_name(ra) << " and " << b.model.partition().region_name(rb));
      // Walk: decisions while the controller takes them, else one pending event of a
      // random follower (whatever the team plants allow next).
      std::vector<des::StateId> state{a.plant.successor(a.plant.successor(a.plant.initial_state(),
                                                                            model.start_event(0, ra)),
                                                       a.model.events().detection(ra)),
                                     b.plant.successor(b.plant.successor(b.plant.initial_state(),
                                                                            model.start_event(1, rb)),
                                                       b.model.events().detection(rb))};
      const std::size_t bound = *rank;
      for (std::size_t step = 0; !controller->formed(); ++step) {
        REQUIRE(step < bound);
        for (RegionId x : occupied(a, state[0]))
          for (RegionId y : occupied(b, state[1]))
            REQUIRE(sector_distance(region_sector(a.model.partition(), x, a.offset),
                                    region_sector(b.model.partition(), y, b.offset)) >= separation);
        const std::size_t before = *controller->rank();
        if (const auto decision = controller->decide()) {
          const TeamFollower& f = model.follower(decision->follower);
          state[decision->follower] = f.plant.successor(state[decision->follower], FormationEvents::label(decision->label));
        } else {
          ++waits;
          std::vector<std::pair<std::size_t, des::EventId>> pending;
          for (std::size_t i = 0; i < 2; ++i)
            for (const des::Transition& t : model.follower(i).plant.transitions_from(state[i]))
              if (!model.follower(i).plant.alphabet()[t.event].controllable()) pending.emplace_back(i, t.event);
          REQUIRE_FALSE(pending.empty());
          const auto [i, event] = pending[random.next() % pending.size()];
          controller->observe(i, event);
          state[i] = model.follower(i).plant.successor(state[i], event);
        }
        REQUIRE(controller->rank());
        CHECK(*controller->rank() < before);
      }
    }
  CHECK(admitted > 50);
  CHECK(waits > 0);
}

TEST_CASE("team flight: both form, apart, from the file's starts") {
  const TeamModel model = two_followers();
  const TeamSupervision supervision = synthesise_team(model);
  std::vector<Vec2> starts;
  for (const TeamMember& m : model.scenario().followers) starts.push_back(m.scenario.follower_start);
  SimulationOptions options = simulation_options(model.follower(0).model.scenario());
  const TeamSimulationResult smoothed = simulate_team(model, supervision, starts, options);
  INFO(smoothed.stop_reason);
  REQUIRE(smoothed.status == SimulationStatus::completed);
  options.smoothing = false;
  const TeamSimulationResult unsmoothed = simulate_team(model, supervision, starts, options);
  const TeamSummary summary = summarize_team(model, supervision, smoothed, unsmoothed);
  CHECK(summary.formation_kept);
  CHECK_FALSE(summary.entered_forbidden);
  CHECK(summary.min_separation >= model.scenario().separation);
  REQUIRE(summary.progress_bound);
  CHECK(summary.abstract_steps <= *summary.progress_bound);
  CHECK(summary.succeeded());
  // Both start 7 m and more from their desired positions, in the other's way.
  CHECK(smoothed.followers[0].samples.front().relative.norm() > 3);
}

TEST_CASE("team verifier: clean flights whatever the threads, and a wider separation fails") {
  const TeamModel model = two_followers();
  const TeamSupervision supervision = synthesise_team(model);
  TeamVerifyOptions options;
  options.runs = 30;
  options.seed = 5;
  const TeamVerifyResult one = verify_team(model, supervision, options);
  options.threads = 2;
  const TeamVerifyResult two = verify_team(model, supervision, options);
  CHECK(one.clean());
  CHECK(one.runs == 30);
  CHECK(one.draws >= 30);
  CHECK(one.min_separation >= 2);
  CHECK(one.max_abstract_steps <= one.max_progress_bound);
  CHECK(team_verify_report(model, one).dump() == team_verify_report(model, two).dump());

  // The same supervisor judged against 20 m, which it was not made to keep: the rings'
  // centres are 8 m apart and their radius 3.3 m, so every flight comes closer, and
  // the counterexample says who and when.
  const TeamModel wider = two_followers(20);
  const TeamVerifyResult judged = verify_team(wider, supervision, options);
  CHECK(judged.failures == judged.runs);
  REQUIRE_FALSE(judged.counterexamples.empty());
  const TeamCounterexample& first = judged.counterexamples.front();
  CHECK_THAT(first.reason, Catch::Contains("a and b came"));
  CHECK(first.starts.size() == 2);
  CHECK_FALSE(first.trace.empty());
}

TEST_CASE("followers whose partitions, tables and certificates agree share their region checks") {
  const TeamModel model = two_followers();
  const FormationModel& a = model.follower(0).model;
  const FormationModel& b = model.follower(1).model;
  // The leader lies elsewhere in each one's frame, so their plants differ.
  REQUIRE(a.abstraction().forbidden != b.abstraction().forbidden);
  REQUIRE(same_region_checks(a, b));
  VerifyOptions options;
  options.samples = 24;
  options.closed_loop = false;
  nlohmann::ordered_json first = verify_report(a, options, verify(a, nullptr, options));
  nlohmann::ordered_json second = verify_report(b, options, verify(b, nullptr, options));
  first.erase("scenario");
  second.erase("scenario");
  CHECK(first == second);
  CHECK(first["trajectories"].get<std::size_t>() > 1000);

  ModelOptions certified;
  certified.assume_certified = true;
  Scenario table = b.scenario();
  VertexTable flipped = table.tables.table(5, Label::Cr_plus);
  for (Vec2& v : flipped) v = -v;
  table.tables.set_table(5, Label::Cr_plus, flipped);
  CHECK_FALSE(same_region_checks(a, FormationModel(table, certified)));
  Scenario slower = b.scenario();
  slower.transition_time *= 2;
  CHECK_FALSE(same_region_checks(a, FormationModel(slower, certified)));
  Scenario windy = b.scenario();
  windy.real_air.declared = true;
  CHECK_FALSE(same_region_checks(FormationModel(windy, certified), FormationModel(windy, certified)));
}
