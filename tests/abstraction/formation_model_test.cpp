#include <catch2/catch.hpp>

#include <string>

#include "abstraction/model/formation_model.h"
#include "abstraction/model/leader_geometry.h"
#include "abstraction/simulation/run_summary.h"
#include "des/support/error.h"

using namespace abstraction;

namespace {

Scenario load(const std::string& name) {
  return read_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/" + name + ".json");
}

void require_same_layout(const PlantLayout& a, const PlantLayout& b) {
  CHECK(a.initial == b.initial);
  CHECK(a.outside == b.outside);
  CHECK(a.decision == b.decision);
  CHECK(a.after_ob == b.after_ob);
  CHECK(a.hold == b.hold);
  CHECK(a.moving == b.moving);
}

}  // namespace

TEST_CASE("the model locates the leader's regions once, as the geometry defines them") {
  for (const char* name : {"paper_flight_test", "leader_on_path"}) {
    const FormationModel model(load(name));
    const Scenario& s = model.scenario();
    const std::vector<std::uint8_t> forbidden =
        forbidden_regions(s.partition, s.leader, s.safety_radius);
    CHECK(model.abstraction().forbidden == forbidden);
    CHECK(model.abstraction().obstacle == obstacle_regions(s.partition, forbidden));
    for (RegionId id = 0; id < s.partition.num_regions(); ++id) {
      CHECK(model.forbidden(id) == (forbidden[id] != 0));
      CHECK(model.in_target(id) == (s.partition.index(id).ring == s.target_ring));
    }
    // The plant's event ids are the model's.
    const des::Alphabet& alphabet = model.plant().alphabet();
    REQUIRE(alphabet.size() == model.events().size());
    for (des::EventId e = 0; e < alphabet.size(); ++e) CHECK(alphabet[e].name == model.event_name(e));
    CHECK(model.certified());
  }
}

TEST_CASE("a given plant is read, not rebuilt, and its layout is the builder's") {
  for (const char* name : {"paper_flight_test", "leader_on_path"}) {
    INFO(name);
    const FormationModel built(load(name));
    const FormationModel given(load(name), built.plant(), "plant.json");
    CHECK_FALSE(given.certified());
    CHECK_THROWS_AS(given.certification(), std::logic_error);
    require_same_layout(given.abstraction().layout, built.abstraction().layout);
    CHECK(given.abstraction().forbidden == built.abstraction().forbidden);
    CHECK(given.abstraction().obstacle == built.abstraction().obstacle);
    CHECK(given.abstraction().spec.transitions() == built.abstraction().spec.transitions());
    CHECK(given.plant().transitions() == built.plant().transitions());
  }
}

TEST_CASE("a plant that is not the scenario's abstraction is refused, naming the file") {
  const FormationModel flight(load("paper_flight_test"));
  SECTION("the plant of another leader") {
    // The leader on the path forbids regions that the flight test's plant enters.
    CHECK_THROWS_WITH(FormationModel(load("leader_on_path"), flight.plant(), "p.json"),
                      Catch::Contains("p.json") && Catch::Contains("not the scenario's abstraction"));
  }
  SECTION("the plant of another partition") {
    Scenario coarse = load("paper_flight_test");
    coarse.partition = PolarPartition(50, 10, 10);
    coarse.tables = ControlTables(coarse.partition, coarse.vertex_speed);
    CHECK_THROWS_WITH(FormationModel(coarse, flight.plant(), "p.json"), Catch::Contains("/events"));
  }
  SECTION("an event renamed") {
    des::Automaton renamed = flight.plant();
    const des::EventId e = flight.events().detection(7);
    std::vector<des::Event> events(renamed.alphabet().begin(), renamed.alphabet().end());
    events[e].name = "d_x";
    const des::Automaton other(renamed.name(), des::Alphabet(events), renamed.num_states(),
                               renamed.offsets(), renamed.transitions(), renamed.initial_states(),
                               renamed.marked());
    CHECK_THROWS_WITH(FormationModel(load("paper_flight_test"), other, "p.json"),
                      Catch::Contains("/events/" + std::to_string(e)));
  }
  SECTION("a hold state unmarked") {
    const des::StateId hold = flight.abstraction().layout.hold[0];
    std::vector<std::uint8_t> marked = flight.plant().marked();
    marked[hold] = 0;
    const des::Automaton other(flight.plant().name(), flight.plant().alphabet(),
                               flight.plant().num_states(), flight.plant().offsets(),
                               flight.plant().transitions(), flight.plant().initial_states(),
                               marked);
    CHECK_THROWS_WITH(FormationModel(load("paper_flight_test"), other, "p.json"),
                      Catch::Contains("marked"));
  }
}

TEST_CASE("the run forms at the first C0 in the target ring, and keeps it while it stays") {
  const FormationModel model(load("paper_flight_test"));
  const PolarPartition& p = model.partition();
  const RegionId outer = p.id({3, 7}), target = p.id({0, 7});
  SimulationResult run;
  run.switches = {{0, outer, Label::Cr_minus}, {2, target, Label::Cr_minus},
                  {4.5, target, Label::C0}};
  for (int k = 0; k <= 10; ++k) {
    Sample s;
    s.t = k;
    s.region = k < 2 ? outer : target;
    run.samples.push_back(s);
  }
  FormationReach reach = formation_reach(model, run);
  CHECK(reach.time == 4.5);  // not the first sample in the ring (t = 2)
  CHECK(reach.kept());
  run.samples[8].region = outer;
  reach = formation_reach(model, run);
  CHECK(reach.left_at == 8.0);
  CHECK_FALSE(reach.kept());
  run.switches.pop_back();
  CHECK_FALSE(formation_reach(model, run).time);
}
