// The sampled bisimulation check after Karimoddini et al., Theorems 1-3 and Corollary 3:
// keyed sample points per region and label integrated by the simulation's RK4 step under
// the actuator's field, exits read from the boundary functions, the observed moves
// compared with the abstraction by strong bisimulation, and closed-loop runs against
// bounds fixed before sampling; in real air also under constant winds of the bound and
// with a gust and noise realisation per closed-loop run. O(regions x labels x samples x
// steps per trajectory), spread over processes and threads by region and label.

#include "abstraction/verification/verifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <memory>

#include <nlohmann/json.hpp>

#include "abstraction/certification/exit_analysis.h"
#include "abstraction/control/actuator.h"
#include "abstraction/control/controller.h"
#include "abstraction/control/detector.h"
#include "abstraction/real_air/real_air.h"
#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/simulation/simulation.h"
#include "des/checks/bisimulation.h"
#include "des/support/byte_codec.h"
#include "des/support/constants.h"
#include "des/support/error.h"
#include "des/support/parallel_for.h"
#include "des/support/number_text.h"
#include "verification/sampling.h"
#include "verification/verify_codec.h"

namespace abstraction {

namespace {

using des::kPi;
// Destinations of a move: staying in the region and leaving the horizon.
constexpr std::int64_t kStay = -2;
constexpr std::int64_t kOut = -1;
// Keys of the closed-loop starts use this region, which no partition reaches.
constexpr RegionId kClosedLoopKey = 0xFFFFFFFFu;

struct Outcome {
  bool left = false;
  bool at_rest = false;
  double time = 0;
  Vec2 end = Vec2::Zero();
  std::array<bool, 4> edges{};  // the edges that count at the exit point
  std::optional<RegionId> beyond;
};

// Integrates from x until the trajectory leaves the actuator's region, comes to rest
// (once no vertex rotates), or reaches the horizon. With `radial_step` > 0 no step is
// longer than that times |x|: in ring 1 every sector meets at the origin, so the field
// changes on the scale of |x| there, and a longer step's stages would sample it across
// rays (the winds' check; the nominal one keeps its fixed step).
Outcome follow(const PolarPartition& partition, const Actuator& actuator, Vec2 x, double h,
               double horizon, double tolerance, double corner, double rest_speed,
               const Vec2& wind, double radial_step) {
  Outcome outcome;
  double t = 0;
  while (t < horizon) {
    double length = std::min(h, horizon - t);
    if (radial_step > 0) length = std::min(length, radial_step * x.norm());
    const Rk4Step step = rk4_step(partition, actuator, x, t, length, tolerance, wind);
    if (step.crossed) {
      outcome.left = true;
      outcome.time = t + step.length;
      outcome.end = step.x;
      outcome.beyond = step.region;
      const std::array<double, 4> values = boundary_values(partition, actuator.region(), step.x);
      for (std::size_t k = 0; k < 4; ++k) outcome.edges[k] = values[k] > -corner;
      return outcome;
    }
    const double moved = (step.x - x).norm();
    x = step.x;
    t += length;
    if (moved < rest_speed * length && !actuator.rotating(t)) {
      outcome.at_rest = true;
      break;
    }
  }
  outcome.time = t;
  outcome.end = x;
  return outcome;
}

std::string edge_list(const std::array<bool, 4>& edges) {
  std::string names;
  for (std::size_t k = 0; k < 4; ++k) {
    if (!edges[k]) continue;
    if (!names.empty()) names += " and ";
    names += edge_name(kEdges[k]);
  }
  return names.empty() ? "no edge" : names;
}

void add_destination(TaskResult& result, std::int64_t destination) {
  if (std::find(result.destinations.begin(), result.destinations.end(), destination) ==
      result.destinations.end())
    result.destinations.push_back(destination);
}

// A counterexample without the real-air fields, which the checks in real air set.
Counterexample example_of(Check check, RegionId region, Label label, std::uint64_t index,
                          const Vec2& initial, std::vector<std::string> trace,
                          std::string reason) {
  return {check, region, label, index, initial, std::move(trace), std::move(reason),
          std::nullopt, 0, std::nullopt, std::nullopt};
}

void add_violation(TaskResult& result, const VerifyOptions& options, Counterexample example) {
  ++result.violations;
  if (result.examples.size() < options.max_counterexamples)
    result.examples.push_back(std::move(example));
}

// The automaton of moves: an initial state with d_i_j into each region's decision
// state, each offered label to a rest state (staying) or to a moving state whose
// detections lead to the regions reached (or outside, by d_out).
des::Automaton move_automaton(const std::string& name, const PolarPartition& partition,
                              const std::vector<std::string>& detections,
                              const std::vector<std::array<std::vector<std::int64_t>, kNumLabels>>&
                                  destinations,
                              const std::vector<std::array<bool, kNumLabels>>& offered) {
  des::AutomatonBuilder builder(name);
  std::array<des::EventId, kNumLabels> label_event{};
  for (Label label : kLabels)
    label_event[static_cast<int>(label)] =
        builder.add_event({std::string(label_name(label)), des::Control::controllable});
  std::vector<des::EventId> detection_event;
  for (const std::string& event : detections)
    detection_event.push_back(builder.add_event({event, des::Control::uncontrollable}));
  const des::EventId out_event = builder.add_event({kOutsideEvent, des::Control::uncontrollable});
  const RegionId n = static_cast<RegionId>(partition.num_regions());
  const des::StateId initial = builder.add_states(n + 3);
  const des::StateId rest = initial + n + 1, outside = initial + n + 2;
  builder.add_initial(initial);
  for (RegionId id = 0; id < n; ++id) {
    const des::StateId decision = initial + 1 + id;
    builder.add_transition(initial, detection_event[id], decision);
    for (Label label : kLabels) {
      if (!offered[id][static_cast<int>(label)]) continue;
      des::StateId moving = des::kNoState;
      for (std::int64_t destination : destinations[id][static_cast<int>(label)]) {
        if (destination == kStay) {
          builder.add_transition(decision, label_event[static_cast<int>(label)], rest);
          continue;
        }
        if (moving == des::kNoState) {
          moving = builder.add_states(1);
          builder.add_transition(decision, label_event[static_cast<int>(label)], moving);
        }
        if (destination == kOut)
          builder.add_transition(moving, out_event, outside);
        else
          builder.add_transition(moving, detection_event[static_cast<std::size_t>(destination)],
                                 initial + 1 + static_cast<des::StateId>(destination));
      }
    }
  }
  return std::move(builder).build();
}

// The bound on |du/dt| under smoothing at radius r (docs/theory.md): a rotating vertex
// value turns by at most pi and changes its norm by at most the speed over the
// transition time; the weights move at most speed/dr in lambda_r and speed/(r dtheta)
// in lambda_theta, each against a coefficient of norm at most twice the speed.
double control_rate_bound(const PolarPartition& partition, double speed, double transition_time,
                          double r) {
  return speed * (1 + kPi) / transition_time +
         2 * speed * speed *
             (1 / partition.ring_width() + 1 / (r * partition.sector_width()));
}

// The checks of verify(), one member function each, over the tasks they share.
class Verifier {
 public:
  Verifier(const FormationModel& model, const VerifyOptions& options)
      : model_(model),
        partition_(model.partition()),
        tables_(model.scenario().tables),
        certification_(model.certification()),
        options_(options),
        n_(static_cast<RegionId>(partition_.num_regions())) {
    step_.bisection_fraction = 0x1.0p-12;
    for (RegionId id = 0; id < n_; ++id) detections_.push_back(detection_event(partition_, id));
    for (RegionId id = 0; id < n_; ++id)
      for (Label label : kLabels)
        if (certification_.available(id, label)) pairs_.emplace_back(id, label);
  }

