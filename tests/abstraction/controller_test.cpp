#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "abstraction/certification/certification.h"
#include "abstraction/control/controller.h"
#include "abstraction/model/fig3_supervisor.h"
#include "abstraction/model/leader_geometry.h"
#include "abstraction/model/plant_builder.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/build_automaton.h"
#include "des/support/constants.h"
#include "des/support/error.h"
#include "des/synthesis/supcon.h"

using namespace abstraction;
using des::test::build;

namespace {

using des::kPi;
const std::set<std::string> kLabelNames{"C0", "Cr+", "Cr-", "Ctheta+", "Ctheta-"};

// The paper's partition and flight-test leader, or a leader on the follower's inward
// path (the follower starts at (-17.8, 11.4), 147.4 deg, in R_4_8).
Abstraction paper_abstraction(const Vec2& leader) {
  PolarPartition p(50, 10, 20);
  const Certification c = certify(p, ControlTables(p, 1.0), VelocityBound::disc(1.0));
  return build_abstraction(p, c, forbidden_regions(p, leader, 3.0));
}
const Vec2 kPaperLeader{-5, -15};
const Vec2 kLeaderOnPath{11.5 * std::cos(147.4 * kPi / 180), 11.5 * std::sin(147.4 * kPi / 180)};

// Passes the plant's event `name` (an id beyond its events when it has no such event).
void observe(Controller& controller, const des::Automaton& plant, const std::string& name) {
  controller.observe(plant.alphabet().find(name));
}

// Runs the closed loop from the detection `start` until no event is left: labels from
// decide(), and the one uncontrollable event each moving or obstacle state has. Checks
// that every step lowers the rank, and returns the events taken.
std::vector<std::string> run(Controller& controller, const des::Automaton& plant,
                             const std::string& start) {
  controller.reset();
  observe(controller, plant, start);
  std::vector<std::string> trace{start};
  const des::Automaton& loop = controller.closed_loop();
  while (true) {
    const std::optional<std::size_t> before = controller.rank();
    REQUIRE(before.has_value());
    if (const std::optional<Label> label = controller.decide()) {
      trace.emplace_back(label_name(*label));
    } else {
      auto row = loop.transitions_from(controller.state());
      if (row.empty()) break;
      REQUIRE(row.size() == 1);
      trace.push_back(loop.alphabet()[row.begin()->event].name);
      observe(controller, plant, trace.back());
    }
    REQUIRE(controller.rank().has_value());
    CHECK(*controller.rank() < *before);
  }
  CHECK(loop.is_marked(controller.state()));
  return trace;
}

std::vector<std::string> labels_of(const std::vector<std::string>& trace) {
  std::vector<std::string> labels;
  for (const std::string& e : trace)
    if (kLabelNames.count(e)) labels.push_back(e);
  return labels;
}

}  // namespace

TEST_CASE("ranks: the worst uncontrollable successor, the best controllable one") {
  // 0 waits for u1 (to 1, one C0 from the goal) or u2 (to 2, which moves by Cr+ to 3 and
  // then waits for u3 back to 1), so rank(0) = 1 + max(1, 3) = 4. Its Cr- leads to the
  // dead end 5, which is unranked, so waiting wins. From 2, Ctheta- leads to 6, which
  // loops on u4 and so cannot be forced anywhere.
  const des::Automaton plant =
      build("P", 7,
            {{0, "u1", 1}, {0, "u2", 2}, {0, "Cr-", 5}, {1, "C0", 4}, {2, "Cr+", 3},
             {2, "Ctheta-", 6}, {3, "u3", 1}, {6, "u4", 6}, {6, "u5", 4}},
            {4}, kLabelNames);
  Controller controller(plant, plant);
  CHECK(controller.rank() == 4u);
  CHECK_FALSE(controller.decide().has_value());  // waits for u1 or u2
  observe(controller, plant, "u2");
  CHECK(controller.rank() == 3u);
  CHECK(controller.decide() == Label::Cr_plus);
  CHECK(controller.rank() == 2u);
  CHECK_THROWS_AS(observe(controller, plant, "u1"), des::ModelError);
  CHECK_THROWS_AS(observe(controller, plant, "Cr+"), des::ModelError);
  CHECK_THROWS_AS(observe(controller, plant, "nothing"), des::ModelError);
  observe(controller, plant, "u3");
  CHECK(controller.rank() == 1u);
  CHECK(controller.decide() == Label::C0);
  CHECK(controller.rank() == 0u);
  CHECK_FALSE(controller.decide().has_value());

  std::size_t unranked = 0;
  for (std::size_t r : controller.ranks()) unranked += r == Controller::kNoRank;
  CHECK(unranked == 2);  // 5 and 6
}

