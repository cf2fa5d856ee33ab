// Reads formation scenarios (Karimoddini et al., Section V): every key is checked for
// type, range and consistency with the partition before the tables are built, so a bad
// file fails with its JSON pointer and no partial work. O(size of the file + regions).

#include "abstraction/model/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "abstraction/model/leader_geometry.h"
#include "model/holding_regions.h"
#include "abstraction/partition/control_label.h"
#include "des/support/constants.h"
#include "des/support/error.h"
#include "des/support/json_input.h"
#include "des/support/number_text.h"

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
using des::kPi;
// Two regions must lie this much (relative) beyond the conflict distance to count as
// apart, so that rounding never decides a formation exactly at the limit, and a search
// at such a tie, where every bound equals the threshold, still prunes.
constexpr double kTieMargin = 1e-9;

std::string point_text(const Vec2& p) {
  return "(" + des::number_text(p.x()) + ", " + des::number_text(p.y()) + ")";
}

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::string& file) : file_(file) {}

  Scenario read(const json& document) const {
    des::JsonObject root = des::JsonValue(document, file_).object();
    if (const auto followers = root.optional("followers"))
      followers->fail("a team of followers: this command flies one follower");
    const Formation formation = formation_keys(root, nullptr);
    const Shared shared = shared_keys(root);
    const des::JsonValue start_value = root.required("follower_start");
    const Vec2 start = point(start_value);
    const des::JsonValue leader_value = root.required("leader");
    const Vec2 leader = point(leader_value);
    if (const auto separation = root.optional("separation_m"))
      separation->fail(
          "allowed only with \"followers\": one follower has no one to keep apart from");
    root.reject_other_keys();
    return build(shared, formation, {"", start, start_value, leader, leader_value});
  }

  TeamScenario read_team(const json& document) const {
    des::JsonObject root = des::JsonValue(document, file_).object();
    const Formation formation = formation_keys(root, nullptr);
    const Shared shared = shared_keys(root);
    for (const char* key : {"follower_start", "leader"})
      if (const auto value = root.optional(key))
        value->fail("not allowed with \"followers\": positions are in the leader's frame");
    const double separation = non_negative(root.required("separation_m"));
    std::size_t team_max_regions = kDefaultMaxRegions;
    if (const auto value = root.optional("max_regions")) team_max_regions = regions_bound(*value);
    const des::JsonValue followers_value = root.required("followers");
    root.reject_other_keys();
    const std::vector<des::JsonValue> list =
        followers_value.array("expected an array of followers");
    if (list.empty()) followers_value.fail("expected at least one follower");

    TeamScenario team{shared.name, separation, {}};
    std::vector<des::JsonValue> offsets;
    for (const des::JsonValue& entry : list) {
      des::JsonObject object = entry.object();
      const des::JsonValue name_value = object.required("name");
      const std::string name = follower_name(name_value, team);
      const des::JsonValue offset_value = object.required("offset");
      const Vec2 offset = point(offset_value);
      const des::JsonValue start_value = object.required("start");
      const Vec2 start = point(start_value);
      const Formation own = formation_keys(object, &formation);
      std::size_t max_regions = team_max_regions;
      if (const auto value = object.optional("max_regions")) max_regions = regions_bound(*value);
      object.reject_other_keys();
      // In the follower's own frame its desired position is the origin.
      Scenario scenario =
          build(shared, own, {name, start - offset, start_value, -offset, offset_value});
      if (start.norm() < shared.safety)
        start_value.fail("follower \"" + name + "\" starts " + des::number_text(start.norm()) +
                         " m from the leader, inside its safety disc of radius " +
                         des::number_text(shared.safety) + " m");
      for (const TeamMember& other : team.followers) {
        const double apart = (start - other.start).norm();
        if (apart < separation)
          start_value.fail("follower \"" + name + "\" starts " + des::number_text(apart) +
                           " m from follower \"" + other.name +
                           "\", closer than the separation " + des::number_text(separation) + " m");
      }
      team.followers.push_back({name, offset, start, std::move(scenario), max_regions});
      offsets.push_back(offset_value);
    }
    check_formations_compatible(team, offsets);
    return team;
  }

 private:
  // The keys a follower of a team may give for itself, the file's values otherwise.
  struct Formation {
    double Rm = 0;
    int nr = 0, ntheta = 0;
    double speed = 0;  // vertex_speed, m/s
    int target = 1;    // 1-based
    std::optional<des::JsonValue> target_value;  // where `target` was given
  };

  // What every follower of a file shares. The velocity bound and the vertex tables are
  // kept as values: the default bound is each follower's vertex speed, and the tables
  // are checked against each follower's partition.
  struct Shared {
    std::string name;
    double safety, duration, transition, rate;
    LeaderPath path;
    std::optional<des::JsonValue> bound_value, tables_value;
    RealAir air;
  };

  // Where one follower is, in its own frame, and the values that placed it there.
  struct Placement {
    std::string follower;  // empty in a file of one follower
    Vec2 start;
    des::JsonValue start_value;
    Vec2 leader;
    des::JsonValue leader_value;
  };

  // " of follower \"NAME\"" inside a team's messages, so that a shared key that fails
  // for one follower says which; nothing for one follower, whose messages stay as they were.
  static std::string of(const Placement& at) {
    return at.follower.empty() ? std::string() : " of follower \"" + at.follower + "\"";
  }

  // The formation keys of the top level (`file` null: Rm, nr, ntheta and vertex_speed
  // required) or of a follower (all optional, defaulting to `file`).
  static Formation formation_keys(des::JsonObject& object, const Formation* file) {
    Formation f = file ? *file : Formation{};
    const auto key = [&](const char* name) {
      return file ? object.optional(name) : std::optional<des::JsonValue>(object.required(name));
    };
    if (const auto value = key("Rm")) {
      f.Rm = value->number();
      if (!(f.Rm > 0)) value->fail("the horizon Rm must be positive");
    }
    const std::optional<des::JsonValue> nr_value = key("nr");
    if (nr_value) f.nr = integer(*nr_value, 2, "nr must be at least 2");
    const std::optional<des::JsonValue> ntheta_value = key("ntheta");
    if (ntheta_value) f.ntheta = integer(*ntheta_value, 3, "ntheta must be at least 3");
    const std::size_t regions =
        static_cast<std::size_t>(f.nr - 1) * static_cast<std::size_t>(f.ntheta - 1);
    // Only a key given here can make the partition too large: the file's was checked.
    if (regions > kMaxRegions)
      (ntheta_value ? *ntheta_value : *nr_value)
          .fail("the partition would have " + std::to_string(regions) + " regions; at most " +
                std::to_string(kMaxRegions) + " are supported");
    if (const auto value = key("vertex_speed")) f.speed = positive(*value);
    if (const auto value = object.optional("target_ring")) {
      f.target = integer(*value, 1, "the target ring must be at least 1");
      f.target_value = value;
    }
    return f;
  }

  static Shared shared_keys(des::JsonObject& root) {
    std::string name;
    if (const auto value = root.optional("name")) name = value->string();
    const des::JsonValue safety_value = root.required("safety_radius_m");
    const double safety = safety_value.number();
    if (safety < 0) safety_value.fail("the safety radius must not be negative");
    const double duration = positive(root.required("duration_s"));
    double transition = 0.5;
    if (const auto value = root.optional("transition_time_s")) {
      transition = value->number();
      if (transition < 0) value->fail("the transition time must not be negative");
    }
    double rate = 100;
    if (const auto value = root.optional("sample_rate_hz")) rate = positive(*value);
    LeaderPath path = leader_path(root.required("leader_path"));
    std::optional<des::JsonValue> bound_value = root.optional("velocity_bound");
    std::optional<des::JsonValue> tables_value = root.optional("vertex_tables");
    const RealAir air = real_air(root);
    return Shared{std::move(name), safety,         duration, transition, rate, std::move(path),
                  bound_value,     tables_value, air};
  }

  // One follower's scenario, with every check that concerns it alone.
  Scenario build(const Shared& shared, const Formation& f, const Placement& at) const {
    VelocityBound bound =
        shared.bound_value ? velocity_bound(*shared.bound_value) : VelocityBound::disc(f.speed);
    PolarPartition partition(f.Rm, f.nr, f.ntheta);
    if (f.target_value && f.target > partition.num_rings())
      f.target_value->fail("ring " + std::to_string(f.target) + " does not exist; the partition" +
                           of(at) + " has " + std::to_string(partition.num_rings()) + " rings");
    if (at.start.norm() > f.Rm)
      at.start_value.fail((at.follower.empty() ? std::string("the follower")
                                               : "follower \"" + at.follower + "\"") +
                          " starts " + des::number_text(at.start.norm()) +
                          " m from its desired position, beyond the horizon Rm = " +
                          des::number_text(f.Rm) + " m");
    check_target_reachable(partition, at, shared.safety, f.target - 1);
    std::vector<Override> overrides;
    if (shared.tables_value) overrides = vertex_tables(*shared.tables_value, partition, bound, at);

    ControlTables tables(partition, f.speed);
    for (const Override& o : overrides) tables.set_table(o.region, o.label, o.values);
    return Scenario{at.follower.empty() ? shared.name : at.follower,
                    partition,
                    std::move(tables),
                    std::move(bound),
                    f.speed,
                    shared.safety,
                    shared.duration,
                    shared.transition,
                    shared.rate,
                    at.start,
                    at.leader,
                    f.target - 1,
                    shared.path,
                    shared.air,
                    !overrides.empty()};
  }

 private:
  struct Override {
    RegionId region;
    Label label;
    VertexTable values;
  };

  static std::size_t regions_bound(const des::JsonValue& value) {
    const std::uint64_t n = value.integer<std::uint64_t>();
    if (n < 1) value.fail("max_regions must be at least 1");
    return static_cast<std::size_t>(std::min<std::uint64_t>(n, kMaxRegions));
  }

  static double positive(const des::JsonValue& value) {
    const double x = value.number();
    if (!(x > 0)) value.fail("expected a positive number");
    return x;
  }

  static double non_negative(const des::JsonValue& value) {
    const double x = value.number();
    if (x < 0) value.fail("expected a number >= 0");
    return x;
  }

  // The optional keys of RealAir; `declared` once any of them is present.
  static RealAir real_air(des::JsonObject& root) {
    RealAir air;
    if (const auto value = root.optional("disturbance")) {
      air.declared = true;
      des::JsonObject object = value->object();
      air.disturbance_bound = non_negative(object.required("bound_mps"));
      const std::optional<des::JsonValue> realisation = object.optional("realisation");
      object.reject_other_keys();
      if (realisation) air.wind = wind(*realisation, air.disturbance_bound);
    }
    if (const auto value = root.optional("position_noise_m")) {
      air.declared = true;
      air.position_noise = non_negative(*value);
    }
    if (const auto value = root.optional("noise_seed")) {
      air.declared = true;
      air.noise_seed = value->integer<std::uint64_t>();
    }
    if (const auto value = root.optional("detector_hysteresis_m")) {
      air.declared = true;
      air.hysteresis = non_negative(*value);
    }
    if (const auto value = root.optional("regulation_lag_s")) {
      air.declared = true;
      air.regulation_lag = non_negative(*value);
    }
    return air;
  }

  /// A wind velocity of the realisation, which the disturbance bound must cover.
  static Vec2 within_bound(const des::JsonValue& value, const std::string& key, double bound) {
    const Vec2 velocity = point(value);
    if (velocity.norm() > bound)
      value.fail("|" + key + "| = " + des::number_text(velocity.norm()) +
                 " m/s exceeds the disturbance bound bound_mps = " + des::number_text(bound) + " m/s");
    return velocity;
  }

  static WindRealisation wind(const des::JsonValue& value, double bound) {
    des::JsonObject object = value.object();
    const des::JsonValue type_value = object.required("type");
    const std::string type = type_value.string();
    WindRealisation wind;
    if (type == "constant") {
      const des::JsonValue velocity = object.required("velocity");
      object.reject_other_keys();
      wind.type = WindRealisation::Type::constant;
      wind.velocity = within_bound(velocity, "velocity", bound);
      return wind;
    }
    if (type == "gusts") {
      const des::JsonValue mean = object.required("mean");
      const des::JsonValue amplitude = object.required("amplitude_mps");
      const des::JsonValue period = object.required("period_s");
      const des::JsonValue seed = object.required("seed");
      object.reject_other_keys();
      wind.type = WindRealisation::Type::gusts;
      wind.velocity = within_bound(mean, "mean", bound);
      wind.amplitude = non_negative(amplitude);
      wind.period = positive(period);
      wind.seed = seed.integer<std::uint64_t>();
      return wind;
    }
    type_value.fail("unknown realisation type \"" + type +
                    "\"; expected \"constant\" or \"gusts\"");
  }

  static int integer(const des::JsonValue& value, int least, const std::string& too_small) {
    const std::int64_t x = value.integer<std::int64_t>();
    if (x < least) value.fail(too_small);
    if (x > std::numeric_limits<int>::max()) value.fail("integer too large");
    return static_cast<int>(x);
  }

  static Vec2 point(const des::JsonValue& value) {
    const std::vector<des::JsonValue> xy = value.array("expected an array [x, y]");
    if (xy.size() != 2) value.fail("expected an array [x, y]");
    return {xy[0].number(), xy[1].number()};
  }

  static std::vector<Vec2> points(const des::JsonValue& value) {
    std::vector<Vec2> out;
    for (const des::JsonValue& p : value.array("expected an array of points [x, y]"))
      out.push_back(point(p));
    return out;
  }

  static LeaderPath leader_path(const des::JsonValue& value) {
    des::JsonObject object = value.object();
    const des::JsonValue type_value = object.required("type");
    const std::string type = type_value.string();
    if (type == "line") {
      const des::JsonValue start = object.required("start");
      const des::JsonValue velocity = object.required("velocity");
      object.reject_other_keys();
      return LeaderPath::line(point(start), point(velocity));
    }
    if (type == "waypoints") {
      const des::JsonValue points_value = object.required("points");
      const des::JsonValue speed_value = object.required("speed");
      object.reject_other_keys();
      std::vector<Vec2> list = points(points_value);
      if (list.empty()) points_value.fail("expected at least one waypoint");
      return LeaderPath::waypoints(std::move(list), positive(speed_value));
    }
    type_value.fail("unknown path type \"" + type + "\"; expected \"line\" or \"waypoints\"");
  }

  static VelocityBound velocity_bound(const des::JsonValue& value) {
    des::JsonObject object = value.object();
    const std::optional<des::JsonValue> disc = object.optional("disc");
    const std::optional<des::JsonValue> polygon = object.optional("polygon");
    object.reject_other_keys();
    if (disc.has_value() == polygon.has_value())
      value.fail("expected exactly one of \"disc\" and \"polygon\"");
    const des::JsonValue& shape = disc ? *disc : *polygon;
    try {
      if (disc) return VelocityBound::disc(positive(*disc));
      return VelocityBound::polygon(points(*polygon));
    } catch (const std::invalid_argument& error) {
      shape.fail(error.what());
    }
  }

  static void check_target_reachable(const PolarPartition& partition, const Placement& at,
                                     double safety, int ring) {
    // Only the target ring matters here; the formation model locates every forbidden
    // region once, with the same distance.
    for (int sector = 0; sector < partition.num_sectors(); ++sector)
      if (region_distance(partition, partition.id({ring, sector}), at.leader) > safety) return;
    at.leader_value.fail("the safety disc of radius " + des::number_text(safety) +
                         " m about the leader at " + point_text(at.leader) +
                         " touches every region of target ring " + std::to_string(ring + 1) +
                         of(at) + ": the formation is impossible");
  }

  static std::vector<Override> vertex_tables(const des::JsonValue& list,
                                             const PolarPartition& partition,
                                             const VelocityBound& bound, const Placement& at) {
    std::vector<Override> out;
    std::set<std::pair<RegionId, Label>> seen;
    for (const des::JsonValue& entry : list.array("expected an array of tables")) {
      des::JsonObject object = entry.object();
      const des::JsonValue region_value = object.required("region");
      const des::JsonValue label_value = object.required("label");
      const des::JsonValue values = object.required("values");
      object.reject_other_keys();
      const RegionId region = region_at(region_value, partition, at);
      const std::string name = label_value.string();
      const std::optional<Label> label = parse_label(name);
      if (!label)
        label_value.fail("unknown label \"" + name +
                         "\"; expected C0, Cr+, Cr-, Ctheta+ or Ctheta-");
      const char* const kFour = "expected four vertex values [ux, uy], for v0 to v3";
      const std::vector<des::JsonValue> vertices = values.array(kFour);
      if (vertices.size() != 4) values.fail(kFour);
      VertexTable table;
      for (std::size_t m = 0; m < 4; ++m) {
        table[m] = point(vertices[m]);
        if (!bound.contains(table[m]))
          vertices[m].fail("u(v" + std::to_string(m) + ") = " + point_text(table[m]) +
                           " m/s lies outside the velocity bound U" + of(at));
      }
      if (!seen.insert({region, *label}).second)
        entry.fail("a second table for " + partition.region_name(region) + " and " + name);
      out.push_back({region, *label, table});
    }
    return out;
  }

  static RegionId region_at(const des::JsonValue& value, const PolarPartition& partition,
                            const Placement& at) {
    const std::vector<des::JsonValue> ij = value.array("expected [i, j], 1-based");
    if (ij.size() != 2) value.fail("expected [i, j], 1-based");
    const int i = integer(ij[0], 1, "the ring index i is 1-based");
    const int j = integer(ij[1], 1, "the sector index j is 1-based");
    if (i > partition.num_rings())
      ij[0].fail("ring " + std::to_string(i) + " does not exist; the partition" + of(at) +
                 " has " + std::to_string(partition.num_rings()) + " rings");
    if (j > partition.num_sectors())
      ij[1].fail("sector " + std::to_string(j) + " does not exist; the partition" + of(at) +
                 " has " + std::to_string(partition.num_sectors()) + " sectors");
    return partition.id({i - 1, j - 1});
  }

  static std::string follower_name(const des::JsonValue& value, const TeamScenario& team) {
    const std::string name = value.string();
    const auto allowed = [](char c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    };
    // Names become prefixes of the followers' events and parts of file names.
    if (name.empty() || !std::all_of(name.begin(), name.end(), allowed))
      value.fail("the follower name \"" + name +
                 "\" is not letters, digits and underscores ([A-Za-z0-9_]+)");
    for (std::size_t k = 0; k < team.followers.size(); ++k)
      if (team.followers[k].name == name)
        value.fail("a second follower named \"" + name + "\"; the first is /followers/" +
                   std::to_string(k));
    return name;
  }

  // Refuses, at the later follower's offset, a pair of followers that cannot both hold
  // their target rings: the leader's disc leaves each some regions of it, but every
  // pair of those regions comes closer than their conflict distance.
  static void check_formations_compatible(const TeamScenario& team,
                                          const std::vector<des::JsonValue>& offsets) {
    std::vector<HoldingRegions> holding;
    for (const TeamMember& member : team.followers)
      holding.push_back(holding_regions(member.scenario, member.offset));
    for (std::size_t j = 1; j < holding.size(); ++j)
      for (std::size_t i = 0; i < j; ++i) {
        const double apart = conflict_distance(team, i, j);
        if (some_holding_pair_apart(holding[i], holding[j], apart * (1 + kTieMargin))) continue;
        const double band_i = team.followers[i].scenario.real_air.band();
        const double band_j = team.followers[j].scenario.real_air.band();
        std::string needed = "the separation " + des::number_text(apart) + " m";
        if (band_i > 0 || band_j > 0)
          needed = des::number_text(apart) + " m (the separation " + des::number_text(team.separation) +
                   " m plus the detector bands " + des::number_text(band_i) + " m and " +
                   des::number_text(band_j) + " m)";
        offsets[j].fail("followers \"" + team.followers[i].name + "\" and \"" +
                        team.followers[j].name +
                        "\" cannot hold their target rings together: every pair of their "
                        "target-ring regions clear of the leader's safety disc comes closer "
                        "than " + needed);
      }
  }

  const std::string& file_;
};

}  // namespace

