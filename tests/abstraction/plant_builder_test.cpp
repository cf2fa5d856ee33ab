#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "abstraction/certification/certification.h"
#include "abstraction/model/fig3_supervisor.h"
#include "abstraction/model/leader_geometry.h"
#include "abstraction/model/plant_builder.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/checks/controllability.h"
#include "des/checks/nonblocking.h"
#include "des/support/error.h"
#include "des/synthesis/supcon.h"
#include "paper_fixtures.h"

using namespace abstraction;
using namespace abstraction::test;

namespace {

// The region across each exit edge, worked out from the ring and sector indices alone.
std::optional<RegionIndex> expected_neighbour(const PolarPartition& p, RegionIndex at,
                                              Label label) {
  const int s = p.num_sectors();
  switch (label) {
    case Label::Cr_plus:
      if (at.ring + 1 == p.num_rings()) return std::nullopt;
      return RegionIndex{at.ring + 1, at.sector};
    case Label::Cr_minus: return RegionIndex{at.ring - 1, at.sector};
    case Label::Ctheta_plus: return RegionIndex{at.ring, (at.sector + 1) % s};
    case Label::Ctheta_minus: return RegionIndex{at.ring, (at.sector + s - 1) % s};
    case Label::C0: break;
  }
  return std::nullopt;
}

std::string suffix(RegionIndex at) {
  return std::to_string(at.ring + 1) + "_" + std::to_string(at.sector + 1);
}

// Counts derived from the construction. With a_r the labels offered in region r (C0
// included), e_r its exit labels, F the regions that are not forbidden and O the obstacle
// regions:
//   states      = 1 (I) + N (D) + O (A) + #{r : C0 offered} (H) + sum e_r (M)
//                 + 1 (outside, when some outer-ring region offers Cr+)
//   transitions = F (from I) + sum a_r (the labels, from D or A) + O (Ob) + sum e_r (one
//                 detection from each M)
struct Counts {
  std::size_t states = 0, transitions = 0;
};

Counts expected_counts(const PolarPartition& p, const Certification& c,
                       const std::vector<std::uint8_t>& forbidden,
                       const std::vector<std::uint8_t>& obstacle) {
  Counts counts{1 + p.num_regions(), 0};
  bool leaves = false;
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    const RegionIndex at = p.index(id);
    counts.transitions += !forbidden[id];
    counts.states += obstacle[id];
    counts.transitions += obstacle[id];
    for (Label label : kLabels) {
      if (!c.available(id, label) || (label == Label::Cr_minus && at.ring == 0)) continue;
      counts.states += 1;             // H for C0, M for an exit label
      counts.transitions += 1;        // the label itself
      counts.transitions += label != Label::C0;  // the detection out of M
      leaves |= label == Label::Cr_plus && at.ring + 1 == p.num_rings();
    }
  }
  counts.states += leaves;
  return counts;
}