  VerifyResult run(const des::Automaton* supervisor) {
    VerifyResult result;
    check_regions();
    check_bisimulation(result);
    if (options_.transitions && model_.scenario().transition_time > 0) check_transitions();
    const RealAir& air = model_.scenario().real_air;
    if (air.declared && air.disturbance_bound > 0 && options_.wind_directions > 0) check_winds();
    if (air.declared && options_.air_samples > 0) check_air();
    if (options_.closed_loop && supervisor) check_closed_loop(*supervisor);
    collect(result);
    name_empty_checks(result, supervisor);
    return result;
  }

 private:
  // The exit-time bound of `label` in region `id` when a wind of norm up to `wind` takes
  // that much off every normal velocity: exit_distance / (margin - wind).
  double bound_of(RegionId id, Label label, double wind) const {
    return exit_time_bound(partition_, id, label, certification_.at(id, label).margin - wind);
  }

  // Runs body(worker, k) on the threads for the tasks below `count` this process owns,
  // then gathers the others' results, so that every process ends with `tasks` as one
  // process alone fills it. Every process has the same model and options and so runs
  // the same checks, in the same order: their all-gathers pair up.
  template <class Body>
  void run_tasks(std::vector<TaskResult>& tasks, std::size_t count, const Body& body) const {
    const des::ProcessGroup& group = *options_.processes;
    tasks.assign(count, TaskResult{});
    const std::vector<std::size_t> mine = group.owned(count);
    des::parallel_for(mine.size(), options_.threads,
                      [&](unsigned worker, std::size_t j) { body(worker, mine[j]); });
    des::gather_owned(
        group, count, [&](des::ByteWriter& writer, std::size_t k) { put_task(writer, tasks[k]); },
        [&](des::ByteReader& reader, std::size_t k) { tasks[k] = read_task(reader); });
  }

