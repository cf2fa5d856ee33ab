// Fuzz harness for parse_json + read_scenario: an input reads or fails with InputError;
// what reads must be sane (partition, tables, ranges) and read the same from its JSON
// re-serialised (there is no scenario writer). O(input size + regions) per input.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "abstraction/scenario.h"
#include "des/error.h"
#include "des/json_input.h"
#include "round_trip.h"

namespace {

using abstraction::Scenario;
using json = nlohmann::json;
using des::fuzz::fail;

// Partitions with more regions only cost time and memory (tables are built per region);
// the reader's own bound on regions still gets fuzzed, as it lies far above this.
constexpr std::int64_t kMaxFuzzedRegions = 4096;

bool too_many_regions(const json& root) {
  if (!root.is_object()) return false;
  const auto nr = root.find("nr"), ntheta = root.find("ntheta");
  if (nr == root.end() || ntheta == root.end()) return false;
  if (!nr->is_number_integer() || !ntheta->is_number_integer()) return false;
  const double regions = (nr->get<double>() - 1) * (ntheta->get<double>() - 1);
  return regions > kMaxFuzzedRegions && regions <= 1e7;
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  json root;
  try {
    root = des::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const des::InputError&) {
    return 0;
  }
  if (too_many_regions(root)) return 0;
  const std::optional<Scenario> scenario = read(root, "fuzz.json");
  if (!scenario) return 0;
  require_sane(*scenario);
  const std::optional<Scenario> again =
      read(des::parse_json(root.dump(), "again.json"), "again.json");
  if (!again) fail("scenario read again", "its re-serialised JSON is rejected");
  require_same(*scenario, *again);
  return 0;
}
