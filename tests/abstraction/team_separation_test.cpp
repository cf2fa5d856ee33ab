// Two followers synthesised together on the explicit engine with the separation
// patterns: every joint state the supervisor admits keeps the two followers' possible
// regions at least the separation apart, measured directly with sector_distance (not
// through the conflict list), both can still reach their formation, and the symbolic
// engine gives the same supervisor.

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <tuple>
#include <set>
#include <string>
#include <vector>

#include "abstraction/model/plant_builder.h"
#include "abstraction/partition/control_label.h"
#include "abstraction/partition/sector_distance.h"
#include "abstraction/team/team_separation.h"
#include "des/automaton_difference.h"
#include "des/core/automaton.h"
#include "des/operations/event_renaming.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/supcon.h"
#include "paper_fixtures.h"

using namespace abstraction;

namespace {

des::Automaton prefixed(const des::Automaton& a, const std::string& prefix) {
  std::vector<std::string> names;
  for (const des::Event& e : a.alphabet()) names.push_back(prefix + e.name);
  des::Automaton renamed = des::rename_events(a, names);
  renamed.set_name(prefix + a.name());
  return renamed;
}

/// The plant with its initial state moved to the decision state of `start`: the follower
/// is known to start there, so the first detection is behind it.
des::Automaton started_in(const Abstraction& a, RegionId start) {
  const des::Automaton& plant = a.plant;
  des::AutomatonBuilder builder(plant.name(), plant.alphabet());
  for (des::StateId s = 0; s < plant.num_states(); ++s) {
    builder.add_state(plant.state_label(s));
    builder.set_marked(s, plant.is_marked(s));
    for (const des::Transition& t : plant.transitions_from(s)) builder.add_transition(s, t.event, t.target);
  }
  builder.add_initial(a.layout.decision[start]);
  return std::move(builder).build();
}

/// The regions a follower in plant state s may occupy, read from the layout state by
/// state (the inverse of region_states): its region, and for a moving state also the
/// region across the exit edge.
std::map<des::StateId, std::set<RegionId>> occupied(const PolarPartition& p, const PlantLayout& layout) {
  std::map<des::StateId, std::set<RegionId>> where;
  for (RegionId r = 0; r < p.num_regions(); ++r) {
    for (des::StateId s : {layout.decision[r], layout.after_ob[r], layout.hold[r]})
      if (s != des::kNoState) where[s].insert(r);
    for (const Label label : kLabels) {
      const des::StateId m = layout.moving[r][static_cast<int>(label)];
      if (m == des::kNoState) continue;
      where[m].insert(r);
      if (const auto next = p.neighbour(r, *exit_edge(label))) where[m].insert(*next);
    }
  }
  return where;
}

}  // namespace

TEST_CASE("region states: a crossing follower is in both regions") {
  const PolarPartition p(10, 4, 7);
  const Abstraction a = build_abstraction(p, test::paper_certification(p), std::vector<std::uint8_t>(p.num_regions(), 0));
  // Ring 1, sector 3 exits outward into ring 2, sector 3: M_1_3_Cr+ is in both.
  const RegionId inner = p.id({0, 2}), outer = p.id({1, 2});
  const des::StateId crossing = a.layout.moving[inner][static_cast<int>(Label::Cr_plus)];
  REQUIRE(crossing != des::kNoState);
  for (const RegionId r : {inner, outer}) {
    const std::vector<des::StateId> states = region_states(p, a.layout, r);
    CHECK(std::count(states.begin(), states.end(), crossing) == 1);
    CHECK(std::count(states.begin(), states.end(), a.layout.decision[r]) == 1);
  }
  // And in no region that is neither.
  const std::vector<des::StateId> far = region_states(p, a.layout, p.id({2, 5}));
  CHECK(std::count(far.begin(), far.end(), crossing) == 0);
}