  // What a trajectory of `label` from region `id` must do, and how long to follow it.
  // Under C0, `extra` (a rotation in progress) is followed by entry_invariant_horizon
  // crossing times instead of invariant_horizon: once the rotation has ended the flight
  // is one the region check samples.
  double horizon_of(RegionId id, Label label, double speed, double extra, double wind) const {
    const double crossing = region_extent(partition_, id) / speed;
    if (label == Label::C0)
      return extra > 0 ? extra + step_.entry_invariant_horizon * crossing
                       : step_.invariant_horizon * crossing;
    const double bound = bound_of(id, label, wind);
    return std::isfinite(bound) ? step_.cap_factor * bound + extra
                                : step_.uncertified_cap * crossing + extra;
  }

  std::int64_t destination_across(RegionId id, Edge edge) const {
    const std::optional<RegionId> next = partition_.neighbour(id, edge);
    return next ? static_cast<std::int64_t>(*next) : kOut;
  }

  Outcome follow_from(const Actuator& actuator, const Vec2& start, double h, double horizon,
                      double speed, const Vec2& wind = Vec2::Zero(),
                      double radial_step = 0) const {
    return follow(partition_, actuator, start, h, horizon, h * step_.bisection_fraction,
                  4 * speed * h * step_.bisection_fraction + 1e-12 * partition_.horizon(),
                  step_.rest_fraction * speed, wind, radial_step);
  }

  // Judges one trajectory; returns the destination it witnesses. Flown in a `wind` (of
  // norm W, direction `direction` of the grid), its time is measured against the bound
  // for margin - W.
  std::int64_t judge(TaskResult& task, Check check, RegionId id, Label label, std::uint64_t index,
                     const Vec2& start, const Outcome& outcome, double horizon,
                     std::vector<std::string> prefix,
                     const std::optional<Vec2>& wind = std::nullopt,
                     std::size_t direction = 0) const {
    std::vector<std::string> trace = std::move(prefix);
    trace.push_back(detections_[id]);
    trace.emplace_back(label_name(label));
    const std::optional<Edge> exit = exit_edge(label);
    const auto fail = [&](std::string reason) {
      if (outcome.left)
        trace.push_back(outcome.beyond ? detections_[*outcome.beyond] : kOutsideEvent);
      Counterexample example =
          example_of(check, id, label, index, start, std::move(trace), std::move(reason));
      example.wind = wind;
      example.wind_direction = direction;
      add_violation(task, options_, std::move(example));
    };
    if (!exit) {
      if (!outcome.left) return kStay;
      fail("left under C0 through " + edge_list(outcome.edges) + " after " +
           des::number_text(outcome.time) + " s");
      return outcome.beyond ? static_cast<std::int64_t>(*outcome.beyond) : kOut;
    }
    if (!outcome.left) {
      fail(outcome.at_rest ? "came to rest at (" + des::number_text(outcome.end.x()) + ", " +
                                 des::number_text(outcome.end.y()) + ") after " +
                                 des::number_text(outcome.time) + " s"
                           : "no exit within the cap of " + des::number_text(horizon) + " s");
      return kStay;
    }
    task.largest_exit_time = std::max(task.largest_exit_time, outcome.time);
    const double bound =
        bound_of(id, label, wind ? model_.scenario().real_air.disturbance_bound : 0);
    if (std::isfinite(bound)) task.largest_ratio = std::max(task.largest_ratio, outcome.time / bound);
    if (outcome.edges[static_cast<std::size_t>(*exit)]) return destination_across(id, *exit);
    fail("left through " + edge_list(outcome.edges) + " instead of " + edge_name(*exit));
    return outcome.beyond ? static_cast<std::int64_t>(*outcome.beyond) : kOut;
  }