TEST_CASE("a label is issued before an uncontrollable event unless waiting is shorter") {
  // 0 can wait for u1 or issue a label; 3 is the goal, 4 a dead end.
  struct Case {
    const char* what;
    std::vector<std::tuple<des::StateId, std::string, des::StateId>> edges;
    std::size_t rank;
    std::optional<Label> decision;
  };
  const std::vector<Case> cases = {
      {"C0 into the goal beats waiting two steps",
       {{0, "u1", 1}, {1, "Cr+", 2}, {2, "Cr+", 3}, {0, "C0", 3}}, 1, Label::C0},
      {"waiting into the goal beats C0 two steps",
       {{0, "u1", 3}, {0, "C0", 1}, {1, "Cr+", 3}}, 1, std::nullopt},
      {"an unranked uncontrollable successor does not stop a ranked label",
       {{0, "u1", 4}, {0, "C0", 3}}, 1, Label::C0},
      {"on a tie the label is issued", {{0, "u1", 3}, {0, "Cr-", 3}}, 1, Label::Cr_minus},
      {"waiting on every uncontrollable successor, the worst one counts",
       {{0, "u1", 3}, {0, "u2", 2}, {1, "C0", 2}, {2, "C0", 3}, {0, "Cr+", 1}}, 2, std::nullopt},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const des::Automaton plant = build("P", 5, c.edges, {3}, kLabelNames);
    Controller controller(plant, plant);
    CHECK(controller.rank() == c.rank);
    CHECK(controller.decide() == c.decision);
  }
}

TEST_CASE("ties go to C0, then Cr-, Ctheta+, Ctheta-, Cr+; a lower rank beats the order") {
  const std::vector<std::string> order{"C0", "Cr-", "Ctheta+", "Ctheta-", "Cr+"};
  for (std::size_t first = 0; first < order.size(); ++first) {
    std::vector<std::tuple<des::StateId, std::string, des::StateId>> edges;
    for (std::size_t k = first; k < order.size(); ++k) edges.emplace_back(0, order[k], 1);
    const des::Automaton plant = build("P", 2, edges, {1}, kLabelNames);
    Controller controller(plant, plant);
    CHECK(controller.decide() == parse_label(order[first]));
  }
  // C0 leads one step short of the goal, Cr+ into it.
  const des::Automaton plant =
      build("P", 3, {{0, "C0", 2}, {2, "Cr-", 1}, {0, "Cr+", 1}}, {1}, kLabelNames);
  Controller controller(plant, plant);
  CHECK(controller.decide() == Label::Cr_plus);
}

TEST_CASE("the supervisor restricts the loop, and its unknown events are refused") {
  const des::Automaton plant =
      build("P", 2, {{0, "C0", 1}, {0, "Cr+", 1}}, {1}, kLabelNames);
  const des::Automaton only_outward =
      build("S", 2, {{0, "Cr+", 1}}, {1}, kLabelNames);
  des::Automaton restricting = only_outward;
  restricting.alphabet().add(des::Event{"C0", des::Control::controllable});
  Controller controller(plant, restricting);
  CHECK(controller.decide() == Label::Cr_plus);

  des::Automaton foreign = plant;
  foreign.alphabet().add(des::Event{"d_7_7"});
  CHECK_THROWS_WITH(Controller(plant, foreign), Catch::Contains("'d_7_7'"));
}

