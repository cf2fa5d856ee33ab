#pragma once
// Closed-loop simulation of the leader-follower formation (Karimoddini et al., Sections
// III-V): V_follower = V_leader + V_rel, the relative position integrated by fixed-step
// RK4 under the actuator's field, region crossings located by regula falsi, and the
// detector's events driving the controller. O(steps + crossings * log(dt / tolerance)).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "abstraction/control/actuator.h"
#include "abstraction/control/controller.h"
#include "abstraction/control/detector.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"

namespace abstraction {

struct SimulationOptions {
  double duration = 60;          // s
  double dt = 0.01;              // s: the RK4 step and the sampling period
  double transition_time = 0.5;  // s, Theorem 3's Delta t
  bool smoothing = true;
  double crossing_tolerance = 1e-9;  // s: the crossing search stops below this bracket
  /// Real air: seeds replacing the scenario's gust seed and noise_seed, so that one
  /// scenario can be flown in many realisations (des verify's closed-loop runs).
  std::optional<std::uint64_t> realisation_seed, noise_seed;
};

/// Throws std::invalid_argument for a non-positive or non-finite duration or dt, or a
/// non-positive crossing tolerance.
void require_valid(const SimulationOptions& options);

/// The scenario's duration, 1 / sample_rate and transition time, smoothing on.
SimulationOptions simulation_options(const Scenario& scenario);

/// One RK4 step of x' = actuator.control(x, t) + wind from (x, t), of length h (the wind
/// constant, zero on the nominal path), or shorter when
/// the end point leaves the actuator's region: then `length` is the shortest sub-step
/// (bracketed to `tolerance` by regula falsi on the sub-step length) whose RK4 end point
/// PolarPartition::locate places elsewhere, and `x` that end point.
struct Rk4Step {
  Vec2 x;
  double length = 0;
  bool crossed = false;
  std::optional<RegionId> region;  // where x lies when crossed; nullopt beyond the horizon
};
Rk4Step rk4_step(const PolarPartition& partition, const Actuator& actuator, const Vec2& x, double t,
                 double h, double tolerance, const Vec2& wind = Vec2::Zero());

/// The state at one sampling instant k * dt.
struct Sample {
  double t = 0;
  Vec2 leader = Vec2::Zero(), follower = Vec2::Zero();  // absolute positions
  Vec2 relative = Vec2::Zero();  // x, the follower relative to its desired position
  double r = 0, theta = 0;
  std::optional<RegionId> region;  // nullopt beyond the horizon
  Label label = Label::C0;         // the label being applied
  Vec2 u = Vec2::Zero();                  // V_rel = u_c(x, t)
  Vec2 follower_velocity = Vec2::Zero();  // V_leader + V_rel
};

/// The nominal sample of a follower of `scenario` at relative position x, flying the
/// actuator's field.
Sample sample_state(const Scenario& scenario, const Actuator& actuator, double t, const Vec2& x);

struct TimedEvent {
  double t = 0;
  des::EventId event = 0;  // the plant's id (FormationEvents)
};

struct LabelSwitch {
  double t = 0;
  RegionId region = 0;
  Label label = Label::C0;
};

enum class SimulationStatus : std::uint8_t {
  completed,         // ran for the whole duration
  no_rank_at_start,  // the closed loop's initial state cannot force the marked states
  event_rejected,    // the closed loop does not allow a detected event: the abstraction
                     // was violated (or the supervisor is not for this plant)
  no_label,          // after the events of a region, no ranked label to apply
};
/// "completed", "no_rank_at_start", "event_rejected", "no_label".
std::string_view status_name(SimulationStatus status);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::completed;
  double stop_time = 0;     // when not completed: the time the run stopped
  std::string stop_event;   // the rejected event's name, or empty
  std::string stop_reason;  // empty when completed
  std::vector<Sample> samples;
  std::vector<TimedEvent> events;     // every event the detector raised, in order
  std::vector<LabelSwitch> switches;  // every label applied, the first at t = 0
  std::vector<Declaration> declarations;  // every region the detector declared, from t = 0
};

/// Runs the model's scenario from `start` (a relative position) under `controller`
/// (reset first), which must drive the model's plant. At t = 0
/// and at each crossing it passes the detector's events to controller.observe(), then
/// applies controller.decide() through the actuator at the crossing time, and goes on
/// with the rest of the step. Stops early, without throwing, when the initial state has
/// no rank, an event is rejected, or no label is decided; the samples then end at the
/// last one before the stop. Samples at k * dt for k = 0 .. round(duration / dt).
/// In real air (scenario.real_air.declared) the flight is x' = v + w(t) under the wind
/// realisation and the regulation lag (flight_step, v starting at the first command),
/// and the detector is the hysteresis detector fed at each sample with x plus noise
/// uniform in the noise disc (seeded by noise_seed): events and switches then happen at
/// sampling instants, as with a detector fed by a sampled position fix, and the
/// samples' follower velocity is the applied one, V_leader + v + w.
/// Throws std::invalid_argument for a non-positive or non-finite duration, dt or
/// tolerance, or a negative transition time.
SimulationResult simulate(const FormationModel& model, Controller& controller, const Vec2& start,
                          const SimulationOptions& options);

/// One header row, then one row per sample: t, leader_x, leader_y, follower_x,
/// follower_y, rel_x, rel_y, r, theta, region ("R_i_j" or "outside"), label, u_x, u_y,
/// vf_x, vf_y.
void write_simulation_csv(std::ostream& out, const PolarPartition& partition,
                          const SimulationResult& result);
/// {"status", "stop" (null, or {"t", "event", "reason"}), "samples" (objects keyed as
/// the CSV columns), "events" ([{"t", "event"}]), "switches" ([{"t", "region", "label"}])}.
void write_simulation_json(std::ostream& out, const FormationModel& model,
                           const SimulationResult& result);

}  // namespace abstraction