// Every state of the plant against the construction rules, region by region.
void check_plant_structure(const PolarPartition& p, const Certification& c,
                           const Abstraction& a, int target_ring) {
  const des::Automaton& plant = a.plant;
  const PlantLayout& layout = a.layout;
  const des::Alphabet& events = plant.alphabet();
  REQUIRE(plant.is_deterministic());
  REQUIRE(plant.initial_state() == layout.initial);
  for (const des::Event& e : events)
    CHECK(e.controllable() == parse_label(e.name).has_value());

  // I offers exactly the detections into regions that are not forbidden.
  std::size_t offered = 0;
  for (const des::Transition& t : plant.transitions_from(layout.initial)) {
    const std::string& name = events[t.event].name;
    REQUIRE(name.rfind("d_", 0) == 0);
    bool found = false;
    for (RegionId id = 0; id < p.num_regions(); ++id)
      if (detection_event(p, id) == name) {
        CHECK_FALSE(a.forbidden[id]);
        CHECK(t.target == layout.decision[id]);
        found = true;
      }
    CHECK(found);
    ++offered;
  }
  CHECK(offered == p.num_regions() - std::count(a.forbidden.begin(), a.forbidden.end(), 1));

  std::size_t marked = 0;
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    const RegionIndex at = p.index(id);
    des::StateId chooser = layout.decision[id];
    CHECK(plant.state_label(layout.decision[id]) == "D_" + suffix(at));
    if (a.obstacle[id]) {
      // D of an obstacle region raises Ob and nothing else; A offers the labels.
      auto row = plant.transitions_from(chooser);
      REQUIRE(row.size() == 1);
      CHECK(events[row.begin()->event].name == kObstacleEvent);
      CHECK(row.begin()->target == layout.after_ob[id]);
      chooser = layout.after_ob[id];
      CHECK(plant.state_label(chooser) == "A_" + suffix(at));
    } else {
      CHECK(layout.after_ob[id] == des::kNoState);
    }
    std::size_t labels = 0;
    for (Label label : kLabels) {
      const bool offered_here =
          c.available(id, label) && !(label == Label::Cr_minus && at.ring == 0);
      const des::StateId to = plant.successor(chooser, events.find(std::string(label_name(label))));
      CHECK((to != des::kNoState) == offered_here);
      if (to == des::kNoState) {
        if (label != Label::C0) CHECK(layout.moving[id][static_cast<int>(label)] == des::kNoState);
        continue;
      }
      ++labels;
      if (label == Label::C0) {
        CHECK(to == layout.hold[id]);
        CHECK(plant.transitions_from(to).empty());
        CHECK(plant.is_marked(to) == (at.ring == target_ring));
        CHECK(plant.state_label(to) == "H_" + suffix(at));
        marked += plant.is_marked(to);
        continue;
      }
      CHECK(to == layout.moving[id][static_cast<int>(label)]);
      CHECK(plant.state_label(to) == "M_" + suffix(at) + "_" + std::string(label_name(label)));
      auto row = plant.transitions_from(to);
      REQUIRE(row.size() == 1);
      const std::optional<RegionIndex> across = expected_neighbour(p, at, label);
      if (across) {
        CHECK(events[row.begin()->event].name == "d_" + suffix(*across));
        CHECK(row.begin()->target == layout.decision[p.id(*across)]);
      } else {
        CHECK(events[row.begin()->event].name == kOutsideEvent);
        CHECK(row.begin()->target == layout.outside);
        CHECK(plant.transitions_from(layout.outside).empty());
      }
    }
    CHECK(plant.transitions_from(chooser).size() == labels);
  }
  CHECK(plant.num_marked() == marked);
}

// No transition of `supervisor` is a detection into a forbidden region or d_out, so it
// never enters a forbidden region's D state.
bool avoids(const des::Automaton& supervisor, const PolarPartition& p,
            const std::vector<std::uint8_t>& forbidden) {
  std::set<std::string> banned{kOutsideEvent};
  for (RegionId id = 0; id < p.num_regions(); ++id)
    if (forbidden[id]) banned.insert(detection_event(p, id));
  for (const des::Transition& t : supervisor.transitions())
    if (banned.count(supervisor.alphabet()[t.event].name)) return false;
  return true;
}

}  // namespace

TEST_CASE("plant of the paper's partition: 1009 states, 1672 transitions") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  const std::vector<std::uint8_t> none(p.num_regions(), 0);
  const Abstraction a = build_abstraction(p, c, none);
  // All five labels certify in the 171 regions but Cr- in the 19 of ring 1: states
  // 1 + 171 (D) + 171 (H) + (4 * 171 - 19) (M) + 1 (outside) = 1009; transitions
  // 171 (I) + (5 * 171 - 19) (labels) + 665 (detections out of M) = 1672.
  CHECK(a.plant.num_states() == 1009);
  CHECK(a.plant.num_transitions() == 1672);
  const Counts counts = expected_counts(p, c, a.forbidden, a.obstacle);
  CHECK(counts.states == 1009);
  CHECK(counts.transitions == 1672);
  CHECK(a.plant.num_marked() == 19);
  check_plant_structure(p, c, a, 0);
}

