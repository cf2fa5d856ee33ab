// Team scenarios: each follower's scenario in its own frame (overrides applied, shared
// keys shared), every team-level refusal at its pointer, the refusals between the two
// readers, and the pairwise check of target rings against its definition evaluated
// pair by pair on random teams.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "abstraction/model/leader_geometry.h"
#include "abstraction/model/scenario.h"
#include "abstraction/partition/sector_distance.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/support/constants.h"
#include "des/support/error.h"

using namespace abstraction;
using json = nlohmann::json;

namespace {

using des::kPi;

// "left" holds ring 1 of the file's partition; "right" overrides the partition, its
// speed and its target ring. Leader at (6, -6) and (6, 6) in their frames, clear of
// both target rings; starts 28.6 m apart.
json two() {
  return json::parse(R"({"name": "pair", "Rm": 20, "nr": 5, "ntheta": 13, "vertex_speed": 1.2,
    "safety_radius_m": 2, "duration_s": 30, "sample_rate_hz": 50,
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [1, 0]},
    "separation_m": 3,
    "followers": [
      {"name": "left", "offset": [-6, 6], "start": [-10, 14]},
      {"name": "right", "offset": [-6, -6], "start": [-4, -14], "nr": 9, "target_ring": 2,
       "vertex_speed": 1.0}]})");
}

json three() {
  json root = two();
  root["followers"].push_back(
      json::parse(R"({"name": "back_1", "offset": [-12, 0], "start": [-16, 0], "Rm": 30,
                      "ntheta": 7})"));
  root["position_noise_m"] = 0.2;
  root["detector_hysteresis_m"] = 0.1;
  root["vertex_tables"] = json::parse(R"([{"region": [1, 1], "label": "C0",
      "values": [[0.1, 0], [0, 0.1], [-0.1, 0], [0, -0.1]]}])");
  return root;
}

// Two followers at one offset holding ring 2 ([5, 10] m) of 12 sectors, leader 20 m
// away: the farthest two regions are opposite ones, 10 sin(75 deg) apart.
json same_offset(double separation) {
  json root = json::parse(R"({"Rm": 20, "nr": 5, "ntheta": 13, "vertex_speed": 1,
    "safety_radius_m": 2, "duration_s": 10, "target_ring": 2,
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [0, 0]},
    "followers": [{"name": "a", "offset": [0, -20], "start": [-15, -20]},
                  {"name": "b", "offset": [0, -20], "start": [15, -20]}]})");
  root["separation_m"] = separation;
  return root;
}

const double kFarthestOpposite = 10 * std::sin(75 * kPi / 180);

// Expects read_team_scenario to throw InputError at `place` with `reason` in its reason.
void require_error(const json& root, const std::string& place, const std::string& reason) {
  try {
    read_team_scenario(root, "t.json");
    FAIL("no InputError for " << root.dump());
  } catch (const des::InputError& error) {
    CHECK(error.file() == "t.json");
    CHECK(error.place() == place);
    CHECK_THAT(error.reason(), Catch::Contains(reason));
  }
}

}  // namespace