  // Region level (check 1) and finite exit (check 2), one task per region and label.
  void check_regions() {
    run_tasks(region_tasks_, pairs_.size(), [&](unsigned, std::size_t task_index) {
      const auto [id, label] = pairs_[task_index];
      TaskResult& task = region_tasks_[task_index];
      const VertexTable& table = tables_.table(id, label);
      if (label != Label::C0) {
        for (const Equilibrium& e : equilibria(partition_, id, table))
          add_violation(task, options_,
                        example_of(Check::finite_exit, id, label, 0, e.point,
                                   {detections_[id], std::string(label_name(label))},
                                   "equilibrium at lambda = (" + des::number_text(e.lambda_r) + ", " +
                                       des::number_text(e.lambda_theta) +
                                       "): trajectories from it never leave"));
      }
      const double speed = std::max(table_speed(table), 1e-12 * model_.scenario().vertex_speed);
      const double h = region_size(partition_, id) / speed / step_.steps_per_region;
      const double horizon = horizon_of(id, label, speed, 0, 0);
      Actuator actuator(partition_, tables_, {0, false});
      actuator.start(id, label, 0);
      for (std::size_t k = 0; k < options_.samples; ++k) {
        const std::array<double, 2> local =
            sample_local(sample_key(options_.seed, id, label, k), k, options_.samples);
        const Vec2 start = local_point(partition_, id, local[0], local[1]);
        const Outcome outcome = follow_from(actuator, start, h, horizon, speed);
        ++task.trajectories;
        add_destination(task,
                        judge(task, Check::region, id, label, k, start, outcome, horizon, {}));
      }
    });
  }

  // The bisimulation of observed and abstract moves; the abstract ones are read from
  // the plant's moving states.
  void check_bisimulation(VerifyResult& result) const {
    const Abstraction& abstraction = model_.abstraction();
    const FormationEvents& events = model_.events();
    std::vector<std::array<std::vector<std::int64_t>, kNumLabels>> observed(n_), predicted(n_);
    std::vector<std::array<bool, kNumLabels>> offered(n_, std::array<bool, kNumLabels>{});
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const auto [id, label] = pairs_[k];
      offered[id][static_cast<int>(label)] = true;
      observed[id][static_cast<int>(label)] = region_tasks_[k].destinations;
      std::vector<std::int64_t>& expected = predicted[id][static_cast<int>(label)];
      if (label == Label::C0) {
        expected.push_back(kStay);
        continue;
      }
      const des::StateId moving = abstraction.layout.moving[id][static_cast<int>(label)];
      if (moving == des::kNoState) continue;
      for (const des::Transition& t : abstraction.plant.transitions_from(moving)) {
        if (const std::optional<RegionId> to = events.region_of(t.event))
          expected.push_back(*to);
        else if (t.event == events.outside())
          expected.push_back(kOut);
      }
    }
    const des::BisimulationVerdict verdict = des::bisimilar(
        move_automaton("observed", partition_, detections_, observed, offered),
        move_automaton("abstraction", partition_, detections_, predicted, offered));
    result.bisimilar = verdict.bisimilar;
    result.bisimulation = verdict.explanation;
    result.blocks = verdict.blocks;
  }

  // Smooth transitions (check 3): starts on each entry edge with the rotation from the
  // label that entered in progress.
  void check_transitions() {
    struct Entry {
      RegionId from;
      Label label;
      Edge edge;  // of the entered region
    };
    const double transition_time = model_.scenario().transition_time;
    std::vector<std::vector<Entry>> entries(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const RegionId id = pairs_[k].first;
      for (Edge edge : kEdges) {
        const std::optional<RegionId> from = partition_.neighbour(id, edge);
        if (!from) continue;
        for (Label before : kLabels) {
          const std::optional<Edge> exit = exit_edge(before);
          if (exit && certification_.available(*from, before) &&
              partition_.neighbour(*from, *exit) == id)
            entries[k].push_back({*from, before, edge});
        }
      }
    }
    run_tasks(transition_tasks_, pairs_.size(), [&](unsigned, std::size_t task_index) {
      const auto [id, label] = pairs_[task_index];
      const std::vector<Entry>& from = entries[task_index];
      if (from.empty()) return;
      TaskResult& task = transition_tasks_[task_index];
      Actuator actuator(partition_, tables_, {transition_time, true});
      for (std::size_t k = 0; k < options_.samples; ++k) {
        const Entry& entry = from[k % from.size()];
        const std::uint64_t key = sample_key(options_.seed, id, label, options_.samples + k);
        const double s = kEdgeOffset + (1 - 2 * kEdgeOffset) * unit_interval(key);
        std::array<double, 2> local{s, s};
        switch (entry.edge) {
          case Edge::r_plus: local[0] = 1 - kEntryOffset; break;
          case Edge::r_minus: local[0] = kEntryOffset; break;
          case Edge::theta_plus: local[1] = 1 - kEntryOffset; break;
          case Edge::theta_minus: local[1] = kEntryOffset; break;
        }
        const Vec2 start = local_point(partition_, id, local[0], local[1]);
        actuator.start(entry.from, entry.label, 0);
        actuator.switch_to(id, label, 0);
        const double speed =
            std::max({table_speed(tables_.table(id, label)),
                      table_speed(tables_.table(entry.from, entry.label)),
                      1e-12 * model_.scenario().vertex_speed});
        const double h = region_size(partition_, id) / speed / step_.steps_per_region;
        const double horizon = horizon_of(id, label, speed, transition_time, 0);
        const Outcome outcome = follow_from(actuator, start, h, horizon, speed);
        ++task.trajectories;
        judge(task, Check::transition, id, label, k, start, outcome, horizon,
              {detections_[entry.from], std::string(label_name(entry.label))});
      }
    });
  }

