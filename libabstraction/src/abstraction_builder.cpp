// The finite abstraction of the polar partition (Karimoddini et al., Sections II-III):
// forbidden and obstacle regions, plant, specification and the Fig. 3 supervisor.
// O(regions): one pass sizes the plant, a second writes its CSR rows in place while
// another thread names the events.

#include "abstraction/abstraction_builder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <optional>
#include <thread>

#include "des/error.h"
#include "platform/large_array.h"
#include "des/trim.h"

namespace abstraction {

namespace {

// Writes "i_j", the paper's 1-based ring i and sector j, at `out` (room for 23 bytes) and
// returns its end. Formatted in place: the plant names one detection event per region,
// 10^6 and more of them.
char* write_suffix(char* out, const PolarPartition& partition, RegionId id) {
  const RegionIndex at = partition.index(id);
  out = std::to_chars(out, out + 11, at.ring + 1).ptr;
  *out++ = '_';
  return std::to_chars(out, out + 11, at.sector + 1).ptr;
}

std::string region_suffix(const PolarPartition& partition, RegionId id) {
  char text[24];
  return std::string(text, write_suffix(text, partition, id));
}

// Runs `task` on its own thread when `background`, else at once; wait() rethrows what
// it threw. Joined on destruction too, so that an exception on the caller's side does
// not leave the thread running over the caller's locals.
class BackgroundTask {
 public:
  template <class Task>
  BackgroundTask(Task& task, bool background) {
    auto guarded = [this, &task] {
      try {
        task();
      } catch (...) {
        error_ = std::current_exception();
      }
    };
    if (background)
      thread_ = std::thread(guarded);
    else
      guarded();
  }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;
  ~BackgroundTask() {
    if (thread_.joinable()) thread_.join();
  }
  void wait() {
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::thread thread_;
  std::exception_ptr error_;
};

// Below this many regions the events are named faster than a thread starts.
constexpr std::size_t kRegionsForThread = std::size_t{1} << 15;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// Distance from p to the part of the ray along the unit `direction` between radii r0, r1.
double distance_to_ray(const Vec2& p, const Vec2& direction, double r0, double r1) {
  const double t = std::clamp(p.dot(direction), r0, r1);
  return (p - t * direction).norm();
}

// When p's angle lies in the sector, the nearest point is on the radius through p, since
// every point of the sector has radius in [r0, r1]. Otherwise it is on one of the two
// rays: on an arc, distance falls as the angle nears p's, so an arc's nearest point to p
// is one of its ends.
double sector_distance(const Vec2& p, const PolarPoint& polar, double r0, double r1,
                       double a, double b, const Vec2& ray_a, const Vec2& ray_b) {
  if (polar.theta >= a && polar.theta <= b) return std::max({r0 - polar.r, polar.r - r1, 0.0});
  return std::min(distance_to_ray(p, ray_a, r0, r1), distance_to_ray(p, ray_b, r0, r1));
}

}  // namespace

std::string detection_event(const PolarPartition& partition, RegionId id) {
  char text[26] = {'d', '_'};
  return std::string(text, write_suffix(text + 2, partition, id));
}

double region_distance(const PolarPartition& partition, RegionId id, const Vec2& point) {
  const RegionIndex at = partition.index(id);
  const double a = partition.angle(at.sector), b = partition.angle(at.sector + 1);
  return sector_distance(point, to_polar(point), partition.radius(at.ring),
                         partition.radius(at.ring + 1), a, b, unit(a), unit(b));
}

std::vector<std::uint8_t> forbidden_regions(const PolarPartition& partition, const Vec2& leader,
                                            double safety_radius) {
  const int sectors = partition.num_sectors();
  std::vector<Vec2> rays(static_cast<std::size_t>(sectors) + 1);
  for (int k = 0; k <= sectors; ++k) rays[k] = unit(partition.angle(k));
  const PolarPoint polar = to_polar(leader);
  std::vector<std::uint8_t> forbidden(partition.num_regions(), 0);
  for (int ring = 0; ring < partition.num_rings(); ++ring) {
    const double r0 = partition.radius(ring), r1 = partition.radius(ring + 1);
    for (int sector = 0; sector < sectors; ++sector) {
      const double d = sector_distance(leader, polar, r0, r1, partition.angle(sector),
                                       partition.angle(sector + 1), rays[sector],
                                       rays[sector + 1]);
      if (d <= safety_radius) forbidden[partition.id({ring, sector})] = 1;
    }
  }
  return forbidden;
}

std::vector<std::uint8_t> obstacle_regions(const PolarPartition& partition,
                                           const std::vector<std::uint8_t>& forbidden) {
  const std::size_t sectors = static_cast<std::size_t>(partition.num_sectors());
  std::vector<std::uint8_t> obstacle(partition.num_regions(), 0);
  for (std::size_t id = sectors; id < obstacle.size(); ++id)
    obstacle[id] = !forbidden[id] && forbidden[id - sectors];
  return obstacle;
}

Abstraction build_abstraction(const PolarPartition& partition, const Certification& certification,
                              const std::vector<std::uint8_t>& forbidden,
                              const AbstractionOptions& options) {
  const std::size_t n = partition.num_regions();
  if (certification.num_regions() != n || forbidden.size() != n)
    throw des::ModelError("abstraction: the certification and the forbidden regions must cover "
                          "the partition's " + std::to_string(n) + " regions");
  if (options.target_ring < 0 || options.target_ring >= partition.num_rings())
    throw des::ModelError("abstraction: target ring " + std::to_string(options.target_ring) +
                          " is not one of the partition's rings 0.." +
                          std::to_string(partition.num_rings() - 1));
  // Each region has at most a decision, an after-Ob, a hold and four moving states.
  if (n > (static_cast<std::size_t>(des::kNoState) - 8) / (kNumLabels + 2))
    throw des::ResourceLimit("abstraction: " + std::to_string(n) +
                             " regions exceed the 32-bit state ids");

  Abstraction result;
  result.forbidden = forbidden;
  result.obstacle = obstacle_regions(partition, forbidden);
  result.target.assign(n, 0);
  bool reachable_target = false;
  for (int sector = 0; sector < partition.num_sectors(); ++sector) {
    const RegionId id = partition.id({options.target_ring, sector});
    result.target[id] = 1;
    reachable_target |= !forbidden[id];
  }
  if (!reachable_target)
    throw des::ModelError(
        "the leader's safety disc covers the whole target ring: formation impossible");

  // Event ids: the labels in kLabels order, then d_i_j by region id, then d_out and Ob, so
  // that each row below comes out sorted by event. The ids are known without the names,
  // so for large partitions another thread names the events (one per region) while this
  // one writes the rows.
  const des::EventId first_detection = kNumLabels;
  const des::EventId out_event = static_cast<des::EventId>(kNumLabels + n);
  const des::EventId ob_event = out_event + 1;
  des::Alphabet alphabet, spec_alphabet;
  auto make_alphabets = [&] {
    std::vector<des::Event> events;
    des::reserve_large(events, n + kNumLabels + 2);
    for (Label label : kLabels)
      events.push_back({std::string(label_name(label)), des::Control::controllable});
    for (RegionId id = 0; id < n; ++id)
      events.push_back({detection_event(partition, id), des::Control::uncontrollable});
    events.push_back({kOutsideEvent, des::Control::uncontrollable});
    events.push_back({kObstacleEvent, des::Control::uncontrollable});
    alphabet = des::Alphabet(std::move(events));
    spec_alphabet = alphabet;
  };
  BackgroundTask alphabets(make_alphabets, n >= kRegionsForThread);
  auto label_event = [](Label label) { return static_cast<des::EventId>(label); };
  auto bit = [](Label label) { return static_cast<std::uint8_t>(1u << static_cast<int>(label)); };

  // Sizing: the labels each region offers, and from them the length of every array, so
  // that the rows are written in place. D_i_j offers the labels itself, or Ob and A_i_j
  // offers them; the other states of a region (A, H, M) and the outside follow all the
  // D states, numbered in region order.
  std::vector<std::uint8_t> offers(n, 0);
  std::uint64_t from_initial = 0, decision_transitions = 0, extra_transitions = 0;
  std::size_t extra_states = 0;
  bool leaves = false;  // some region offers an exit across the horizon
  for (RegionId id = 0; id < n; ++id) {
    const int ring = static_cast<int>(id) / partition.num_sectors();
    int count = 0;
    for (Label label : kLabels)
      if (certification.available(id, label) && !(label == Label::Cr_minus && ring == 0)) {
        offers[id] |= bit(label);
        ++count;
      }
    const bool hold = offers[id] & bit(Label::C0);
    const bool obstacle = result.obstacle[id];
    from_initial += !forbidden[id];
    decision_transitions += obstacle ? 1 : count;
    extra_transitions += (obstacle ? count : 0) + count - hold;
    extra_states += obstacle + count;
    leaves |= ring + 1 == partition.num_rings() && (offers[id] & bit(Label::Cr_plus));
  }
  const std::size_t num_states = 1 + n + extra_states + leaves;
  const std::uint64_t main_transitions = from_initial + decision_transitions;

  std::vector<std::uint64_t> offsets;
  std::vector<des::Transition> transitions;
  std::vector<std::uint8_t> marked;
  des::reserve_large(offsets, num_states + 1);
  des::reserve_large(transitions, main_transitions + extra_transitions);
  des::reserve_large(marked, num_states);
  offsets.resize(num_states + 1, 0);
  transitions.resize(main_transitions + extra_transitions);
  marked.resize(num_states, 0);
  std::vector<std::string> names(options.state_names ? num_states : 0);

  PlantLayout& layout = result.layout;
  layout.initial = 0;
  for (std::vector<des::StateId>* states : {&layout.decision, &layout.after_ob, &layout.hold}) {
    des::reserve_large(*states, n);
    states->assign(n, des::kNoState);
  }
  std::array<des::StateId, kNumLabels> none;
  none.fill(des::kNoState);
  des::reserve_large(layout.moving, n);
  layout.moving.assign(n, none);
  // I is state 0 and D_i_j is 1 + region, so every detection's target is known up front.
  auto decision_of = [](RegionId id) { return static_cast<des::StateId>(1 + id); };

  // Two write cursors: I and the D rows from the front, the other rows after them.
  std::uint64_t at_main = 0, at_extra = main_transitions;
  auto put = [&transitions](std::uint64_t& at, des::EventId event, des::StateId target) {
    transitions[at++] = {event, target};
  };
  for (RegionId id = 0; id < n; ++id)
    if (!forbidden[id]) put(at_main, first_detection + id, decision_of(id));
  offsets[1] = at_main;
  if (!names.empty()) names[0] = "I";

  des::StateId next = static_cast<des::StateId>(1 + n);
  for (RegionId id = 0; id < n; ++id) {
    const RegionIndex at = partition.index(id);
    const des::StateId decision = layout.decision[id] = decision_of(id);
    const bool obstacle = result.obstacle[id];
    const bool hold = offers[id] & bit(Label::C0);
    std::array<des::StateId, kNumLabels>& moving = layout.moving[id];
    if (obstacle) layout.after_ob[id] = next++;
    if (hold) layout.hold[id] = next++;
    for (Label label : kLabels)
      if (label != Label::C0 && (offers[id] & bit(label))) moving[static_cast<int>(label)] = next++;
    const bool new_outside = layout.outside == des::kNoState &&
                             moving[static_cast<int>(Label::Cr_plus)] != des::kNoState &&
                             at.ring + 1 == partition.num_rings();
    if (new_outside) layout.outside = next++;

    // The row that offers the labels: D_i_j, or A_i_j after Ob in obstacle regions.
    const des::StateId chooser = obstacle ? layout.after_ob[id] : decision;
    std::uint64_t& cursor = obstacle ? at_extra : at_main;
    if (obstacle) {
      put(at_main, ob_event, chooser);
      offsets[decision + 1] = at_main;
    }
    if (hold) put(cursor, label_event(Label::C0), layout.hold[id]);
    for (Label label : kLabels)
      if (label != Label::C0 && moving[static_cast<int>(label)] != des::kNoState)
        put(cursor, label_event(label), moving[static_cast<int>(label)]);
    offsets[chooser + 1] = cursor;
    if (hold) {
      offsets[layout.hold[id] + 1] = at_extra;
      marked[layout.hold[id]] = at.ring == options.target_ring;
    }
    for (Label label : kLabels) {
      const des::StateId m = moving[static_cast<int>(label)];
      if (label == Label::C0 || m == des::kNoState) continue;
      // Only E_r+ of the outer ring has no region across among the offered exits.
      const std::optional<RegionId> to = partition.neighbour(id, *exit_edge(label));
      if (to)
        put(at_extra, first_detection + *to, decision_of(*to));
      else
        put(at_extra, out_event, layout.outside);
      offsets[m + 1] = at_extra;
    }
    if (new_outside) offsets[layout.outside + 1] = at_extra;

    if (!names.empty()) {
      const std::string suffix = region_suffix(partition, id);
      names[decision] = "D_" + suffix;
      if (obstacle) names[chooser] = "A_" + suffix;
      if (hold) names[layout.hold[id]] = "H_" + suffix;
      for (Label label : kLabels)
        if (label != Label::C0 && moving[static_cast<int>(label)] != des::kNoState)
          names[moving[static_cast<int>(label)]] =
              "M_" + suffix + "_" + std::string(label_name(label));
      if (new_outside) names[layout.outside] = "outside";
    }
  }

  alphabets.wait();
  result.plant = des::Automaton("formation_plant", std::move(alphabet),
                                static_cast<des::StateId>(num_states), std::move(offsets),
                                std::move(transitions), {0}, std::move(marked), std::move(names));

  // The specification: away (0), target (1), formed (2, marked); rows in event order.
  enum : des::StateId { kAway = 0, kTarget = 1, kFormed = 2 };
  std::vector<des::Transition> spec_transitions;
  spec_transitions.reserve(2 * (kNumLabels + from_initial + 1));
  std::vector<std::uint64_t> spec_offsets{0};
  for (des::StateId from : {kAway, kTarget}) {
    for (Label label : kLabels)
      spec_transitions.push_back(
          {label_event(label), from == kTarget && label == Label::C0 ? kFormed : from});
    for (RegionId id = 0; id < n; ++id)
      if (!forbidden[id])
        spec_transitions.push_back({first_detection + id, result.target[id] ? kTarget : kAway});
    spec_transitions.push_back({ob_event, from});
    spec_offsets.push_back(spec_transitions.size());
  }
  spec_offsets.push_back(spec_transitions.size());  // formed: nothing is left to do
  result.spec = des::Automaton("formation_spec", std::move(spec_alphabet), 3,
                               std::move(spec_offsets), std::move(spec_transitions), {kAway},
                               {0, 0, 1}, {"away", "target", "formed"});
  return result;
}

des::Automaton fig3_supervisor(const Abstraction& abstraction) {
  const des::Automaton& plant = abstraction.plant;
  const PlantLayout& layout = abstraction.layout;
  // The one label each decision state keeps; every other state keeps all its events.
  constexpr des::EventId kAll = des::Alphabet::kNoEvent;
  std::vector<des::EventId> keep(plant.num_states(), kAll);
  auto event_of = [&](Label label) {
    return plant.alphabet().find(std::string(label_name(label)));
  };
  const des::EventId c0 = event_of(Label::C0), inward = event_of(Label::Cr_minus),
                     turn = event_of(Label::Ctheta_plus);
  for (std::size_t id = 0; id < layout.decision.size(); ++id) {
    if (abstraction.obstacle[id])
      keep[layout.after_ob[id]] = turn;
    else
      keep[layout.decision[id]] = abstraction.target[id] ? c0 : inward;
  }
  std::vector<std::uint8_t> reached(plant.num_states(), 0);
  std::vector<des::StateId> stack;
  for (des::StateId s : plant.initial_states()) {
    reached[s] = 1;
    stack.push_back(s);
  }
  while (!stack.empty()) {
    const des::StateId s = stack.back();
    stack.pop_back();
    for (const des::Transition& t : plant.transitions_from(s)) {
      if ((keep[s] != kAll && t.event != keep[s]) || reached[t.target]) continue;
      reached[t.target] = 1;
      stack.push_back(t.target);
    }
  }
  // A hold or moving state is entered only from its own region's decision state, so the
  // targets of the labels dropped above are unreached, and the sub-automaton on the
  // reached states has exactly the kept transitions.
  des::Automaton supervisor = des::restrict_to(plant, reached);
  supervisor.set_name("fig3_supervisor");
  return supervisor;
}

}  // namespace abstraction
