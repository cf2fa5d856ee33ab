#include <catch2/catch.hpp>

#include "abstraction/model/event_naming.h"

using namespace abstraction;

TEST_CASE("detection events use the paper's 1-based indices") {
  PolarPartition p(50, 10, 20);
  CHECK(detection_event(p, p.id({0, 0})) == "d_1_1");
  CHECK(detection_event(p, p.id({2, 4})) == "d_3_5");
  CHECK(detection_event(p, p.id({8, 18})) == "d_9_19");
}

TEST_CASE("event ids: labels, detections by region, d_out, Ob, and back") {
  const PolarPartition p(50, 10, 20);
  const FormationEvents events(p.num_regions());
  REQUIRE(events.size() == 5 + 171 + 2);
  const des::Alphabet alphabet = events.alphabet(p);
  REQUIRE(alphabet.size() == events.size());
  for (des::EventId e = 0; e < alphabet.size(); ++e) {
    INFO(e);
    CHECK(alphabet[e].name == events.name(p, e));
    CHECK(alphabet[e].controllable() == events.label_of(e).has_value());
  }
  for (Label label : kLabels) {
    CHECK(events.label_of(FormationEvents::label(label)) == label);
    CHECK(events.name(p, FormationEvents::label(label)) == label_name(label));
  }
  for (RegionId id = 0; id < p.num_regions(); ++id) {
    CHECK(events.region_of(events.detection(id)) == id);
    CHECK(events.name(p, events.detection(id)) == detection_event(p, id));
  }
  CHECK(events.name(p, events.outside()) == "d_out");
  CHECK(events.name(p, events.obstacle()) == "Ob");
  CHECK_FALSE(events.region_of(events.outside()));
  CHECK_FALSE(events.label_of(events.obstacle()));
  CHECK_THROWS_AS(events.name(p, static_cast<des::EventId>(events.size())), std::out_of_range);
}