  // Region level under the worst constant winds (check 1 in real air): sample points
  // flown with the label's field plus a wind of norm W at each angle of
  // the grid, judged against exit_distance / (margin - W). A constant wind pushes every
  // normal velocity by its component along the normal, so the directions of the grid
  // come closest to the worst case the robust certificate is computed against.
  void check_winds() {
    const double bound = model_.scenario().real_air.disturbance_bound;
    const std::size_t directions = options_.wind_directions;
    run_tasks(wind_tasks_, pairs_.size(), [&](unsigned, std::size_t task_index) {
      const auto [id, label] = pairs_[task_index];
      TaskResult& task = wind_tasks_[task_index];
      // The step and the rest test follow the fastest the follower can move in the wind.
      const double speed = table_speed(tables_.table(id, label)) + bound;
      const double h = region_size(partition_, id) / speed / step_.steps_per_region;
      const double horizon = horizon_of(id, label, speed, 0, bound);
      // In ring 1 the step is as many per local arc r dtheta as elsewhere per region.
      const double radial_step = partition_.index(id).ring == 0
                                     ? partition_.sector_width() / speed / step_.steps_per_region
                                     : 0;
      Actuator actuator(partition_, tables_, {0, false});
      actuator.start(id, label, 0);
      // Each direction gets a stratified design of its share of the samples (corners
      // first), so the winds cost about one more pass of check 1 whatever their number.
      const std::size_t share = (options_.samples + directions - 1) / directions;
      for (std::size_t j = 0; j < directions; ++j) {
        const double angle = 2 * kPi * static_cast<double>(j) / static_cast<double>(directions);
        const Vec2 wind = bound * Vec2(std::cos(angle), std::sin(angle));
        for (std::size_t k = 0; k < share; ++k) {
          const std::array<double, 2> local =
              sample_local(sample_key(options_.seed, id, label, k), k, share);
          const Vec2 start = local_point(partition_, id, local[0], local[1]);
          const Outcome outcome =
              follow_from(actuator, start, h, horizon, speed, wind, radial_step);
          ++task.trajectories;
          judge(task, Check::region, id, label, k, start, outcome, horizon, {}, wind, j);
        }
      }
    });
  }

