// Reads formation scenarios (Karimoddini et al., Section V): every key is checked for
// type, range and consistency with the partition before the tables are built, so a bad
// file fails with its JSON pointer and no partial work. O(size of the file + regions).

#include "abstraction/scenario.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "abstraction/leader_geometry.h"
#include "abstraction/control_label.h"
#include "des/automaton_json.h"
#include "des/error.h"

namespace abstraction {

LeaderPath LeaderPath::line(const Vec2& start, const Vec2& velocity) {
  LeaderPath path;
  path.points_ = {start};
  path.velocity_ = velocity;
  return path;
}

LeaderPath LeaderPath::waypoints(std::vector<Vec2> points, double speed) {
  if (points.empty()) throw std::invalid_argument("leader path: at least one waypoint needed");
  if (!(speed > 0) || !std::isfinite(speed))
    throw std::invalid_argument("leader path: the speed must be positive and finite");
  LeaderPath path;
  path.times_.reserve(points.size());
  double t = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) t += (points[k] - points[k - 1]).norm() / speed;
    path.times_.push_back(t);
  }
  path.points_ = std::move(points);
  path.speed_ = speed;
  return path;
}

Vec2 LeaderPath::position(double t) const {
  if (times_.empty()) return points_.front() + t * velocity_;
  if (t <= 0) return points_.front();
  if (t >= times_.back()) return points_.back();
  // The leg [k - 1, k] with times_[k - 1] <= t < times_[k]; zero-length legs are skipped.
  std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  double along = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
  return points_[k - 1] + along * (points_[k] - points_[k - 1]);
}

Vec2 LeaderPath::velocity(double t) const {
  if (times_.empty()) return velocity_;
  if (t < 0 || t >= times_.back()) return Vec2::Zero();
  std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  Vec2 leg = points_[k] - points_[k - 1];
  return speed_ / leg.norm() * leg;
}

