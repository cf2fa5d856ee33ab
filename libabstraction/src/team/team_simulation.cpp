// The team's closed-loop flight, see abstraction/team/team_simulation.h: crossings in time
// order across the followers, one controller deciding between them.

#include "abstraction/team/team_simulation.h"

#include <cmath>
#include <stdexcept>

#include "abstraction/control/detector.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"

namespace abstraction {

namespace {

class TeamRun {
 public:
  TeamRun(const TeamModel& model, const TeamSupervision& supervision, const SimulationOptions& options,
          const PlannedStart* planned)
      : model_(model), options_(options), controller_(make_team_controller(model, supervision, planned)) {
    for (std::size_t i = 0; i < model.size(); ++i) {
      const FormationModel& m = model.follower(i).model;
      detectors_.emplace_back(m);
      actuators_.emplace_back(m.partition(), m.scenario().tables,
                              ActuatorOptions{options.transition_time, options.smoothing});
    }
    result_.followers.resize(model.size());
    x_.resize(model.size());
    region_.resize(model.size());
    deciding_.assign(model.size(), 0);
    flying_.assign(model.size(), 0);
  }

  TeamSimulationResult run(const std::vector<Vec2>& starts) {
    const std::size_t n = model_.size();
    x_ = starts;
    for (std::size_t i = 0; i < n; ++i) {
      region_[i] = detectors_[i].locate(x_[i]);
      if (!region_[i] || !controller_->admit(i, *region_[i])) {
        const std::string why = controller_->refusal();
        stop(SimulationStatus::no_rank_at_start, 0,
             "the supervisor does not admit " + model_.follower(i).name + "'s start in " +
                 (region_[i] ? model_.follower(i).model.partition().region_name(*region_[i]) : "no region") +
                 " with the followers before it" + (why.empty() ? "" : ": " + why));
        return finish();
      }
      log(0, i, model_.start_event(i, *region_[i]));
    }
    for (std::size_t i = 0; i < n; ++i)
      if (!enter(i, 0)) return finish();
    result_.initial_rank = controller_->rank();
    result_.abstract_steps = 0;
    if (!result_.initial_rank) {
      stop(SimulationStatus::no_rank_at_start, 0,
           "the joint start " + controller_->state_text() + " has no rank: the supervisor cannot force the formation from it");
      return finish();
    }
    if (!settle(0)) return finish();

    const long long steps = std::llround(options_.duration / options_.dt);
    for (std::size_t i = 0; i < n; ++i) result_.followers[i].samples.reserve(static_cast<std::size_t>(steps) + 1);
    std::vector<Rk4Step> step(n);
    for (long long k = 0;; ++k) {
      if (k % 1024 == 0) des::throw_if_stop_requested();
      double t = static_cast<double>(k) * options_.dt;
      record(t);
      if (k == steps) break;
      const double end = static_cast<double>(k + 1) * options_.dt;
      while (t < end) {
        std::optional<std::size_t> first;
        for (std::size_t i = 0; i < n; ++i) {
          step[i] = fly(i, t, end - t);
          if (step[i].crossed && (!first || step[i].length < step[*first].length)) first = i;
        }
        if (!first) {
          for (std::size_t i = 0; i < n; ++i) x_[i] = step[i].x;
          break;
        }
        // Everyone flies to the earliest crossing; one that crosses on the way as well
        // (within the bracket's tolerance) enters at the same instant, in file order.
        const double h = step[*first].length;
        for (std::size_t i = 0; i < n; ++i)
          if (i != *first) step[i] = fly(i, t, h);
        t += h;
        for (std::size_t i = 0; i < n; ++i) {
          x_[i] = step[i].x;
          if (!step[i].crossed) continue;
          region_[i] = step[i].region;
          if (!enter(i, t)) return finish();
        }
        if (!settle(t)) return finish();
      }
    }
    return finish();
  }

 private:
  Rk4Step fly(std::size_t i, double t, double h) const {
    return rk4_step(model_.follower(i).model.partition(), actuators_[i], x_[i], t, h,
                    options_.crossing_tolerance);
  }