  // Region level as flown (check 1 in real air, with the detector): from stratified
  // starts, each label's field through the regulation lag, in a constant wind of the
  // bound (direction k mod K of the grid), sampled at the scenario's rate by the
  // hysteresis detector on noisy fixes, until it declares a region. The declaration must
  // be the predicted neighbour (none, for C0), within the cap on the time to cross the
  // exit distance and the band at the robust slack left by the wind. This is what the
  // band of the certificate is for, and the one region check the lag enters.
  void check_air() {
    const RealAir& air = model_.scenario().real_air;
    const double dt = 1 / model_.scenario().sample_rate;
    const std::size_t directions = options_.wind_directions;
    run_tasks(air_tasks_, pairs_.size(), [&](unsigned, std::size_t task_index) {
      // Named, not bound: the failure lambda below captures them.
      const RegionId id = pairs_[task_index].first;
      const Label label = pairs_[task_index].second;
      TaskResult& task = air_tasks_[task_index];
      const double speed =
          std::max(table_speed(tables_.table(id, label)), 1e-12 * model_.scenario().vertex_speed);
      const std::optional<Edge> exit = exit_edge(label);
      const double crossing = region_extent(partition_, id) / speed;
      double horizon = step_.invariant_horizon * crossing;
      if (exit) {
        const double slack = certification_.max_disturbance(id, label) - air.disturbance_bound;
        horizon = slack > 0 ? step_.cap_factor *
                                      (exit_distance(partition_, id, *exit) + air.band()) / slack +
                                  5 * air.regulation_lag
                            : step_.uncertified_cap * crossing;
      }
      Actuator actuator(partition_, tables_, {0, false});
      actuator.start(id, label, 0);
      for (std::size_t k = 0; k < options_.air_samples; ++k) {
        const std::array<double, 2> local = sample_local(
            sample_key(options_.seed, id, label, 2 * options_.samples + k), k, options_.air_samples);
        const Vec2 start = local_point(partition_, id, local[0], local[1]);
        const std::size_t direction = directions > 0 ? k % directions : 0;
        WindRealisation still;
        still.type = WindRealisation::Type::constant;
        if (directions > 0) {
          const double angle =
              2 * kPi * static_cast<double>(direction) / static_cast<double>(directions);
          still.velocity = air.disturbance_bound * Vec2(std::cos(angle), std::sin(angle));
        }
        const Wind wind(still, air.disturbance_bound, horizon);
        const std::uint64_t noise_seed =
            sample_key(options_.seed, id, label, 2 * options_.samples + options_.air_samples + k);
        des::SplitMix64 noise(noise_seed);
        HysteresisDetector detector(partition_, air.hysteresis);
        detector.start(start);
        FlightState state{start, actuator.control(start, 0)};
        double t = 0;
        bool declared = false;
        // Under C0 a flight settles; once it could not reach a declaration even moving
        // on for the rest of the horizon at its rate of the last kWatch steps, it stops.
        // A declaration needs the true position past the edge, or within N - H of it.
        constexpr long long kWatch = 64;
        const double reach = std::max(0.0, air.position_noise - air.hysteresis);
        Vec2 watched = start;
        for (long long step = 0; t < horizon; ++step) {
          state = flight_step(actuator, wind, state, t, dt, air.regulation_lag);
          t = static_cast<double>(step + 1) * dt;
          if (detector.update(state.x + uniform_in_disc(noise, air.position_noise))) {
            declared = true;
            break;
          }
          if (exit || (step + 1) % kWatch != 0) continue;
          const double travel = (state.x - watched).norm() * (horizon - t) / (kWatch * dt);
          if (travel < depth_inside(partition_, id, state.x) - reach) break;
          watched = state.x;
        }
        ++task.trajectories;
        const std::optional<RegionId> seen = detector.believed();
        const auto fail = [&](std::string reason) {
          std::vector<std::string> trace{detections_[id], std::string(label_name(label))};
          if (declared) trace.push_back(seen ? detections_[*seen] : kOutsideEvent);
          Counterexample example = example_of(Check::air, id, label, k, start, std::move(trace),
                                              std::move(reason));
          example.wind = still.velocity;
          example.wind_direction = direction;
          example.noise_seed = noise_seed;
          add_violation(task, options_, std::move(example));
        };
        const std::string when = " after " + des::number_text(t) + " s";
        if (!exit) {
          if (declared)
            fail("declared " + (seen ? partition_.region_name(*seen) : std::string("outside")) +
                 " under C0" + when);
          continue;
        }
        if (!declared) {
          fail("no region declared within the cap of " + des::number_text(horizon) + " s");
          continue;
        }
        task.largest_exit_time = std::max(task.largest_exit_time, t);
        const std::optional<RegionId> predicted = partition_.neighbour(id, *exit);
        if (seen != predicted)
          fail("declared " + (seen ? partition_.region_name(*seen) : std::string("outside")) +
               " instead of " +
               (predicted ? partition_.region_name(*predicted) : std::string("outside")) + when);
      }
    });
  }

  // The events and labels of a run, interleaved in time.
  std::vector<std::string> run_trace(const SimulationResult& outcome) const {
    std::vector<std::string> trace;
    std::size_t e = 0;
    for (const LabelSwitch& s : outcome.switches) {
      while (e < outcome.events.size() && outcome.events[e].t <= s.t)
        trace.push_back(model_.event_name(outcome.events[e++].event));
      trace.emplace_back(label_name(s.label));
    }
    for (; e < outcome.events.size(); ++e) trace.push_back(model_.event_name(outcome.events[e].event));
    return trace;
  }

  // Closed loop (check 4): keyed starts over the whole horizon disc, each run against
  // its reach bound, the forbidden regions, the formation and the control-rate bound.
  void check_closed_loop(const des::Automaton& supervisor) {
    const auto policy = std::make_shared<const ControlPolicy>(model_.plant(), supervisor);
    Controller planner(policy);
    const std::vector<double> reach_bound = reach_bounds(model_, planner);
    double speed = 0;
    for (RegionId id = 0; id < n_; ++id)
      for (Label label : kLabels) speed = std::max(speed, table_speed(tables_.table(id, label)));
    const SimulationOptions base = simulation_options(model_.scenario());
    const bool real_air = model_.scenario().real_air.declared;
    std::vector<std::optional<Controller>> controllers(options_.threads);
    run_tasks(loop_tasks_, options_.samples, [&](unsigned worker, std::size_t k) {
      TaskResult& task = loop_tasks_[k];
      const std::uint64_t key = sample_key(options_.seed, kClosedLoopKey, Label::C0, k);
      const Vec2 initial = disc_start(partition_, key);
      const std::optional<RegionId> start = partition_.locate(initial);
      if (!start || !std::isfinite(reach_bound[*start])) return;
      if (!controllers[worker]) controllers[worker].emplace(policy);
      SimulationOptions sim = base;
      sim.duration = run_duration(sim.duration, sim.transition_time, reach_bound[*start]);
      if (real_air) {
        // Each run its own gusts and noise, keyed past the starts' indices as the
        // transition starts are, so a run is one seed pair away from des run.
        sim.realisation_seed =
            sample_key(options_.seed, kClosedLoopKey, Label::C0, options_.samples + k);
        sim.noise_seed =
            sample_key(options_.seed, kClosedLoopKey, Label::C0, 2 * options_.samples + k);
      }
      const SimulationResult outcome = simulate(model_, *controllers[worker], initial, sim);
      task.ran = true;
      task.reach_bound = reach_bound[*start];
      judge_run(task, k, *start, initial, outcome, sim, speed);
    });
  }

