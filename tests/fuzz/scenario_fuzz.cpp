// Fuzz harness for parse_json + read_scenario, and read_team_scenario for a document
// with "followers": an input reads or fails with InputError; what reads must be sane
// (partition, tables, ranges; for a team, each follower's frame, names, starts) and read
// the same from its JSON re-serialised (there is no scenario writer). O(input size +
// regions) per input, plus the pairwise search of a team's target rings.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "abstraction/model/scenario.h"
#include "des/support/error.h"
#include "des/support/json_input.h"
#include "round_trip.h"

namespace {

using abstraction::Scenario;
using abstraction::TeamMember;
using abstraction::TeamScenario;
using json = nlohmann::json;
using des::fuzz::fail;

// Partitions with more regions only cost time and memory (tables are built per region);
// the reader's own bound on regions still gets fuzzed, as it lies far above this.
constexpr std::int64_t kMaxFuzzedRegions = 4096;

// The count of `object`'s partition, its keys falling back on those of `file`.
bool too_many_regions(const json& object, const json& file) {
  const auto key = [&](const char* name) -> const json* {
    for (const json* in : {&object, &file}) {
      const auto found = in->find(name);
      if (found != in->end()) return &*found;
    }
    return nullptr;
  };
  const json *nr = key("nr"), *ntheta = key("ntheta");
  if (!nr || !ntheta || !nr->is_number_integer() || !ntheta->is_number_integer()) return false;
  const double regions = (nr->get<double>() - 1) * (ntheta->get<double>() - 1);
  return regions > kMaxFuzzedRegions && regions <= 1e7;
}

bool too_many_regions(const json& root) {
  if (!root.is_object()) return false;
  if (too_many_regions(root, root)) return true;
  const auto followers = root.find("followers");
  if (followers == root.end() || !followers->is_array()) return false;
  for (const json& follower : *followers)
    if (follower.is_object() && too_many_regions(follower, root)) return true;
  return false;
}

void require(bool condition, const std::string& what) {
  if (!condition) fail("scenario sanity", what);
}

void require_sane(const Scenario& s) {
  const abstraction::PolarPartition& p = s.partition;
  require(std::isfinite(p.horizon()) && p.horizon() > 0, "horizon");
  require(p.nr() >= 2 && p.ntheta() >= 3, "partition size");
  require(p.num_regions() == static_cast<std::size_t>(p.nr() - 1) * (p.ntheta() - 1),
          "number of regions");
  require(s.tables.num_regions() == p.num_regions(), "one table per region and label");
  require(s.target_ring >= 0 && s.target_ring < p.num_rings(), "target ring");
  require(s.follower_start.norm() <= p.horizon() && p.locate(s.follower_start).has_value(),
          "the follower starts inside the horizon");
  require(s.vertex_speed > 0 && std::isfinite(s.vertex_speed), "vertex speed");
  require(s.safety_radius >= 0 && std::isfinite(s.safety_radius), "safety radius");
  require(s.duration > 0 && std::isfinite(s.duration), "duration");
  require(s.transition_time >= 0 && std::isfinite(s.transition_time), "transition time");
  require(s.sample_rate > 0 && std::isfinite(s.sample_rate), "sample rate");
  require(s.follower_start.allFinite() && s.leader.allFinite(), "positions");
}

// NaN (a leader velocity along an infinitely long leg) equals NaN here.
bool same(const abstraction::Vec2& a, const abstraction::Vec2& b) {
  for (int k = 0; k < 2; ++k)
    if (!(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k])))) return false;
  return true;
}

void require_same(const Scenario& a, const Scenario& b) {
  const auto check = [](bool same, const std::string& what) {
    if (!same) fail("scenario read again", "differs in " + what);
  };
  check(a.name == b.name, "name");
  check(a.partition.horizon() == b.partition.horizon() && a.partition.nr() == b.partition.nr() &&
            a.partition.ntheta() == b.partition.ntheta(),
        "partition");
  for (abstraction::RegionId id = 0; id < a.partition.num_regions(); ++id)
    for (const abstraction::Label label : abstraction::kLabels)
      check(a.tables.table(id, label) == b.tables.table(id, label), "vertex tables");
  check(a.bound.is_disc() == b.bound.is_disc() && a.bound.radius() == b.bound.radius() &&
            a.bound.vertices() == b.bound.vertices(),
        "velocity bound");
  check(a.vertex_speed == b.vertex_speed && a.safety_radius == b.safety_radius &&
            a.duration == b.duration && a.transition_time == b.transition_time &&
            a.sample_rate == b.sample_rate,
        "scalars");
  check(a.follower_start == b.follower_start && a.leader == b.leader &&
            a.target_ring == b.target_ring,
        "positions");
  for (const double t : {-1.0, 0.0, a.duration / 2, a.duration})
    check(same(a.leader_path.position(t), b.leader_path.position(t)) &&
              same(a.leader_path.velocity(t), b.leader_path.velocity(t)),
          "leader path");
}