TEST_CASE("two followers: the supervisor keeps them apart and can form") {
  const PolarPartition p(10, 4, 7);
  const Certification certification = test::paper_certification(p);
  const std::vector<std::uint8_t> free_space(p.num_regions(), 0);
  const Abstraction a = build_abstraction(p, certification, free_space);
  const Abstraction b = build_abstraction(p, certification, free_space);
  // Desired positions 8 m apart: the outer rings of the two partitions overlap.
  const Vec2 oa(-4, 0), ob(4, 0);
  const double separation = 2;
  const auto conflicts = conflicting_regions(p, oa, p, ob, separation);
  REQUIRE_FALSE(conflicts.empty());

  // Follower 1 starts on its partition's far left (outer ring, 180-240 degrees), follower
  // 2 on its far right (outer ring, 0-60 degrees), both outside every conflict.
  const RegionId start_a = p.id({2, 3}), start_b = p.id({2, 0});
  for (const auto& [x, y] : conflicts) CHECK_FALSE((x == start_a && y == start_b));
  const des::Automaton pa = prefixed(started_in(a, start_a), "f1."), pb = prefixed(started_in(b, start_b), "f2.");
  const des::Automaton sa = prefixed(a.spec, "f1."), sb = prefixed(b.spec, "f2.");
  des::SupconOptions options;
  options.forbidden = separation_patterns(p, a.layout, 0, p, b.layout, 1, conflicts);
  options.naming = des::StateNaming::always;  // matched by name against the symbolic engine's
  const des::SupconResult result = des::supcon({&pa, &pb}, {&sa, &sb}, options);
  REQUIRE(result.supervisor.num_states() > 0);
  CHECK(result.supervisor.num_marked() > 0);
  CHECK(result.stats.bad_states > 0);

  // Walk the supervisor together with the two plants: every joint state it reaches must
  // keep every region follower 1 may be in at least `separation` from every region
  // follower 2 may be in.
  const auto where_a = occupied(p, a.layout), where_b = occupied(p, b.layout);
  struct Joint {
    des::StateId sup, x, y;
    bool operator<(const Joint& o) const {
      return std::tie(sup, x, y) < std::tie(o.sup, o.x, o.y);
    }
  };
  std::set<Joint> seen{{result.supervisor.initial_state(), pa.initial_state(), pb.initial_state()}};
  std::vector<Joint> stack(seen.begin(), seen.end());
  std::size_t checked = 0;
  while (!stack.empty()) {
    const Joint j = stack.back();
    stack.pop_back();
    if (where_a.count(j.x) && where_b.count(j.y))
      for (RegionId ra : where_a.at(j.x))
        for (RegionId rb : where_b.at(j.y)) {
          ++checked;
          INFO(p.region_name(ra) << " and " << p.region_name(rb));
          CHECK(sector_distance(region_sector(p, ra, oa), region_sector(p, rb, ob)) >= separation);
        }
    for (const des::Transition& t : result.supervisor.transitions_from(j.sup)) {
      const std::string& event = result.supervisor.alphabet()[t.event].name;
      Joint next{t.target, j.x, j.y};
      if (event.rfind("f1.", 0) == 0)
        next.x = pa.successor(j.x, pa.alphabet().find(event));
      else
        next.y = pb.successor(j.y, pb.alphabet().find(event));
      REQUIRE(next.x != des::kNoState);
      REQUIRE(next.y != des::kNoState);
      if (seen.insert(next).second) stack.push_back(next);
    }
  }
  CHECK(checked > 100);

  // The symbolic engine, given the same patterns, finds the same supervisor.
  des::SymbolicSupconOptions symbolic;
  symbolic.forbidden = options.forbidden;
  symbolic.naming = des::StateNaming::always;
  symbolic.explicit_states = 1000000;
  const des::SymbolicSupconResult bdd = des::symbolic_supcon({&pa, &pb}, {&sa, &sb}, symbolic);
  REQUIRE(bdd.explicit_supervisor);
  CHECK(des::test::first_difference_up_to_numbering(*bdd.explicit_supervisor, result.supervisor) == "");
}