  void judge_run(TaskResult& task, std::size_t k, RegionId start, const Vec2& initial,
                 const SimulationResult& outcome, const SimulationOptions& sim,
                 double speed) const {
    const Label first = outcome.switches.empty() ? Label::C0 : outcome.switches.front().label;
    const auto fail = [&](std::string reason) {
      Counterexample example = example_of(Check::closed_loop, start, first, k, initial,
                                          run_trace(outcome), std::move(reason));
      example.realisation_seed = sim.realisation_seed;
      example.noise_seed = sim.noise_seed;
      add_violation(task, options_, std::move(example));
    };
    if (outcome.status != SimulationStatus::completed) {
      fail(std::string(status_name(outcome.status)) + " at " + des::number_text(outcome.stop_time) +
           " s: " + outcome.stop_reason);
      return;
    }
    const FormationReach reach = formation_reach(model_, outcome);
    task.reach = reach.time.value_or(0);
    if (!(reach.time && *reach.time <= task.reach_bound * (1 + 1e-9) + 1e-9))
      fail(reach.time ? "reached the target ring after " + des::number_text(*reach.time) +
                            " s, beyond the bound of " + des::number_text(task.reach_bound) + " s"
                      : "never settled in the target ring (bound " +
                            des::number_text(task.reach_bound) + " s)");
    for (const Sample& s : outcome.samples)
      if (s.region && model_.forbidden(*s.region)) {
        fail("entered the forbidden region " + partition_.region_name(*s.region) + " at " +
             des::number_text(s.t) + " s");
        break;
      }
    if (reach.left_at) fail("left the target ring at " + des::number_text(*reach.left_at) + " s");
    if (!sim.smoothing || !(sim.transition_time > 0)) return;
    for (std::size_t i = 0; i + 1 < outcome.samples.size(); ++i) {
      const Sample& a = outcome.samples[i];
      const Sample& b = outcome.samples[i + 1];
      const double change = (b.u - a.u).norm();
      task.largest_step = std::max(task.largest_step, change);
      // Within one sample period |x| moves by at most speed x dt from either end.
      const double r_low = 0.5 * (a.r + b.r - speed * sim.dt);
      if (!(r_low > 0)) continue;
      const double bound =
          sim.dt * control_rate_bound(partition_, speed, sim.transition_time, r_low);
      task.largest_step_ratio = std::max(task.largest_step_ratio, change / bound);
      if (change > bound) {
        fail("control step of " + des::number_text(change) + " m/s at " + des::number_text(a.t) +
             " s exceeds its bound of " + des::number_text(bound) + " m/s");
        break;
      }
    }
  }

