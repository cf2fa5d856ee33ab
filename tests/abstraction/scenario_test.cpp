#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "abstraction/model/scenario.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/support/error.h"

using namespace abstraction;
using json = nlohmann::json;

namespace {

json base() {
  return json::parse(R"({"name": "t", "Rm": 50, "nr": 10, "ntheta": 20, "vertex_speed": 1.5,
    "safety_radius_m": 3, "duration_s": 60, "follower_start": [-17.8, 11.4],
    "leader": [-5, -15],
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [1.0, 0.5]}})");
}

// Expects read_scenario to throw InputError at `place` with `reason` in its reason.
void require_error(const json& root, const std::string& place, const std::string& reason) {
  try {
    read_scenario(root, "s.json");
    FAIL("no InputError for " << root.dump());
  } catch (const des::InputError& error) {
    CHECK(error.file() == "s.json");
    CHECK(error.place() == place);
    CHECK_THAT(error.reason(), Catch::Contains(reason));
  }
}

json table(json region, const std::string& label, json values) {
  return {{"region", region}, {"label", label}, {"values", values}};
}

const json kFourValues = json::parse("[[0.1, 0], [0, 0.1], [-0.1, 0], [0, -0.1]]");

}  // namespace

TEST_CASE("the paper's flight test file reads as specified") {
  const Scenario s =
      read_scenario_file(std::string(DES_SOURCE_DIR) + "/specs/uav/paper_flight_test.json");
  CHECK(s.name == "paper_flight_test");
  CHECK(s.partition.horizon() == 50);
  CHECK(s.partition.nr() == 10);
  CHECK(s.partition.ntheta() == 20);
  CHECK(s.vertex_speed > 0);
  CHECK(s.safety_radius == 3);
  CHECK(s.duration == 60);
  CHECK(s.transition_time == 0.5);
  CHECK(s.sample_rate == 100);
  CHECK(s.follower_start == Vec2(-17.8, 11.4));
  CHECK(s.leader == Vec2(-5, -15));
  CHECK(s.target_ring == 0);
  CHECK(s.bound.is_disc());
  CHECK(s.bound.radius() == s.vertex_speed);
  CHECK(s.leader_path.position(2).isApprox(Vec2(2, 1)));
  CHECK(s.leader_path.velocity(7) == Vec2(1.0, 0.5));
  const RegionId id = s.partition.id({3, 7});
  for (Label label : kLabels)
    CHECK(s.tables.table(id, label) == paper_vertex_table(s.partition, id, label, s.vertex_speed));
}

TEST_CASE("optional keys take their defaults") {
  const Scenario s = read_scenario(base(), "s.json");
  CHECK(s.transition_time == 0.5);
  CHECK(s.sample_rate == 100);
  CHECK(s.target_ring == 0);
  CHECK(s.bound.is_disc());
  CHECK(s.bound.radius() == 1.5);
}

TEST_CASE("explicit vertex tables replace exactly their region and label") {
  json root = base();
  root["vertex_tables"] = json::array({table({2, 5}, "Ctheta+", kFourValues)});
  root["target_ring"] = 2;
  root["velocity_bound"] = {{"polygon", json::parse("[[2, 0], [0, 2], [-2, 0], [0, -2]]")}};
  const Scenario s = read_scenario(root, "s.json");
  CHECK(s.target_ring == 1);
  CHECK_FALSE(s.bound.is_disc());
  const RegionId id = s.partition.id({1, 4});
  CHECK(s.tables.table(id, Label::Ctheta_plus)[1] == Vec2(0, 0.1));
  CHECK(s.tables.table(id, Label::Ctheta_minus) ==
        paper_vertex_table(s.partition, id, Label::Ctheta_minus, 1.5));
  const RegionId other = s.partition.id({2, 4});
  CHECK(s.tables.table(other, Label::Ctheta_plus) ==
        paper_vertex_table(s.partition, other, Label::Ctheta_plus, 1.5));
}