TEST_CASE("a team of two: each follower's scenario in its own frame") {
  const TeamScenario team = read_team_scenario(two(), "t.json");
  CHECK(team.name == "pair");
  CHECK(team.separation == 3);
  REQUIRE(team.followers.size() == 2);
  const TeamMember& left = team.followers[0];
  const TeamMember& right = team.followers[1];
  CHECK(left.name == "left");
  CHECK(left.offset == Vec2(-6, 6));
  CHECK(left.start == Vec2(-10, 14));
  CHECK(left.scenario.name == "left");
  CHECK(left.scenario.leader == Vec2(6, -6));
  CHECK(left.scenario.follower_start == Vec2(-4, 8));
  CHECK(left.scenario.partition.nr() == 5);
  CHECK(left.scenario.target_ring == 0);
  CHECK(left.scenario.vertex_speed == 1.2);
  CHECK(left.scenario.bound.radius() == 1.2);

  CHECK(right.scenario.leader == Vec2(6, 6));
  CHECK(right.scenario.follower_start == Vec2(2, -8));
  CHECK(right.scenario.partition.horizon() == 20);
  CHECK(right.scenario.partition.nr() == 9);
  CHECK(right.scenario.partition.ntheta() == 13);
  CHECK(right.scenario.target_ring == 1);
  CHECK(right.scenario.vertex_speed == 1.0);
  CHECK(right.scenario.bound.is_disc());
  CHECK(right.scenario.bound.radius() == 1.0);
  const RegionId id = right.scenario.partition.id({3, 4});
  CHECK(right.scenario.tables.table(id, Label::Cr_minus) ==
        paper_vertex_table(right.scenario.partition, id, Label::Cr_minus, 1.0));

  for (const TeamMember& m : team.followers) {
    CHECK(m.scenario.safety_radius == 2);
    CHECK(m.scenario.duration == 30);
    CHECK(m.scenario.sample_rate == 50);
    CHECK(m.scenario.transition_time == 0.5);
    CHECK(m.scenario.leader_path.position(2).isApprox(Vec2(2, 0)));
    CHECK_FALSE(m.scenario.real_air.declared);
  }
  CHECK(conflict_distance(team, 0, 1) == 3);
}

TEST_CASE("a team of three shares the real air and the vertex tables") {
  const TeamScenario team = read_team_scenario(three(), "t.json");
  REQUIRE(team.followers.size() == 3);
  const Scenario& back = team.followers[2].scenario;
  CHECK(team.followers[2].name == "back_1");
  CHECK(back.leader == Vec2(12, 0));
  CHECK(back.follower_start == Vec2(-4, 0));
  CHECK(back.partition.horizon() == 30);
  CHECK(back.partition.nr() == 5);
  CHECK(back.partition.ntheta() == 7);
  CHECK(back.vertex_speed == 1.2);
  for (const TeamMember& m : team.followers) {
    CHECK(m.scenario.real_air.declared);
    CHECK(m.scenario.real_air.position_noise == 0.2);
    CHECK(m.scenario.real_air.hysteresis == 0.1);
    const PolarPartition& p = m.scenario.partition;
    CHECK(m.scenario.tables.table(p.id({0, 0}), Label::C0)[1] == Vec2(0, 0.1));
    CHECK(m.scenario.tables.table(p.id({0, 1}), Label::C0) ==
          paper_vertex_table(p, p.id({0, 1}), Label::C0, m.scenario.vertex_speed));
  }
  SECTION("conflict distances add both detector bands to the separation") {
    CHECK(conflict_distance(team, 0, 2) == Approx(3 + 2 * 0.3));
    CHECK(conflict_distance(team, 1, 2) == conflict_distance(team, 2, 1));
    CHECK_THROWS_AS(conflict_distance(team, 0, 3), std::out_of_range);
  }
}

TEST_CASE("team files are read from disk") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("des_team_test_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << two().dump();
  CHECK(read_team_scenario_file(path.string()).followers.size() == 2);
  std::ofstream(path) << "{\"followers\": [}";
  try {
    read_team_scenario_file(path.string());
    FAIL("no InputError");
  } catch (const des::InputError& error) {
    CHECK(error.file() == path.string());
    CHECK_THAT(error.place(), Catch::StartsWith("line 1, column"));
  }
  std::filesystem::remove(path);
}