namespace {

using json = nlohmann::json;

// Beyond this the tables alone would take gigabytes.
constexpr std::size_t kMaxRegions = 10'000'000;

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string point_text(const Vec2& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ")";
}

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::string& file) : file_(file) {}

  Scenario read(const json& root) const {
    if (!root.is_object()) fail("", "expected an object");
    check_keys(root, "",
               {"name", "Rm", "nr", "ntheta", "vertex_speed", "safety_radius_m", "duration_s",
                "transition_time_s", "sample_rate_hz", "follower_start", "leader", "target_ring",
                "leader_path", "velocity_bound", "vertex_tables"});
    std::string name;
    if (root.contains("name")) {
      if (!root["name"].is_string()) fail("/name", "expected a string");
      name = root["name"].get<std::string>();
    }
    const double Rm = number(required(root, "", "Rm"), "/Rm");
    if (!(Rm > 0)) fail("/Rm", "the horizon Rm must be positive");
    const int nr = integer(required(root, "", "nr"), "/nr", 2, "nr must be at least 2");
    const int ntheta =
        integer(required(root, "", "ntheta"), "/ntheta", 3, "ntheta must be at least 3");
    const std::size_t regions =
        static_cast<std::size_t>(nr - 1) * static_cast<std::size_t>(ntheta - 1);
    if (regions > kMaxRegions)
      fail("/ntheta", "the partition would have " + std::to_string(regions) + " regions; at most " +
                          std::to_string(kMaxRegions) + " are supported");
    const double speed = positive(required(root, "", "vertex_speed"), "/vertex_speed");
    const double safety = number(required(root, "", "safety_radius_m"), "/safety_radius_m");
    if (safety < 0) fail("/safety_radius_m", "the safety radius must not be negative");
    const double duration = positive(required(root, "", "duration_s"), "/duration_s");
    double transition = 0.5;
    if (root.contains("transition_time_s")) {
      transition = number(root["transition_time_s"], "/transition_time_s");
      if (transition < 0) fail("/transition_time_s", "the transition time must not be negative");
    }
    double rate = 100;
    if (root.contains("sample_rate_hz")) rate = positive(root["sample_rate_hz"], "/sample_rate_hz");
    const Vec2 start = point(required(root, "", "follower_start"), "/follower_start");
    const Vec2 leader = point(required(root, "", "leader"), "/leader");
    int target = 1;
    if (root.contains("target_ring"))
      target =
          integer(root["target_ring"], "/target_ring", 1, "the target ring must be at least 1");
    LeaderPath path = leader_path(required(root, "", "leader_path"), "/leader_path");
    VelocityBound bound = root.contains("velocity_bound")
                              ? velocity_bound(root["velocity_bound"], "/velocity_bound")
                              : VelocityBound::disc(speed);

    PolarPartition partition(Rm, nr, ntheta);
    if (target > partition.num_rings())
      fail("/target_ring", "ring " + std::to_string(target) +
                               " does not exist; the partition has " +
                               std::to_string(partition.num_rings()) + " rings");
    if (start.norm() > Rm)
      fail("/follower_start",
           "the follower starts " + number_text(start.norm()) +
               " m from its desired position, beyond the horizon Rm = " + number_text(Rm) + " m");
    check_target_reachable(partition, leader, safety, target - 1);
    std::vector<Override> overrides;
    if (root.contains("vertex_tables"))
      overrides = vertex_tables(root["vertex_tables"], "/vertex_tables", partition, bound);

    ControlTables tables(partition, speed);
    for (const Override& o : overrides) tables.set_table(o.region, o.label, o.values);
    return Scenario{std::move(name),
                    partition,
                    std::move(tables),
                    std::move(bound),
                    speed,
                    safety,
                    duration,
                    transition,
                    rate,
                    start,
                    leader,
                    target - 1,
                    std::move(path)};
  }

 private:
  struct Override {
    RegionId region;
    Label label;
    VertexTable values;
  };

  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw des::InputError(file_, where, reason);
  }

  void check_keys(const json& object, const std::string& where,
                  std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || item.key() == key;
      if (!known) fail(where + "/" + des::json_pointer_token(item.key()), "unknown key");
    }
  }

  const json& required(const json& object, const std::string& where, const char* key) const {
    auto found = object.find(key);
    if (found == object.end()) fail(where, std::string("missing required key \"") + key + "\"");
    return *found;
  }

  void require_object(const json& value, const std::string& where) const {
    if (!value.is_object()) fail(where, "expected an object");
  }

  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, "expected a finite number");
    return x;
  }

  double positive(const json& value, const std::string& where) const {
    const double x = number(value, where);
    if (!(x > 0)) fail(where, "expected a positive number");
    return x;
  }

  int integer(const json& value, const std::string& where, int least,
              const std::string& too_small) const {
    if (!value.is_number_integer()) fail(where, "expected an integer");
    constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
    if (value.is_number_unsigned() && value.get<std::uint64_t>() > kMax)
      fail(where, "integer too large");
    const std::int64_t x = value.get<std::int64_t>();
    if (x < least) fail(where, too_small);
    if (x > static_cast<std::int64_t>(kMax)) fail(where, "integer too large");
    return static_cast<int>(x);
  }

  Vec2 point(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 2) fail(where, "expected an array [x, y]");
    return {number(value[0], where + "/0"), number(value[1], where + "/1")};
  }

  std::vector<Vec2> points(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, "expected an array of points [x, y]");
    std::vector<Vec2> out;
    out.reserve(value.size());
    for (std::size_t k = 0; k < value.size(); ++k)
      out.push_back(point(value[k], where + "/" + std::to_string(k)));
    return out;
  }

  std::string string_at(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "expected a string");
    return value.get<std::string>();
  }

  LeaderPath leader_path(const json& value, const std::string& where) const {
    require_object(value, where);
    const std::string type = string_at(required(value, where, "type"), where + "/type");
    if (type == "line") {
      check_keys(value, where, {"type", "start", "velocity"});
      return LeaderPath::line(point(required(value, where, "start"), where + "/start"),
                              point(required(value, where, "velocity"), where + "/velocity"));
    }
    if (type == "waypoints") {
      check_keys(value, where, {"type", "points", "speed"});
      std::vector<Vec2> list = points(required(value, where, "points"), where + "/points");
      if (list.empty()) fail(where + "/points", "expected at least one waypoint");
      const double speed = positive(required(value, where, "speed"), where + "/speed");
      return LeaderPath::waypoints(std::move(list), speed);
    }
    fail(where + "/type", "unknown path type \"" + type + "\"; expected \"line\" or \"waypoints\"");
  }

  VelocityBound velocity_bound(const json& value, const std::string& where) const {
    require_object(value, where);
    check_keys(value, where, {"disc", "polygon"});
    if (value.size() != 1) fail(where, "expected exactly one of \"disc\" and \"polygon\"");
    try {
      if (value.contains("disc"))
        return VelocityBound::disc(positive(value["disc"], where + "/disc"));
      return VelocityBound::polygon(points(value["polygon"], where + "/polygon"));
    } catch (const std::invalid_argument& error) {
      fail(where + "/" + value.begin().key(), error.what());
    }
  }

  void check_target_reachable(const PolarPartition& partition, const Vec2& leader, double safety,
                              int ring) const {
    // Only the target ring matters here; the formation model locates every forbidden
    // region once, with the same distance.
    for (int sector = 0; sector < partition.num_sectors(); ++sector)
      if (region_distance(partition, partition.id({ring, sector}), leader) > safety) return;
    fail("/leader", "the safety disc of radius " + number_text(safety) + " m about the leader at " +
                        point_text(leader) + " touches every region of target ring " +
                        std::to_string(ring + 1) + ": the formation is impossible");
  }

  std::vector<Override> vertex_tables(const json& list, const std::string& where,
                                      const PolarPartition& partition,
                                      const VelocityBound& bound) const {
    if (!list.is_array()) fail(where, "expected an array of tables");
    std::vector<Override> out;
    std::set<std::pair<RegionId, Label>> seen;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string at = where + "/" + std::to_string(k);
      const json& entry = list[k];
      require_object(entry, at);
      check_keys(entry, at, {"region", "label", "values"});
      const RegionId region = region_at(required(entry, at, "region"), at + "/region", partition);
      const std::string name = string_at(required(entry, at, "label"), at + "/label");
      const std::optional<Label> label = parse_label(name);
      if (!label)
        fail(at + "/label",
             "unknown label \"" + name + "\"; expected C0, Cr+, Cr-, Ctheta+ or Ctheta-");
      const json& values = required(entry, at, "values");
      if (!values.is_array() || values.size() != 4)
        fail(at + "/values", "expected four vertex values [ux, uy], for v0 to v3");
      VertexTable table;
      for (std::size_t m = 0; m < 4; ++m) {
        const std::string vertex = at + "/values/" + std::to_string(m);
        table[m] = point(values[m], vertex);
        if (!bound.contains(table[m]))
          fail(vertex, "u(v" + std::to_string(m) + ") = " + point_text(table[m]) +
                           " m/s lies outside the velocity bound U");
      }
      if (!seen.insert({region, *label}).second)
        fail(at, "a second table for " + partition.region_name(region) + " and " + name);
      out.push_back({region, *label, table});
    }
    return out;
  }

  RegionId region_at(const json& value, const std::string& where,
                     const PolarPartition& partition) const {
    if (!value.is_array() || value.size() != 2) fail(where, "expected [i, j], 1-based");
    const int i = integer(value[0], where + "/0", 1, "the ring index i is 1-based");
    const int j = integer(value[1], where + "/1", 1, "the sector index j is 1-based");
    if (i > partition.num_rings())
      fail(where + "/0", "ring " + std::to_string(i) + " does not exist; the partition has " +
                             std::to_string(partition.num_rings()) + " rings");
    if (j > partition.num_sectors())
      fail(where + "/1", "sector " + std::to_string(j) + " does not exist; the partition has " +
                             std::to_string(partition.num_sectors()) + " sectors");
    return partition.id({i - 1, j - 1});
  }

  const std::string& file_;
};

}  // namespace

Scenario read_scenario(const nlohmann::json& root, const std::string& file) {
  return ScenarioReader(file).read(root);
}

Scenario read_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw des::InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  json root;
  try {
    root = json::parse(text.str());
  } catch (const json::parse_error& error) {
    throw des::json_syntax_error(path, error, error.byte);
  }
  return read_scenario(root, path);
}

}  // namespace abstraction