  // The per-label summaries, totals and counterexamples of every task, in a fixed order.
  void collect(VerifyResult& result) {
    result.step = step_;
    for (Label label : kLabels)
      result.labels[static_cast<int>(label)].worst_margin =
          std::numeric_limits<double>::quiet_NaN();
    const auto merge = [&](TaskResult& task) {
      result.violations += task.violations;
      for (Counterexample& example : task.examples)
        result.counterexamples.push_back(std::move(example));
    };
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const auto [id, label] = pairs_[k];
      LabelSummary& summary = result.labels[static_cast<int>(label)];
      const double margin = certification_.at(id, label).margin;
      ++summary.regions;
      summary.trajectories += region_tasks_[k].trajectories;
      summary.worst_margin =
          std::isnan(summary.worst_margin) ? margin : std::min(summary.worst_margin, margin);
      if (label != Label::C0)
        summary.largest_bound =
            std::max(summary.largest_bound, exit_time_bound(partition_, id, label, margin));
      summary.largest_exit_time =
          std::max(summary.largest_exit_time, region_tasks_[k].largest_exit_time);
      summary.largest_bound_ratio =
          std::max(summary.largest_bound_ratio, region_tasks_[k].largest_ratio);
      result.region_trajectories += region_tasks_[k].trajectories;
      if (label != Label::C0) ++result.equilibria_checked;
      merge(region_tasks_[k]);
    }
    for (TaskResult& task : transition_tasks_) {
      result.transition_trajectories += task.trajectories;
      merge(task);
    }
    for (TaskResult& task : wind_tasks_) {
      result.wind_trajectories += task.trajectories;
      result.largest_wind_bound_ratio =
          std::max(result.largest_wind_bound_ratio, task.largest_ratio);
      merge(task);
    }
    for (TaskResult& task : air_tasks_) {
      result.air_trajectories += task.trajectories;
      merge(task);
    }
    for (TaskResult& task : loop_tasks_) {
      if (!task.ran) {
        ++result.closed_loop_skipped;
        continue;
      }
      ++result.closed_loop_runs;
      result.largest_control_step = std::max(result.largest_control_step, task.largest_step);
      result.largest_step_ratio = std::max(result.largest_step_ratio, task.largest_step_ratio);
      result.largest_reach_time = std::max(result.largest_reach_time, task.reach);
      result.largest_reach_bound = std::max(result.largest_reach_bound, task.reach_bound);
      merge(task);
    }
    std::sort(result.counterexamples.begin(), result.counterexamples.end(),
              [](const Counterexample& a, const Counterexample& b) {
                const bool a_wind = a.wind.has_value(), b_wind = b.wind.has_value();
                return std::tie(a.check, a.region, a.label, a_wind, a.wind_direction, a.index) <
                       std::tie(b.check, b.region, b.label, b_wind, b.wind_direction, b.index);
              });
  }

  // Each check that ran and sampled nothing, with the reason. Without a certified label
  // every region-level check is empty for that one reason, named once.
  void name_empty_checks(VerifyResult& result, const des::Automaton* supervisor) const {
    const auto empty = [&](Check check, std::string reason) {
      result.empty_checks.push_back({check, std::move(reason)});
    };
    if (pairs_.empty()) {
      empty(Check::region, "no region has a certified label (certification removed every label)");
    } else {
      if (!transition_tasks_.empty() && result.transition_trajectories == 0)
        empty(Check::transition, "no certified exit leads into a region with a certified label");
      if (!air_tasks_.empty() && result.air_trajectories == 0)
        empty(Check::air, "no flight through the detector could be started");
    }
    if (options_.closed_loop && supervisor && result.closed_loop_runs == 0)
      empty(Check::closed_loop,
            supervisor->num_states() == 0
                ? "the supervisor is empty"
                : "no admitted start: all " + std::to_string(result.closed_loop_skipped) +
                      " keyed starts lie outside the partition, in a forbidden region or where "
                      "the supervisor cannot reach the target");
  }

  const FormationModel& model_;
  const PolarPartition& partition_;
  const ControlTables& tables_;
  const Certification& certification_;
  const VerifyOptions& options_;
  const RegionId n_;
  StepControl step_;
  std::vector<std::string> detections_;
  std::vector<std::pair<RegionId, Label>> pairs_;
  std::vector<TaskResult> region_tasks_, transition_tasks_, wind_tasks_, air_tasks_, loop_tasks_;
};

}  // namespace

VerifyResult verify(const FormationModel& model, const des::Automaton* supervisor,
                    const VerifyOptions& options) {
  if (options.samples == 0) throw des::InputError("samples", "", "must be positive");
  if (options.threads == 0) throw des::InputError("threads", "", "must be positive");
  if (!options.processes) throw std::invalid_argument("verify: no process group");
  return Verifier(model, options).run(supervisor);
}

bool same_region_checks(const FormationModel& a, const FormationModel& b) {
  const Scenario& x = a.scenario();
  const Scenario& y = b.scenario();
  if (x.real_air.declared || y.real_air.declared || !a.certified() || !b.certified()) return false;
  if (x.partition.horizon() != y.partition.horizon() || x.partition.nr() != y.partition.nr() ||
      x.partition.ntheta() != y.partition.ntheta() || x.vertex_speed != y.vertex_speed ||
      x.transition_time != y.transition_time)
    return false;
  const Certification& p = a.certification();
  const Certification& q = b.certification();
  // A label structurally excluded has a NaN margin in both.
  const auto same = [](double u, double v) { return u == v || (std::isnan(u) && std::isnan(v)); };
  for (RegionId id = 0; id < x.partition.num_regions(); ++id)
    for (const Label label : kLabels)
      if (x.tables.table(id, label) != y.tables.table(id, label) || p.available(id, label) != q.available(id, label) ||
          !same(p.margin(id, label), q.margin(id, label)))
        return false;
  return true;
}

}  // namespace abstraction