TEST_CASE("a team document is told apart from a single follower's") {
  CHECK(is_team_scenario(two()));
  CHECK_FALSE(is_team_scenario(json::parse(R"({"Rm": 50})")));
  CHECK_FALSE(is_team_scenario(json::parse(R"([{"followers": []}])")));
  try {
    read_scenario(two(), "t.json");
    FAIL("read_scenario read a team");
  } catch (const des::InputError& error) {
    CHECK(error.place() == "/followers");
    CHECK(error.reason() == "a team of followers: this command flies one follower");
  }
  json single = json::parse(R"({"Rm": 50, "nr": 10, "ntheta": 20, "vertex_speed": 1.5,
    "safety_radius_m": 3, "duration_s": 60, "follower_start": [-17.8, 11.4], "leader": [-5, -15],
    "leader_path": {"type": "line", "start": [0, 0], "velocity": [1.0, 0.5]}})");
  CHECK_NOTHROW(read_scenario(single, "s.json"));
  single["separation_m"] = 2;
  try {
    read_scenario(single, "s.json");
    FAIL("read_scenario took a separation");
  } catch (const des::InputError& error) {
    CHECK(error.place() == "/separation_m");
    CHECK_THAT(error.reason(), Catch::Contains("only with \"followers\""));
  }
  single.erase("separation_m");
  single["followers"] = json::array();
  require_error(single, "/follower_start", "not allowed with \"followers\"");
}

TEST_CASE("team validation names the place and the reason") {
  json root = two();
  json& left = root["followers"][0];
  json& right = root["followers"][1];
  SECTION("positions in the follower's frame are not team keys") {
    root["leader"] = {5, 5};
    require_error(root, "/leader",
                  "not allowed with \"followers\": positions are in the leader's frame");
  }
  SECTION("a follower start at the top level") {
    root["follower_start"] = {5, 5};
    require_error(root, "/follower_start", "positions are in the leader's frame");
  }
  SECTION("no separation") {
    root.erase("separation_m");
    require_error(root, "", "missing required key \"separation_m\"");
  }
  SECTION("a negative separation") {
    root["separation_m"] = -1;
    require_error(root, "/separation_m", "expected a number >= 0");
  }
  SECTION("no followers") {
    root["followers"] = json::array();
    require_error(root, "/followers", "at least one follower");
  }
  SECTION("followers that are not an array") {
    root["followers"] = json::object();
    require_error(root, "/followers", "expected an array of followers");
  }
  SECTION("an unknown key of a follower") {
    left["offst"] = {1, 1};
    require_error(root, "/followers/0/offst", "unknown key");
  }
  SECTION("a follower without a start") {
    right.erase("start");
    require_error(root, "/followers/1", "missing required key \"start\"");
  }
  SECTION("a duplicate name") {
    right["name"] = "left";
    require_error(root, "/followers/1/name",
                  "a second follower named \"left\"; the first is /followers/0");
  }
  SECTION("a name with a space") {
    left["name"] = "le ft";
    require_error(root, "/followers/0/name", "\"le ft\" is not letters, digits and underscores");
  }
  SECTION("an empty name") {
    left["name"] = "";
    require_error(root, "/followers/0/name", "[A-Za-z0-9_]+");
  }
  SECTION("a start beyond the follower's horizon") {
    left["start"] = {-6, 30};
    require_error(root, "/followers/0/start",
                  "follower \"left\" starts 24 m from its desired position, beyond the horizon "
                  "Rm = 20 m");
  }
  SECTION("a start beyond an overridden horizon") {
    right["Rm"] = 5;
    require_error(root, "/followers/1/start", "beyond the horizon Rm = 5 m");
  }
  SECTION("a start inside the leader's safety disc") {
    left["start"] = {0.9, 1.2};
    require_error(root, "/followers/0/start",
                  "follower \"left\" starts 1.5 m from the leader, inside its safety disc of "
                  "radius 2 m");
  }
  SECTION("two starts closer than the separation") {
    right["start"] = {-10, 12};
    require_error(root, "/followers/1/start",
                  "follower \"right\" starts 2 m from follower \"left\", closer than the "
                  "separation 3 m");
  }
  SECTION("an offset that puts the leader's disc over the whole target ring") {
    left["offset"] = {1, 1};
    require_error(root, "/followers/0/offset",
                  "touches every region of target ring 1 of follower \"left\": the formation "
                  "is impossible");
  }
  SECTION("an override out of range") {
    right["nr"] = 1;
    require_error(root, "/followers/1/nr", "nr must be at least 2");
  }
  SECTION("an overridden target ring beyond the follower's partition") {
    right["target_ring"] = 9;
    require_error(root, "/followers/1/target_ring",
                  "ring 9 does not exist; the partition of follower \"right\" has 8 rings");
  }
  SECTION("the file's target ring beyond one follower's partition") {
    root["target_ring"] = 5;
    require_error(root, "/target_ring",
                  "ring 5 does not exist; the partition of follower \"left\" has 4 rings");
  }
  SECTION("an overridden partition too large to tabulate") {
    right["ntheta"] = 2000000;
    require_error(root, "/followers/1/ntheta", "at most 10000000");
  }
  SECTION("a vertex table beyond one follower's partition") {
    root["vertex_tables"] = json::parse(
        R"([{"region": [6, 1], "label": "C0", "values": [[0, 0], [0, 0], [0, 0], [0, 0]]}])");
    require_error(root, "/vertex_tables/0/region/0",
                  "ring 6 does not exist; the partition of follower \"left\" has 4 rings");
  }
  SECTION("a vertex value outside one follower's default bound") {
    root["vertex_tables"] = json::parse(
        R"([{"region": [1, 1], "label": "C0", "values": [[0, 0], [1.1, 0], [0, 0], [0, 0]]}])");
    require_error(root, "/vertex_tables/0/values/1",
                  "lies outside the velocity bound U of follower \"right\"");
  }
}

