#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "abstraction/control/detector.h"
#include "abstraction/model/event_naming.h"
#include "abstraction/model/leader_geometry.h"

using namespace abstraction;

namespace {

Vec2 polar(double r, double theta) { return {r * std::cos(theta), r * std::sin(theta)}; }

// The names of the events, which the detector raises as the plant's ids.
std::vector<std::string> names(const Detector& detector, const DetectionEvents& events) {
  std::vector<std::string> out;
  for (const des::EventId e : events) out.push_back(detector.event_ids().name(detector.partition(), e));
  return out;
}

}  // namespace

TEST_CASE("entering a region raises its 1-based detection event") {
  const PolarPartition partition(50, 10, 20);
  const Detector detector(partition, std::vector<std::uint8_t>(partition.num_regions(), 0));
  CHECK(names(detector, detector.events(partition.id({0, 0}))) == std::vector<std::string>{"d_1_1"});
  CHECK(names(detector, detector.events(partition.id({3, 7}))) == std::vector<std::string>{"d_4_8"});
  CHECK(names(detector, detector.events(partition.id({8, 18}))) == std::vector<std::string>{"d_9_19"});
  CHECK(names(detector, detector.events(std::nullopt)) == std::vector<std::string>{"d_out"});
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    const DetectionEvents events = detector.events(id);
    REQUIRE(events.size() == 1);
    CHECK(names(detector, events) == std::vector<std::string>{detection_event(partition, id)});
  }
}

TEST_CASE("the detector locates points as the partition does") {
  const PolarPartition partition(50, 10, 20);
  const Detector detector(partition, std::vector<std::uint8_t>(partition.num_regions(), 0));
  for (double r : {0.0, 1.0, 5.555555555555556, 21.1, 49.99, 50.0, 50.01})
    for (double theta = 0; theta < 6.3; theta += 0.1)
      CHECK(detector.locate(polar(r, theta)) == partition.locate(polar(r, theta)));
  CHECK_FALSE(detector.locate({40, 40}));
}

TEST_CASE("obstacle regions raise Ob after their detection") {
  // The leader on the follower's inward path (specs/uav/leader_on_path.json): R_4_8 and
  // R_4_9 lie just outside the leader's forbidden regions.
  const PolarPartition partition(50, 10, 20);
  const std::vector<std::uint8_t> obstacle =
      obstacle_regions(partition, forbidden_regions(partition, {-9.69, 6.20}, 3));
  const Detector detector(partition, obstacle);
  CHECK(names(detector, detector.events(partition.id({3, 7}))) == std::vector<std::string>{"d_4_8", "Ob"});
  CHECK(names(detector, detector.events(partition.id({3, 8}))) == std::vector<std::string>{"d_4_9", "Ob"});
  CHECK(names(detector, detector.events(partition.id({3, 9}))) == std::vector<std::string>{"d_4_10"});
  CHECK(names(detector, detector.events(partition.id({0, 7}))) == std::vector<std::string>{"d_1_8"});
  for (RegionId id = 0; id < partition.num_regions(); ++id)
    CHECK(detector.events(id).size() == (obstacle[id] ? 2u : 1u));
}

TEST_CASE("the detector needs one obstacle flag per region") {
  const PolarPartition partition(50, 10, 20);
  CHECK_THROWS_AS(Detector(partition, std::vector<std::uint8_t>(3, 0)), std::invalid_argument);
}