TEST_CASE("the controller on supcon's supervisor forms from every allowed start") {
  for (const Vec2& leader : {kPaperLeader, kLeaderOnPath}) {
    const Abstraction a = paper_abstraction(leader);
    const des::Automaton supervisor = des::supcon(a.plant, a.spec);
    REQUIRE(supervisor.num_states() > 0);
    Controller controller(a.plant, supervisor);
    CHECK(controller.rank().has_value());  // from I, whatever the first detection
    // No state offers both a label and an uncontrollable event, so urgent labels rank
    // the loop as a rule without them would (docs/theory.md, "The controller").
    const des::Automaton& loop = controller.closed_loop();
    std::size_t mixed = 0;
    for (des::StateId s = 0; s < loop.num_states(); ++s) {
      bool controllable = false, uncontrollable = false;
      for (const des::Transition& t : loop.transitions_from(s))
        (loop.alphabet()[t.event].controllable() ? controllable : uncontrollable) = true;
      mixed += controllable && uncontrollable;
    }
    CHECK(mixed == 0);
    const des::Automaton& plant = a.plant;
    for (const des::Transition& t : plant.transitions_from(a.layout.initial)) {
      const std::string start = plant.alphabet()[t.event].name;
      controller.reset();
      observe(controller, plant, start);
      const std::optional<std::size_t> rank = controller.rank();
      INFO(start);
      REQUIRE(rank.has_value());
      const std::vector<std::string> trace = run(controller, plant, start);
      CHECK(trace.size() - 1 <= *rank);
      CHECK(trace.back() == "C0");
    }
  }
}

TEST_CASE("the controller's route from the paper's initial position") {
  // R_4_8 to R_1_8 takes three Cr- and their detections, then C0: rank 7.
  {
    const Abstraction a = paper_abstraction(kPaperLeader);
    Controller controller(a.plant, des::supcon(a.plant, a.spec));
    observe(controller, a.plant, "d_4_8");
    CHECK(controller.rank() == 7u);
    CHECK(run(controller, a.plant, "d_4_8") == std::vector<std::string>{"d_4_8", "Cr-", "d_3_8", "Cr-",
                                                                "d_2_8", "Cr-", "d_1_8", "C0"});
  }
  // With the leader in R_2_8..R_3_9, R_4_7..R_4_9 raise Ob; turning either way costs the
  // same, and the tie goes to Ctheta+, the paper's anticlockwise turn.
  {
    const Abstraction a = paper_abstraction(kLeaderOnPath);
    Controller controller(a.plant, des::supcon(a.plant, a.spec));
    const std::vector<std::string> trace = run(controller, a.plant, "d_4_8");
    CHECK(trace == std::vector<std::string>{"d_4_8", "Ob", "Ctheta+", "d_4_9", "Ob", "Ctheta+",
                                            "d_4_10", "Cr-", "d_3_10", "Cr-", "d_2_10", "Cr-",
                                            "d_1_10", "C0"});
  }
}

TEST_CASE("the controller on the Fig. 3 supervisor follows its rules") {
  const Abstraction a = paper_abstraction(kLeaderOnPath);
  Controller controller(a.plant, fig3_supervisor(a));
  for (const des::Transition& t : a.plant.transitions_from(a.layout.initial)) {
    const std::string start = a.plant.alphabet()[t.event].name;
    INFO(start);
    for (const std::string& label : labels_of(run(controller, a.plant, start)))
      CHECK((label == "C0" || label == "Cr-" || label == "Ctheta+"));
  }
}

TEST_CASE("an empty supervisor leaves the controller without a state") {
  const des::Automaton plant = build("P", 2, {{0, "u", 1}}, {1}, kLabelNames);
  const des::Automaton empty("S", plant.alphabet(), 0, {0}, {}, {}, {});
  Controller controller(plant, empty);
  CHECK(controller.state() == des::kNoState);
  CHECK_FALSE(controller.rank().has_value());
  CHECK_FALSE(controller.decide().has_value());
  CHECK_THROWS_AS(observe(controller, plant, "u"), des::ModelError);
}