TEST_CASE("plant structure on a small partition with an obstacle and another target ring") {
  PolarPartition p(12, 4, 5);  // 3 rings of 4 sectors
  Certification c(p.num_regions());
  c.assume_certified(p);
  std::vector<std::uint8_t> forbidden(p.num_regions(), 0);
  forbidden[p.id({1, 0})] = 1;  // R_2_1, so R_3_1 raises Ob
  AbstractionOptions options;
  options.target_ring = 1;
  const Abstraction a = build_abstraction(p, c, forbidden, options);
  CHECK(names_of(p, a.obstacle) == std::set<std::string>{"R_3_1"});
  // States 1 + 12 (D) + 1 (A) + 12 (H) + (4 * 12 - 4) (M) + 1 (outside) = 71;
  // transitions 11 (I) + (5 * 12 - 4) (labels) + 1 (Ob) + 44 (detections) = 112.
  CHECK(a.plant.num_states() == 71);
  CHECK(a.plant.num_transitions() == 112);
  const Counts counts = expected_counts(p, c, a.forbidden, a.obstacle);
  CHECK(counts.states == 71);
  CHECK(counts.transitions == 112);
  check_plant_structure(p, c, a, 1);
}

TEST_CASE("plant structure under the paper's certification and leaders") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  for (const Vec2& leader : {kPaperLeader, kLeaderOnPath}) {
    const Abstraction a =
        build_abstraction(p, c, forbidden_regions(p, leader, kSafetyRadius));
    const Counts counts = expected_counts(p, c, a.forbidden, a.obstacle);
    CHECK(a.plant.num_states() == counts.states);
    CHECK(a.plant.num_transitions() == counts.transitions);
    check_plant_structure(p, c, a, 0);
  }
}

TEST_CASE("labels that do not certify are not offered") {
  PolarPartition p(50, 3, 4);  // sectors of 120 deg: Ctheta+ and Ctheta- fail
  const Certification c = paper_certification(p);
  const Abstraction a = build_abstraction(p, c, std::vector<std::uint8_t>(p.num_regions(), 0));
  check_plant_structure(p, c, a, 0);
  for (const des::Transition& t : a.plant.transitions()) {
    const std::string& name = a.plant.alphabet()[t.event].name;
    CHECK(name != "Ctheta+");
    CHECK(name != "Ctheta-");
  }
}

TEST_CASE("state names are optional and change nothing else") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  const std::vector<std::uint8_t> forbidden = forbidden_regions(p, kPaperLeader, kSafetyRadius);
  AbstractionOptions anonymous;
  anonymous.state_names = false;
  const Abstraction named = build_abstraction(p, c, forbidden);
  const Abstraction plain = build_abstraction(p, c, forbidden, anonymous);
  CHECK(named.plant.has_state_names());
  CHECK_FALSE(plain.plant.has_state_names());
  CHECK(plain.plant.offsets() == named.plant.offsets());
  CHECK(plain.plant.transitions() == named.plant.transitions());
  CHECK(plain.plant.marked() == named.plant.marked());
}

TEST_CASE("the specification: away, target, formed") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  const Abstraction a = build_abstraction(p, c, forbidden_regions(p, kPaperLeader, kSafetyRadius));
  const des::Automaton& spec = a.spec;
  REQUIRE(spec.num_states() == 3);
  REQUIRE(spec.is_deterministic());
  CHECK(spec.state_names() == std::vector<std::string>{"away", "target", "formed"});
  CHECK(spec.marked() == std::vector<std::uint8_t>{0, 0, 1});
  const des::Alphabet& events = spec.alphabet();
  auto id = [&](const std::string& name) { return events.find(name); };
  CHECK(spec.successor(0, id("d_1_3")) == 1);
  CHECK(spec.successor(1, id("d_2_3")) == 0);
  CHECK(spec.successor(0, id("d_3_13")) == des::kNoState);  // forbidden
  CHECK(spec.successor(1, id(kOutsideEvent)) == des::kNoState);
  CHECK(spec.successor(0, id("C0")) == 0);
  CHECK(spec.successor(1, id("C0")) == 2);
  CHECK(spec.successor(1, id("Cr+")) == 1);
  CHECK(spec.successor(0, id(kObstacleEvent)) == 0);
  CHECK(spec.transitions_from(2).empty());
  for (const des::Event& e : events)
    CHECK(a.plant.alphabet()[a.plant.alphabet().find(e.name)].control == e.control);
}

