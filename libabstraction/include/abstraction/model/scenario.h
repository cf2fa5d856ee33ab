#pragma once
// Formation scenarios: the partition, vertex tables, velocity set, leader and follower of
// a leader-follower mission (Karimoddini et al., Section V), read from JSON and validated
// in full before anything is built. O(size of the file + regions).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/velocity_bound.h"
#include "abstraction/partition/vertex_controls.h"

namespace abstraction {

/// The leader's absolute position over time: a straight line at constant velocity, or a
/// polyline flown at constant speed from its first point, hovering at the last one.
class LeaderPath {
 public:
  static LeaderPath line(const Vec2& start, const Vec2& velocity);
  /// Throws std::invalid_argument unless there is at least one point and speed > 0.
  static LeaderPath waypoints(std::vector<Vec2> points, double speed);

  /// O(1) on a line, O(log points) on a polyline. Before t = 0 a polyline is at its
  /// first point.
  Vec2 position(double t) const;
  /// The velocity at t; at a waypoint, that of the leg that starts there.
  Vec2 velocity(double t) const;

 private:
  LeaderPath() = default;
  std::vector<Vec2> points_;      // the line's start, or the waypoints
  std::vector<double> times_;     // arrival time at each waypoint; empty for a line
  Vec2 velocity_ = Vec2::Zero();  // the line's velocity
  double speed_ = 0;
};

/// The wind the simulation flies in: none, one constant velocity, or piecewise-constant
/// gusts (each period a new velocity: the mean plus a uniform random vector of norm at
/// most the amplitude, scaled back onto the disturbance bound when it lies beyond it).
struct WindRealisation {
  enum class Type : std::uint8_t { none, constant, gusts };
  Type type = Type::none;
  Vec2 velocity = Vec2::Zero();  // m/s: the constant wind, or the gusts' mean
  double amplitude = 0;          // m/s
  double period = 0;             // s
  std::uint64_t seed = 0;
};

/// The departures from the paper's nominal flight (docs/theory.md, "Flying in real air"):
/// relative dynamics x' = v + w with |w| <= disturbance_bound, a detector that sees x + n
/// with |n| <= position_noise and declares a region only hysteresis deep inside it, and
/// a regulation layer whose velocity v follows the command u by tau v' = u - v. All zero
/// and `declared` false when the scenario names none of the keys: the nominal path.
struct RealAir {
  bool declared = false;
  double disturbance_bound = 0;  // m/s, W
  WindRealisation wind;
  double position_noise = 0;  // m
  std::uint64_t noise_seed = 1;
  double hysteresis = 0;      // m
  double regulation_lag = 0;  // s, tau; 0 applies the command at once
  /// The width of the band around a region in which the detector may still believe it.
  double band() const { return position_noise + hysteresis; }
};

/// Everything a closed-loop run needs. Positions are metres and relative to the
/// follower's desired position unless said otherwise.
struct Scenario {
  std::string name;
  PolarPartition partition;
  ControlTables tables;  // the paper's tables at vertex_speed, with the file's overrides
  VelocityBound bound;
  double vertex_speed = 0;     // m/s
  double safety_radius = 0;    // m, about the leader
  double duration = 0;         // s
  double transition_time = 0;  // s, Theorem 3's Delta t
  double sample_rate = 0;      // Hz
  Vec2 follower_start = Vec2::Zero();
  Vec2 leader = Vec2::Zero();  // the leader, fixed in the relative frame
  int target_ring = 0;         // 0-based
  LeaderPath leader_path;      // absolute leader positions
  RealAir real_air;
  /// The file replaced some of the paper's vertex tables, which are per region: such a
  /// partition cannot be refined.
  bool tables_given = false;
};

/// The scenario on the partition whose rings and sectors are each split into `factor`
/// equal parts (nr - 1 and ntheta - 1 times `factor`), with the paper's tables for it and
/// the same target disc (the target ring's outer radius); everything else as it was.
/// Throws std::logic_error for a scenario whose tables were given.
Scenario refined_scenario(const Scenario& scenario, int factor);

/// Reads a scenario object. Keys (all others are errors):
///   required: "Rm" (m, > 0), "nr" (integer >= 2), "ntheta" (integer >= 3),
///     "vertex_speed" (m/s, > 0), "safety_radius_m" (>= 0), "duration_s" (> 0),
///     "follower_start" and "leader" ([x, y]), "leader_path":
///     {"type": "line", "start": [x, y], "velocity": [vx, vy]} or
///     {"type": "waypoints", "points": [[x, y], ...], "speed": s (> 0)};
///   optional: "name" (string), "transition_time_s" (>= 0, default 0.5),
///     "sample_rate_hz" (> 0, default 100), "target_ring" (1-based, default 1),
///     "velocity_bound" ({"disc": radius} or {"polygon": [[ux, uy], ...]}; default the
///     disc of radius vertex_speed), "vertex_tables" ([{"region": [i, j] (1-based),
///     "label": "Cr-", "values": [[ux, uy] x 4]}], each replacing the paper's table of
///     that region and label), "disturbance" ({"bound_mps": W (>= 0), optionally
///     "realisation": {"type": "constant", "velocity": [wx, wy]} or {"type": "gusts",
///     "mean": [wx, wy], "amplitude_mps": a (>= 0), "period_s": T (> 0), "seed": s}},
///     every wind within W), "position_noise_m" (>= 0), "noise_seed" (integer >= 0,
///     default 1), "detector_hysteresis_m" (>= 0), "regulation_lag_s" (>= 0).
/// Throws des::InputError(file, JSON pointer, reason) for unknown keys, wrong types,
/// non-finite or out-of-range numbers, a follower start beyond the horizon, a vertex
/// value outside U, a target ring out of range, a leader whose safety disc touches
/// every region of the target ring (the formation is impossible), unknown label names,
/// region indices out of range and a region and label given twice; "separation_m"
/// (only with "followers") and a team document (InputError at "/followers").
Scenario read_scenario(const nlohmann::json& root, const std::string& file);
/// Parses `path` as JSON (syntax errors as "line L, column C") and reads it.
Scenario read_scenario_file(const std::string& path);

/// One follower of a team: its own scenario, in which positions are relative to its
/// desired position (the leader at -offset, follower_start = start - offset), with the
/// file's partition, speed and target ring unless the follower overrides them. The
/// scenario's name is the follower's.
struct TeamMember {
  std::string name;
  Vec2 offset = Vec2::Zero();  // desired position relative to the leader, m
  Vec2 start = Vec2::Zero();   // initial position relative to the leader, m
  Scenario scenario;
  /// The most regions a refinement of this follower's partition may have ("max_regions").
  std::size_t max_regions = 0;
};

/// "max_regions" when a team file gives none: two halvings of the paper's partition
/// (171 regions, 2736 after two).
inline constexpr std::size_t kDefaultMaxRegions = 3000;

/// Followers of one leader that must keep `separation` apart (docs/formats.md, "Teams").
struct TeamScenario {
  std::string name;
  double separation = 0;  // m
  std::vector<TeamMember> followers;
};

/// Whether a parsed document is a team ("followers" present in an object).
bool is_team_scenario(const nlohmann::json& root);

/// The least distance between region footprints that keeps followers i and j
/// separation apart wherever their detectors may believe them: separation plus both
/// followers' detector bands (RealAir::band()). Throws std::out_of_range for an index
/// beyond the team.
double conflict_distance(const TeamScenario& team, std::size_t i, std::size_t j);

/// Reads a team: the keys of read_scenario but "follower_start" and "leader" (errors:
/// positions are in the leader's frame), plus "separation_m" (m, >= 0) and "followers",
/// a non-empty array of {"name": [A-Za-z0-9_]+ (unique), "offset": [x, y], "start":
/// [x, y]} (both relative to the leader), each optionally overriding "Rm", "nr",
/// "ntheta", "vertex_speed", "target_ring" and "max_regions" (integer >= 1, default
/// kDefaultMaxRegions: how far the planner may refine that follower's partition). Every other key is shared, and
/// vertex_tables are checked against each follower's partition. Throws
/// des::InputError(file, JSON pointer, reason) for what read_scenario refuses in any
/// follower's scenario, and for a duplicate or malformed name, a start beyond its
/// follower's horizon or inside the leader's safety disc, two starts closer than the
/// separation, and a pair of followers whose target-ring regions clear of the leader's
/// disc all come closer than conflict_distance (at the later one's offset; a pair
/// counts as apart from a relative 1e-9 beyond it, so that rounding decides no tie).
/// O(size of the file + regions of every follower), plus a search of each pair's
/// target rings that settles clear cases in a few steps and is at worst the product of
/// their numbers of sectors.
TeamScenario read_team_scenario(const nlohmann::json& root, const std::string& file);
/// Parses `path` as JSON and reads it as a team.
TeamScenario read_team_scenario_file(const std::string& path);

}  // namespace abstraction