TEST_CASE("target rings that cannot be held together") {
  SECTION("one offset for two, the separation beyond the ring's diameter") {
    require_error(same_offset(21), "/followers/1/offset",
                  "followers \"a\" and \"b\" cannot hold their target rings together: every "
                  "pair of their target-ring regions clear of the leader's safety disc comes "
                  "closer than the separation 21 m");
  }
  SECTION("one offset for two, just beyond the farthest pair of regions") {
    require_error(same_offset(kFarthestOpposite + 1e-6), "/followers/1/offset",
                  "cannot hold their target rings together");
  }
  SECTION("one offset for two, just within the farthest pair of regions") {
    CHECK_NOTHROW(read_team_scenario(same_offset(kFarthestOpposite - 1e-6), "t.json"));
  }
  SECTION("the detector bands count against the separation") {
    json root = same_offset(kFarthestOpposite - 0.1);
    CHECK_NOTHROW(read_team_scenario(root, "t.json"));
    root["position_noise_m"] = 0.03;
    root["detector_hysteresis_m"] = 0.03;
    require_error(root, "/followers/1/offset", "plus the detector bands 0.06 m and 0.06 m");
  }
  SECTION("the regions under the leader's disc do not count") {
    // Leader 6 m from the centre of ring 2 ([5, 10] m): the disc of 6 m takes the
    // regions facing it, so only those facing away remain, all on one side.
    json root = same_offset(2);
    root["safety_radius_m"] = 6;
    for (json& f : root["followers"]) f["offset"] = {0, -6};
    root["followers"][0]["start"] = {-10, -12};
    root["followers"][1]["start"] = {10, -12};
    CHECK_NOTHROW(read_team_scenario(root, "t.json"));
    root["separation_m"] = 10;
    require_error(root, "/followers/1/offset", "cannot hold their target rings together");
  }
  SECTION("the third follower against the first") {
    json root = same_offset(9.7);
    root["followers"][1]["offset"] = {30, -20};
    root["followers"][1]["start"] = {30, -10};
    root["followers"].push_back({{"name", "c"}, {"offset", {0, -20}}, {"start", {0, -30}}});
    require_error(root, "/followers/2/offset", "followers \"a\" and \"c\"");
  }
}