TEST_CASE("a waypoint path is flown at its speed and hovers at its end") {
  json root = base();
  root["leader_path"] = json::parse(
      R"({"type": "waypoints", "points": [[0, 0], [3, 4], [3, 4], [3, 0]], "speed": 2})");
  const Scenario s = read_scenario(root, "s.json");
  CHECK(s.leader_path.position(0) == Vec2(0, 0));
  CHECK(s.leader_path.position(1.25).isApprox(Vec2(1.5, 2)));
  CHECK(s.leader_path.velocity(1).isApprox(Vec2(1.2, 1.6)));
  CHECK(s.leader_path.position(3.5).isApprox(Vec2(3, 2)));
  CHECK(s.leader_path.velocity(3.5).isApprox(Vec2(0, -2)));
  CHECK(s.leader_path.position(100) == Vec2(3, 0));
  CHECK(s.leader_path.velocity(100) == Vec2(0, 0));
}

TEST_CASE("scenario validation names the place and the reason") {
  json root = base();
  SECTION("unknown keys") {
    root["Rmax"] = 1;
    require_error(root, "/Rmax", "unknown key");
  }
  SECTION("unknown keys of the path") {
    root["leader_path"]["speed"] = 1;
    require_error(root, "/leader_path/speed", "unknown key");
  }
  SECTION("missing keys") {
    root.erase("leader_path");
    require_error(root, "", "missing required key \"leader_path\"");
  }
  SECTION("wrong types") {
    root["Rm"] = "50";
    require_error(root, "/Rm", "expected a number");
  }
  SECTION("a name that is not a string") {
    root["name"] = 3;
    require_error(root, "/name", "expected a string");
  }
  SECTION("a non-integer count") {
    root["nr"] = 10.5;
    require_error(root, "/nr", "expected an integer");
  }
  SECTION("a point of one coordinate") {
    root["follower_start"] = json::array({1});
    require_error(root, "/follower_start", "expected an array [x, y]");
  }
  SECTION("NaN") {
    root["Rm"] = std::numeric_limits<double>::quiet_NaN();
    require_error(root, "/Rm", "expected a finite number");
  }
  SECTION("infinity") {
    root["leader"][1] = std::numeric_limits<double>::infinity();
    require_error(root, "/leader/1", "expected a finite number");
  }
  SECTION("nr below 2") {
    root["nr"] = 1;
    require_error(root, "/nr", "nr must be at least 2");
  }
  SECTION("ntheta below 3") {
    root["ntheta"] = 2;
    require_error(root, "/ntheta", "ntheta must be at least 3");
  }
  SECTION("a partition too large to tabulate") {
    root["nr"] = 100001;
    root["ntheta"] = 100001;
    require_error(root, "/ntheta", "at most 10000000");
  }
  SECTION("Rm not positive") {
    root["Rm"] = 0;
    require_error(root, "/Rm", "must be positive");
  }
  SECTION("a negative safety radius") {
    root["safety_radius_m"] = -1;
    require_error(root, "/safety_radius_m", "must not be negative");
  }
  SECTION("a zero sample rate") {
    root["sample_rate_hz"] = 0;
    require_error(root, "/sample_rate_hz", "expected a positive number");
  }
  SECTION("the follower beyond the horizon") {
    root["follower_start"] = {40, 40};
    require_error(root, "/follower_start", "beyond the horizon Rm = 50 m");
  }
  SECTION("a target ring beyond the partition") {
    root["target_ring"] = 10;
    require_error(root, "/target_ring", "ring 10 does not exist; the partition has 9 rings");
  }
  SECTION("a target ring of 0") {
    root["target_ring"] = 0;
    require_error(root, "/target_ring", "at least 1");
  }
  SECTION("a leader whose safety disc covers the target ring") {
    root["leader"] = {0.5, 0};
    require_error(root, "/leader", "the formation is impossible");
  }
  SECTION("a vertex value outside U") {
    root["vertex_tables"] =
        json::array({table({1, 1}, "C0", json::parse("[[0, 0], [0, 0], [0, 0], [2, 0]]"))});
    require_error(root, "/vertex_tables/0/values/3", "outside the velocity bound U");
  }
  SECTION("an unknown label") {
    root["vertex_tables"] = json::array({table({1, 1}, "Cr", kFourValues)});
    require_error(root, "/vertex_tables/0/label", "unknown label \"Cr\"");
  }
  SECTION("a ring index out of range") {
    root["vertex_tables"] = json::array({table({10, 1}, "C0", kFourValues)});
    require_error(root, "/vertex_tables/0/region/0", "ring 10 does not exist");
  }
  SECTION("a sector index out of range") {
    root["vertex_tables"] = json::array({table({1, 20}, "C0", kFourValues)});
    require_error(root, "/vertex_tables/0/region/1", "sector 20 does not exist");
  }
  SECTION("a 0-based region index") {
    root["vertex_tables"] = json::array({table({0, 1}, "C0", kFourValues)});
    require_error(root, "/vertex_tables/0/region/0", "1-based");
  }
  SECTION("three vertex values") {
    root["vertex_tables"] = json::array({table({1, 1}, "C0", {{0, 0}, {0, 0}, {0, 0}})});
    require_error(root, "/vertex_tables/0/values", "expected four vertex values");
  }
  SECTION("one region and label twice") {
    root["vertex_tables"] =
        json::array({table({1, 1}, "C0", kFourValues), table({1, 1}, "C0", kFourValues)});
    require_error(root, "/vertex_tables/1", "a second table for R_1_1 and C0");
  }
  SECTION("a polygon that does not contain u = 0") {
    root["velocity_bound"] = {{"polygon", json::parse("[[1, 1], [2, 1], [1, 2]]")}};
    require_error(root, "/velocity_bound/polygon", "origin");
  }
  SECTION("a velocity bound of two shapes") {
    root["velocity_bound"] = {{"disc", 1}, {"polygon", json::array()}};
    require_error(root, "/velocity_bound", "exactly one of");
  }
  SECTION("an unknown path type") {
    root["leader_path"] = {{"type", "circle"}};
    require_error(root, "/leader_path/type", "unknown path type \"circle\"");
  }
  SECTION("a path without waypoints") {
    root["leader_path"] = {{"type", "waypoints"}, {"points", json::array()}, {"speed", 1}};
    require_error(root, "/leader_path/points", "at least one waypoint");
  }
}