TEST_CASE("build_abstraction rejects impossible formations and bad target rings") {
  PolarPartition p(10, 3, 5);
  Certification c(p.num_regions());
  c.assume_certified(p);
  const std::vector<std::uint8_t> covered = forbidden_regions(p, {0, 0}, 0.1);
  CHECK_THROWS_WITH(build_abstraction(p, c, covered),
                    Catch::Contains("covers the whole target ring: formation impossible"));
  AbstractionOptions outer;
  outer.target_ring = 1;
  CHECK(build_abstraction(p, c, covered, outer).plant.num_marked() == 4);
  for (int ring : {-1, 2}) {
    AbstractionOptions bad;
    bad.target_ring = ring;
    CHECK_THROWS_AS(build_abstraction(p, c, covered, bad), des::ModelError);
  }
  CHECK_THROWS_AS(build_abstraction(p, c, std::vector<std::uint8_t>(3, 0)), des::ModelError);
}

TEST_CASE("supcon of plant and spec is controllable, nonblocking and avoids the leader") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  for (const Vec2& leader : {kPaperLeader, kLeaderOnPath}) {
    const Abstraction a = build_abstraction(p, c, forbidden_regions(p, leader, kSafetyRadius));
    const des::Automaton supervisor = des::supcon(a.plant, a.spec);
    REQUIRE(supervisor.num_states() > 0);
    CHECK(des::is_controllable({&a.plant}, supervisor).holds);
    CHECK(des::is_nonblocking(supervisor).holds);
    CHECK(avoids(supervisor, p, a.forbidden));
    // Detections cannot be disabled, so every allowed start survives.
    CHECK(supervisor.transitions_from(supervisor.initial_state()).size() ==
          a.plant.transitions_from(a.layout.initial).size());
  }
}

TEST_CASE("the Fig. 3 supervisor is controllable, nonblocking and avoids the leader") {
  PolarPartition p(50, 10, 20);
  const Certification c = paper_certification(p);
  for (const Vec2& leader : {kPaperLeader, kLeaderOnPath}) {
    const Abstraction a = build_abstraction(p, c, forbidden_regions(p, leader, kSafetyRadius));
    const des::Automaton fig3 = fig3_supervisor(a);
    REQUIRE(fig3.num_states() > 0);
    CHECK(des::is_controllable({&a.plant}, fig3).holds);
    CHECK(des::is_nonblocking(fig3).holds);
    CHECK(avoids(fig3, p, a.forbidden));
    // Each decision state keeps its rule's label alone: C0 in ring 1, Cr- elsewhere,
    // Ctheta+ after Ob.
    bool turned = false;
    for (des::StateId s = 0; s < fig3.num_states(); ++s) {
      const std::string& name = fig3.state_names()[s];
      const char kind = name[0];
      if (kind != 'D' && kind != 'A') continue;
      auto row = fig3.transitions_from(s);
      REQUIRE(row.size() == 1);
      const std::string& event = fig3.alphabet()[row.begin()->event].name;
      if (kind == 'A') {
        CHECK(event == "Ctheta+");
        turned = true;
      } else if (event != kObstacleEvent) {
        CHECK(event == (name.rfind("D_1_", 0) == 0 ? "C0" : "Cr-"));
      }
    }
    CHECK(turned);  // both leaders put obstacle regions on inward paths
  }
}
