// Closed-loop simulation after Karimoddini et al., Sections III-V: fixed-step RK4 on the
// relative dynamics x' = u_c(x, t), with each region crossing located by regula falsi
// (Illinois) on the sub-step length so that events and switches happen at the crossing
// time. O(steps + crossings * log2(dt / tolerance)) control evaluations at worst, a few
// per crossing where the crossing is smooth.

#include "abstraction/simulation/simulation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "abstraction/control/detector.h"
#include "abstraction/real_air/real_air.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"

namespace abstraction {

namespace {

Vec2 rk4(const Actuator& actuator, const Vec2& x, double t, double h, const Vec2& wind) {
  const Vec2 k1 = actuator.control(x, t) + wind;
  const Vec2 k2 = actuator.control(x + 0.5 * h * k1, t + 0.5 * h) + wind;
  const Vec2 k3 = actuator.control(x + 0.5 * h * k2, t + 0.5 * h) + wind;
  const Vec2 k4 = actuator.control(x + h * k3, t + h) + wind;
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

class Run {
 public:
  Run(const FormationModel& model, Controller& controller, const SimulationOptions& options)
      : model_(model),
        scenario_(model.scenario()),
        controller_(controller),
        options_(options),
        detector_(model),
        actuator_(scenario_.partition, scenario_.tables,
                  {options.transition_time, options.smoothing}) {}

  SimulationResult run(const Vec2& start) {
    controller_.reset();
    if (!controller_.rank()) {
      const des::Automaton& loop = controller_.closed_loop();
      stop(SimulationStatus::no_rank_at_start, 0, "",
           loop.num_states() == 0
               ? "the supervisor is empty: no state of the closed loop survives"
               : "the closed loop's initial state " + loop.state_label(controller_.state()) +
                     " has no rank: the supervisor cannot force the formation from it");
      return std::move(result_);
    }
    if (scenario_.real_air.declared) return fly_in_real_air(start);
    Vec2 x = start;
    if (!enter(detector_.locate(x), 0, true)) return std::move(result_);
    const long long steps = std::llround(options_.duration / options_.dt);
    result_.samples.reserve(static_cast<std::size_t>(steps) + 1);
    for (long long k = 0;; ++k) {
      if (k % 1024 == 0) des::throw_if_stop_requested();
      double t = static_cast<double>(k) * options_.dt;
      result_.samples.push_back(sample(t, x));
      if (k == steps) break;
      const double end = static_cast<double>(k + 1) * options_.dt;
      while (t < end) {
        const Rk4Step step =
            rk4_step(scenario_.partition, actuator_, x, t, end - t, options_.crossing_tolerance);
        x = step.x;
        if (!step.crossed) break;
        t += step.length;
        if (!enter(step.region, t, false)) return std::move(result_);
      }
    }
    return std::move(result_);
  }

 private:
  // The sampled loop of real air: one flight_step per sample, then one noisy measurement
  // for the hysteresis detector, whose declarations drive the controller.
  SimulationResult fly_in_real_air(const Vec2& start) {
    const RealAir& air = scenario_.real_air;
    WindRealisation realisation = air.wind;
    realisation.seed = options_.realisation_seed.value_or(realisation.seed);
    const Wind wind(realisation, air.disturbance_bound, options_.duration);
    des::SplitMix64 noise(options_.noise_seed.value_or(air.noise_seed));
    HysteresisDetector detector(scenario_.partition, air.hysteresis);
    detector.start(start);
    if (!enter(detector.believed(), 0, true)) return std::move(result_);
    FlightState state{start, actuator_.control(start, 0)};
    const long long steps = std::llround(options_.duration / options_.dt);
    result_.samples.reserve(static_cast<std::size_t>(steps) + 1);
    for (long long k = 0;; ++k) {
      if (k % 1024 == 0) des::throw_if_stop_requested();
      const double t = static_cast<double>(k) * options_.dt;
      Sample s = sample(t, state.x);
      s.follower_velocity = scenario_.leader_path.velocity(t) + state.v + wind.at(t);
      result_.samples.push_back(s);
      if (k == steps) break;
      state = flight_step(actuator_, wind, state, t, options_.dt, air.regulation_lag);
      const double end = static_cast<double>(k + 1) * options_.dt;
      if (detector.update(state.x + uniform_in_disc(noise, air.position_noise)) &&
          !enter(detector.believed(), end, false))
        return std::move(result_);
    }
    return std::move(result_);
  }

  // Feeds the events of entering `region` to the controller and applies its label;
  // false when the run stops here.
  bool enter(std::optional<RegionId> region, double t, bool first) {
    result_.declarations.push_back({t, region});
    for (const des::EventId event : detector_.events(region)) {
      result_.events.push_back({t, event});
      try {
        controller_.observe(event);
      } catch (const des::ModelError& error) {
        stop(SimulationStatus::event_rejected, t, model_.event_name(event), error.what());
        return false;
      }
    }
    const std::optional<Label> label = controller_.decide();
    if (!label || !region) {
      stop(SimulationStatus::no_label, t, "",
           "no label is decided in closed-loop state " +
               controller_.closed_loop().state_label(controller_.state()));
      return false;
    }
    if (first)
      actuator_.start(*region, *label, t);
    else
      actuator_.switch_to(*region, *label, t);
    result_.switches.push_back({t, *region, *label});
    return true;
  }

  void stop(SimulationStatus status, double t, std::string event, std::string reason) {
    result_.status = status;
    result_.stop_time = t;
    result_.stop_event = std::move(event);
    result_.stop_reason = std::move(reason);
  }

  Sample sample(double t, const Vec2& x) const { return sample_state(scenario_, actuator_, t, x); }

  const FormationModel& model_;
  const Scenario& scenario_;
  Controller& controller_;
  const SimulationOptions& options_;
  Detector detector_;
  Actuator actuator_;
  SimulationResult result_;
};

std::string region_text(const PolarPartition& partition, std::optional<RegionId> region) {
  return region ? partition.region_name(*region) : "outside";
}

void put_number(std::ostream& out, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  out << text;
}

}  // namespace

Sample sample_state(const Scenario& scenario, const Actuator& actuator, double t, const Vec2& x) {
  Sample s;
  s.t = t;
  s.leader = scenario.leader_path.position(t);
  s.relative = x;
  // The desired position is the leader's less the leader's relative offset.
  s.follower = s.leader - scenario.leader + x;
  const PolarPoint polar = to_polar(x);
  s.r = polar.r;
  s.theta = polar.theta;
  s.region = scenario.partition.locate(x);
  s.label = actuator.label();
  s.u = actuator.control(x, t);
  s.follower_velocity = scenario.leader_path.velocity(t) + s.u;
  return s;
}

SimulationOptions simulation_options(const Scenario& scenario) {
  SimulationOptions options;
  options.duration = scenario.duration;
  options.dt = 1 / scenario.sample_rate;
  options.transition_time = scenario.transition_time;
  return options;
}

Rk4Step rk4_step(const PolarPartition& partition, const Actuator& actuator, const Vec2& x, double t,
                 double h, double tolerance, const Vec2& wind) {
  const RegionId region = actuator.region();
  // How far outside the region a point lies (m; negative inside), from the local
  // coordinates of the polar form that locate uses too.
  const auto depth = [&](const PolarPoint& p) {
    const std::array<double, 2> local = partition.local_coordinates_polar(region, p);
    const double arc = p.r * partition.sector_width();
    return std::max({(local[0] - 1) * partition.ring_width(), -local[0] * partition.ring_width(),
                     (local[1] - 1) * arc, -local[1] * arc});
  };
  Rk4Step step{rk4(actuator, x, t, h, wind), h, false, std::nullopt};
  if (partition.surely_in(region, step.x)) {
    step.region = region;
    return step;
  }
  const PolarPoint end = to_polar(step.x);
  step.region = partition.locate_polar(end);
  if (step.region == region) return step;
  step.crossed = true;
  // The RK4 end point moves continuously with the sub-step length, so the bracket
  // [inside, elsewhere] narrows onto the crossing. Its depth is smooth in the length
  // (but at corners), so regula falsi with the Illinois halving needs a few RK4 maps
  // where bisection to 2^-12 of the step needs twelve. Membership stays locate's: the
  // depth only places the next trial, kept a quarter tolerance off either end so each
  // trial cuts the bracket by that much at least.
  double inside = 0, outside = h;
  double depth_inside = std::min(depth(to_polar(x)), 0.0);
  double depth_outside = std::max(depth(end), 0.0);
  int last_moved = 0;  // -1: the inside end, +1: the outside end
  while (outside - inside > tolerance) {
    double trial = depth_outside > depth_inside
                       ? inside + (outside - inside) * (-depth_inside) / (depth_outside - depth_inside)
                       : 0.5 * (inside + outside);
    trial = std::clamp(trial, inside + 0.25 * tolerance, outside - 0.25 * tolerance);
    if (!(trial > inside && trial < outside)) break;
    const Vec2 point = rk4(actuator, x, t, trial, wind);
    const PolarPoint polar = to_polar(point);
    const std::optional<RegionId> where = partition.locate_polar(polar);
    if (where == region) {
      inside = trial;
      depth_inside = std::min(depth(polar), 0.0);
      if (last_moved == -1) depth_outside *= 0.5;
      last_moved = -1;
    } else {
      outside = trial;
      depth_outside = std::max(depth(polar), 0.0);
      if (last_moved == 1) depth_inside *= 0.5;
      last_moved = 1;
      step.length = trial;
      step.x = point;
      step.region = where;
    }
  }
  return step;
}

std::string_view status_name(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::completed: return "completed";
    case SimulationStatus::no_rank_at_start: return "no_rank_at_start";
    case SimulationStatus::event_rejected: return "event_rejected";
    case SimulationStatus::no_label: return "no_label";
  }
  throw std::invalid_argument("status_name: not a status");
}

void require_valid(const SimulationOptions& options) {
  if (!(options.duration > 0) || !std::isfinite(options.duration))
    throw std::invalid_argument("simulate: the duration must be positive and finite");
  if (!(options.dt > 0) || !std::isfinite(options.dt))
    throw std::invalid_argument("simulate: the time step must be positive and finite");
  if (!(options.crossing_tolerance > 0))
    throw std::invalid_argument("simulate: the crossing tolerance must be positive");
}

SimulationResult simulate(const FormationModel& model, Controller& controller, const Vec2& start,
                          const SimulationOptions& options) {
  require_valid(options);
  return Run(model, controller, options).run(start);
}

void write_simulation_csv(std::ostream& out, const PolarPartition& partition,
                          const SimulationResult& result) {
  out << "t,leader_x,leader_y,follower_x,follower_y,rel_x,rel_y,r,theta,region,label,u_x,u_y,"
         "vf_x,vf_y\n";
  for (const Sample& s : result.samples) {
    const double before[] = {s.t,
                             s.leader.x(),
                             s.leader.y(),
                             s.follower.x(),
                             s.follower.y(),
                             s.relative.x(),
                             s.relative.y(),
                             s.r,
                             s.theta};
    for (double value : before) {
      put_number(out, value);
      out << ',';
    }
    out << region_text(partition, s.region) << ',' << label_name(s.label);
    for (double value : {s.u.x(), s.u.y(), s.follower_velocity.x(), s.follower_velocity.y()}) {
      out << ',';
      put_number(out, value);
    }
    out << '\n';
  }
}

void write_simulation_json(std::ostream& out, const FormationModel& model,
                           const SimulationResult& result) {
  using json = nlohmann::ordered_json;
  const PolarPartition& partition = model.partition();
  json root;
  root["status"] = std::string(status_name(result.status));
  if (result.status == SimulationStatus::completed) {
    root["stop"] = nullptr;
  } else {
    root["stop"] = {
        {"t", result.stop_time}, {"event", result.stop_event}, {"reason", result.stop_reason}};
  }
  json samples = json::array();
  for (const Sample& s : result.samples)
    samples.push_back({{"t", s.t},
                       {"leader_x", s.leader.x()},
                       {"leader_y", s.leader.y()},
                       {"follower_x", s.follower.x()},
                       {"follower_y", s.follower.y()},
                       {"rel_x", s.relative.x()},
                       {"rel_y", s.relative.y()},
                       {"r", s.r},
                       {"theta", s.theta},
                       {"region", region_text(partition, s.region)},
                       {"label", std::string(label_name(s.label))},
                       {"u_x", s.u.x()},
                       {"u_y", s.u.y()},
                       {"vf_x", s.follower_velocity.x()},
                       {"vf_y", s.follower_velocity.y()}});
  root["samples"] = std::move(samples);
  json events = json::array();
  for (const TimedEvent& e : result.events)
    events.push_back({{"t", e.t}, {"event", model.event_name(e.event)}});
  root["events"] = std::move(events);
  json switches = json::array();
  for (const LabelSwitch& s : result.switches)
    switches.push_back({{"t", s.t},
                        {"region", partition.region_name(s.region)},
                        {"label", std::string(label_name(s.label))}});
  root["switches"] = std::move(switches);
  out << root.dump() << '\n';
}

}  // namespace abstraction