TEST_CASE("scenario files report syntax errors by line and column") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("des_scenario_test_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << "{\"Rm\": 50,\n \"nr\": }\n";
  try {
    read_scenario_file(path.string());
    FAIL("no InputError");
  } catch (const des::InputError& error) {
    CHECK(error.file() == path.string());
    CHECK_THAT(error.place(), Catch::StartsWith("line 2, column"));
  }
  std::filesystem::remove(path);
  CHECK_THROWS_WITH(read_scenario_file(path.string()), Catch::Contains("cannot open file"));
}

TEST_CASE("scenario files refuse duplicate keys and numbers beyond a double") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("des_scenario_test_dup_" + std::to_string(::getpid()) + ".json");
  const std::string rest = R"("nr": 10, "ntheta": 20, "vertex_speed": 1.5,
    "safety_radius_m": 3, "duration_s": 60, "follower_start": [-17.8, 11.4], "leader": [-5, -15],
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [1.0, 0.5]})";
  const std::string huge(400, '9');
  struct Case {
    std::string text, place, reason;
  };
  for (const Case& c :
       {Case{R"({"Rm": -7, "Rm": 50, )" + rest + "}", "/Rm", "duplicate key"},
        Case{R"({"Rm": 50, )" + rest + R"(, "velocity_bound": {"disc": 1, "disc": 2}})",
             "/velocity_bound/disc", "duplicate key"},
        Case{R"({"Rm": )" + huge + ", " + rest + "}", "/Rm", "number too large"},
        Case{R"({"Rm": 50, )" + rest + R"(, "vertex_tables": [{"region": [1, -)" + huge + "]}]}",
             "/vertex_tables/0/region/1", "number too large"}}) {
    INFO(c.text);
    std::ofstream(path) << c.text;
    try {
      read_scenario_file(path.string());
      FAIL("no InputError");
    } catch (const des::InputError& error) {
      CHECK(error.file() == path.string());
      CHECK(error.place() == c.place);
      CHECK_THAT(error.reason(), Catch::Contains(c.reason));
    }
  }
  // The same file without the first "Rm" is a valid scenario.
  std::ofstream(path) << R"({"Rm": 50, )" + rest + "}";
  CHECK(read_scenario_file(path.string()).partition.horizon() == 50);
  std::filesystem::remove(path);
}