Scenario read_scenario(const nlohmann::json& root, const std::string& file) {
  return ScenarioReader(file).read(root);
}

Scenario read_scenario_file(const std::string& path) {
  return read_scenario(des::read_json_file(path), path);
}

bool is_team_scenario(const nlohmann::json& root) {
  return root.is_object() && root.contains("followers");
}

double conflict_distance(const TeamScenario& team, std::size_t i, std::size_t j) {
  return team.separation + team.followers.at(i).scenario.real_air.band() +
         team.followers.at(j).scenario.real_air.band();
}

TeamScenario read_team_scenario(const nlohmann::json& root, const std::string& file) {
  return ScenarioReader(file).read_team(root);
}

TeamScenario read_team_scenario_file(const std::string& path) {
  return read_team_scenario(des::read_json_file(path), path);
}

Scenario refined_scenario(const Scenario& scenario, int factor) {
  if (scenario.tables_given) throw std::logic_error("refined_scenario: the file gave vertex tables");
  const PolarPartition& p = scenario.partition;
  Scenario refined = scenario;
  refined.partition = PolarPartition(p.horizon(), (p.nr() - 1) * factor + 1, (p.ntheta() - 1) * factor + 1);
  refined.tables = ControlTables(refined.partition, scenario.vertex_speed);
  refined.target_ring = (scenario.target_ring + 1) * factor - 1;
  return refined;
}

}  // namespace abstraction