std::optional<Scenario> read(const json& root, const std::string& file) {
  try {
    return abstraction::read_scenario(root, file);
  } catch (const des::InputError&) {
    return std::nullopt;
  }
}

std::optional<TeamScenario> read_team(const json& root, const std::string& file) {
  try {
    return abstraction::read_team_scenario(root, file);
  } catch (const des::InputError&) {
    return std::nullopt;
  }
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  return true;
}

void require_sane(const TeamScenario& team) {
  require(!team.followers.empty(), "a team has followers");
  require(team.separation >= 0 && std::isfinite(team.separation), "separation");
  const Scenario& first = team.followers.front().scenario;
  for (std::size_t j = 0; j < team.followers.size(); ++j) {
    const TeamMember& m = team.followers[j];
    const Scenario& s = m.scenario;
    require_sane(s);
    require(valid_name(m.name) && s.name == m.name, "follower name");
    require(m.offset.allFinite() && m.start.allFinite(), "offset and start");
    require(s.leader == -m.offset && s.follower_start == m.start - m.offset,
            "the follower's frame is its desired position's");
    require(m.start.norm() >= s.safety_radius, "the start outside the leader's safety disc");
    require(s.safety_radius == first.safety_radius && s.duration == first.duration &&
                s.transition_time == first.transition_time && s.sample_rate == first.sample_rate &&
                s.real_air.band() == first.real_air.band(),
            "shared keys");
    for (std::size_t i = 0; i < j; ++i) {
      require(team.followers[i].name != m.name, "unique names");
      require((m.start - team.followers[i].start).norm() >= team.separation,
              "starts the separation apart");
      const double conflict = abstraction::conflict_distance(team, i, j);
      require(std::isfinite(conflict) && conflict >= team.separation, "conflict distance");
    }
  }
}

void require_same(const TeamScenario& a, const TeamScenario& b) {
  if (a.name != b.name || a.separation != b.separation || a.followers.size() != b.followers.size())
    fail("team read again", "differs in name, separation or followers");
  for (std::size_t k = 0; k < a.followers.size(); ++k) {
    const TeamMember &x = a.followers[k], &y = b.followers[k];
    if (x.name != y.name || x.offset != y.offset || x.start != y.start)
      fail("team read again", "differs in follower " + std::to_string(k));
    require_same(x.scenario, y.scenario);
  }
}

void check_team(const json& root) {
  // One reader per command: the single-follower reader must refuse every team.
  try {
    abstraction::read_scenario(root, "fuzz.json");
    fail("team", "read_scenario read a team");
  } catch (const des::InputError& error) {
    if (error.place() != "/followers") fail("team", "read_scenario refused it at " + error.place());
  }
  const std::optional<TeamScenario> team = read_team(root, "fuzz.json");
  if (!team) return;
  require_sane(*team);
  const std::optional<TeamScenario> again =
      read_team(des::parse_json(root.dump(), "again.json"), "again.json");
  if (!again) fail("team read again", "its re-serialised JSON is rejected");
  require_same(*team, *again);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  json root;
  try {
    root = des::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const des::InputError&) {
    return 0;
  }
  if (too_many_regions(root)) return 0;
  if (abstraction::is_team_scenario(root)) {
    check_team(root);
    return 0;
  }
  const std::optional<Scenario> scenario = read(root, "fuzz.json");
  if (!scenario) return 0;
  require_sane(*scenario);
  const std::optional<Scenario> again =
      read(des::parse_json(root.dump(), "again.json"), "again.json");
  if (!again) fail("scenario read again", "its re-serialised JSON is rejected");
  require_same(*scenario, *again);
  return 0;
}