  // Follower i's detections on entering its region; it then awaits a label.
  bool enter(std::size_t i, double t) {
    SimulationResult& mine = result_.followers[i];
    mine.declarations.push_back({t, region_[i]});
    for (const des::EventId event : detectors_[i].events(region_[i])) {
      mine.events.push_back({t, event});
      log(t, i, event);
      try {
        controller_->observe(i, event);
      } catch (const des::ModelError& error) {
        stop(SimulationStatus::event_rejected, t, error.what());
        return false;
      }
    }
    deciding_[i] = 1;
    return true;
  }

  // Takes every decision due at t, then makes the followers still without a label hold
  // under C0 where they are.
  bool settle(double t) {
    while (const std::optional<TeamController::Decision> decision = controller_->decide()) {
      apply(decision->follower, decision->label, t);
      log(t, decision->follower, FormationEvents::label(decision->label));
    }
    for (std::size_t i = 0; i < model_.size(); ++i) {
      if (!deciding_[i] || (flying_[i] && actuators_[i].label() == Label::C0 &&
                            actuators_[i].region() == *region_[i]))
        continue;
      const TeamFollower& f = model_.follower(i);
      if (!region_[i] || f.layout.hold[*region_[i]] == des::kNoState) {
        stop(SimulationStatus::no_label, t,
             f.name + " must wait in " + (region_[i] ? f.model.partition().region_name(*region_[i]) : "no region") +
                 ", where C0 is not offered, in joint state " + controller_->state_text());
        return false;
      }
      hold(i, t);
    }
    return true;
  }

  void apply(std::size_t i, Label label, double t) {
    actuate(i, label, t);
    // A label ends the wait; C0 in the target ring is the formation's hold.
    deciding_[i] = 0;
    result_.followers[i].switches.push_back({t, *region_[i], label});
  }

  // Waiting is no decision: it is logged apart, so that a wait in the target ring is
  // not taken for the formation's C0.
  void hold(std::size_t i, double t) {
    actuate(i, Label::C0, t);
    result_.waits.push_back({t, i, *region_[i]});
  }

  void actuate(std::size_t i, Label label, double t) {
    if (flying_[i])
      actuators_[i].switch_to(*region_[i], label, t);
    else
      actuators_[i].start(*region_[i], label, t);
    flying_[i] = 1;
  }

  void record(double t) {
    const std::size_t n = model_.size();
    for (std::size_t i = 0; i < n; ++i)
      result_.followers[i].samples.push_back(
          sample_state(model_.follower(i).model.scenario(), actuators_[i], t, x_[i]));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double d = ((model_.follower(i).offset + x_[i]) - (model_.follower(j).offset + x_[j])).norm();
        if (d < result_.min_separation) {
          result_.min_separation = d;
          result_.min_separation_time = t;
          result_.closest_first = i;
          result_.closest_second = j;
        }
      }
  }

  void log(double t, std::size_t i, des::EventId event) {
    result_.trace.push_back({t, i, model_.follower(i).plant.alphabet()[event].name});
    if (result_.initial_rank) ++result_.abstract_steps;
  }

  void stop(SimulationStatus status, double t, std::string reason) {
    result_.status = status;
    result_.stop_time = t;
    result_.stop_reason = std::move(reason);
  }

  TeamSimulationResult finish() {
    for (SimulationResult& mine : result_.followers) {
      mine.status = result_.status;
      mine.stop_time = result_.stop_time;
      mine.stop_reason = result_.stop_reason;
    }
    return std::move(result_);
  }

  const TeamModel& model_;
  const SimulationOptions& options_;
  std::unique_ptr<TeamController> controller_;
  std::vector<Detector> detectors_;
  std::vector<Actuator> actuators_;
  std::vector<Vec2> x_;
  std::vector<std::optional<RegionId>> region_;
  std::vector<std::uint8_t> deciding_;  // detected into its region, no label decided since
  std::vector<std::uint8_t> flying_;    // its actuator has started
  TeamSimulationResult result_;
};

}  // namespace

TeamSimulationResult simulate_team(const TeamModel& model, const TeamSupervision& supervision,
                                   const std::vector<Vec2>& starts, const SimulationOptions& options,
                                   const PlannedStart* planned) {
  require_valid(options);
  if (starts.size() != model.size())
    throw std::invalid_argument("simulate_team: one start per follower is needed");
  require_nominal_team(model.scenario(), "flown");
  return TeamRun(model, supervision, options, planned).run(starts);
}

}  // namespace abstraction