TEST_CASE("the pairwise check agrees with every pair of regions evaluated") {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> unit(0, 1);
  int possible = 0, impossible = 0;
  for (int round = 0; round < 300; ++round) {
    const int nr = 2 + static_cast<int>(unit(random) * 4);
    const int ntheta = 3 + static_cast<int>(unit(random) * 40);
    const int target = 1 + static_cast<int>(unit(random) * (nr - 1));
    const double safety = 3 * unit(random);
    const double separation = 14 * unit(random);
    const double band = unit(random) < 0.5 ? 0 : 0.5 * unit(random);
    const Vec2 offsets[2] = {Vec2(16 * unit(random) - 8, 16 * unit(random) - 8),
                             Vec2(16 * unit(random) - 8, 16 * unit(random) - 8)};
    json root = {{"Rm", 10},  {"nr", nr},       {"ntheta", ntheta},  {"vertex_speed", 1},
                 {"safety_radius_m", safety},   {"duration_s", 1},   {"target_ring", target},
                 {"separation_m", separation},  {"position_noise_m", band},
                 {"leader_path", {{"type", "line"}, {"start", {0, 0}}, {"velocity", {0, 0}}}}};
    // Starts 9 m from the offsets on opposite sides, as far apart as the offsets allow.
    root["followers"] = {{{"name", "a"},
                          {"offset", {offsets[0].x(), offsets[0].y()}},
                          {"start", {offsets[0].x() - 9, offsets[0].y()}}},
                         {{"name", "b"},
                          {"offset", {offsets[1].x(), offsets[1].y()}},
                          {"start", {offsets[1].x() + 9, offsets[1].y()}}}};
    const PolarPartition p(10, nr, ntheta);
    std::vector<AnnularSector> holding[2];
    for (int k = 0; k < 2; ++k)
      for (int sector = 0; sector < p.num_sectors(); ++sector) {
        const RegionId id = p.id({target - 1, sector});
        if (region_distance(p, id, -offsets[k]) > safety)
          holding[k].push_back(region_sector(p, id, offsets[k]));
      }
    bool apart = false;
    for (const AnnularSector& a : holding[0])
      for (const AnnularSector& b : holding[1])
        apart = apart || sector_distance(a, b) >= (separation + 2 * band) * (1 + 1e-9);
    INFO(root.dump());
    try {
      const TeamScenario team = read_team_scenario(root, "t.json");
      CHECK(apart);
      ++possible;
    } catch (const des::InputError& error) {
      const bool pairwise = error.place() == "/followers/1/offset" &&
                            error.reason().find("cannot hold") != std::string::npos;
      // Teams refused for another reason say nothing about the check.
      if (!pairwise) continue;
      CHECK_FALSE(apart);
      ++impossible;
    }
  }
  CHECK(possible > 50);
  CHECK(impossible > 50);
}

TEST_CASE("the pairwise check is quick on target rings of many sectors") {
  // 10^5 sectors in each ring: 10^10 pairs, settled in runs.
  SECTION("one offset, ring [10, 20] m") {
    json root = same_offset(19.9);
    root["nr"] = 3;
    root["ntheta"] = 100001;
    CHECK_NOTHROW(read_team_scenario(root, "t.json"));
    root["separation_m"] = 20.1;
    require_error(root, "/followers/1/offset", "cannot hold their target rings together");
  }
  SECTION("two offsets, ring [0, 20] m") {
    json root = same_offset(19);
    root["nr"] = 2;
    root["ntheta"] = 100001;
    root["target_ring"] = 1;
    root["followers"][0]["offset"] = {-10, -20};
    root["followers"][1]["offset"] = {10, -20};
    root["followers"][0]["start"] = {-25, -20};
    root["followers"][1]["start"] = {25, -20};
    // Sectors pointing away from each other are 20 m apart at their apexes, and no
    // pair is farther apart; at exactly 20 m the tie counts as too close. (Just below
    // 20 m the search's bound is loose and it nears the product of the rings' sizes.)
    CHECK_NOTHROW(read_team_scenario(root, "t.json"));
    for (const double separation : {20.0, 20.001}) {
      root["separation_m"] = separation;
      require_error(root, "/followers/1/offset", "cannot hold their target rings together");
    }
  }
}
