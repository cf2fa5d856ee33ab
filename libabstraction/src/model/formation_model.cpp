// The formation model of a scenario: certificates, leader regions, plant and
// specification built once; or a given plant checked against the scenario while its
// layout is read off it. O(regions + plant transitions) besides the certification.

#include "abstraction/model/formation_model.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "abstraction/certification/certification_report.h"
#include "abstraction/model/leader_geometry.h"
#include "des/support/error.h"

namespace abstraction {

namespace {

AbstractionOptions abstraction_options(const Scenario& scenario, bool state_names) {
  AbstractionOptions options;
  options.target_ring = scenario.target_ring;
  options.state_names = state_names;
  return options;
}

// Reads the layout of `plant` while checking that it is the abstraction of the
// partition with these forbidden, obstacle and target regions (plant_builder.h).
class PlantReader {
 public:
  PlantReader(const PolarPartition& partition, const FormationEvents& events,
              const des::Automaton& plant, const std::string& file)
      : partition_(partition), events_(events), plant_(plant), file_(file) {}

  PlantLayout read(const Abstraction& regions) {
    check_alphabet();
    const std::size_t n = partition_.num_regions();
    PlantLayout layout;
    layout.decision.assign(n, des::kNoState);
    layout.after_ob.assign(n, des::kNoState);
    layout.hold.assign(n, des::kNoState);
    std::array<des::StateId, kNumLabels> none;
    none.fill(des::kNoState);
    layout.moving.assign(n, none);
    if (plant_.initial_states().size() != 1) fail("", "expected exactly one initial state");
    layout.initial = plant_.initial_state();
    // D_i_j is state 1 + region in every plant (plant_builder.h), forbidden or not.
    if (layout.initial != 0 || plant_.num_states() < 1 + n)
      fail("", "the initial state is state 0 and the decision states follow it");
    std::vector<std::uint8_t> entered(n, 0);
    for (const des::Transition& t : plant_.transitions_from(layout.initial)) {
      const std::optional<RegionId> id = events_.region_of(t.event);
      if (!id || t.target != 1 + *id)
        fail(state(layout.initial), "offers " + name(t.event) + ", not a detection into " +
                                        "its region's decision state");
      entered[*id] = 1;
    }
    std::size_t marked = 0;
    for (RegionId id = 0; id < n; ++id) {
      const bool free = !regions.forbidden[id];
      if (entered[id] != free)
        fail(state(layout.initial), detection(id) + (free ? " is missing, though the leader "
                                                            "leaves that region free"
                                                          : " enters a forbidden region"));
      des::StateId chooser = layout.decision[id] = static_cast<des::StateId>(1 + id);
      if (regions.obstacle[id]) {
        const des::TransitionRange row = plant_.transitions_from(chooser);
        if (row.size() != 1 || row.begin()->event != events_.obstacle())
          fail(state(chooser), "an obstacle region's decision state must offer only Ob");
        chooser = layout.after_ob[id] = row.begin()->target;
      }
      for (const des::Transition& t : plant_.transitions_from(chooser)) {
        const std::optional<Label> label = events_.label_of(t.event);
        if (!label) fail(state(chooser), "offers " + name(t.event) + ", not a label");
        if (*label == Label::C0) {
          layout.hold[id] = t.target;
          if (!plant_.transitions_from(t.target).empty())
            fail(state(t.target), "a hold state has no events");
          if (plant_.is_marked(t.target) != (regions.target[id] != 0))
            fail(state(t.target), regions.target[id] ? "the target ring's hold states are marked"
                                                     : "only the target ring's hold states are "
                                                       "marked");
          marked += plant_.is_marked(t.target);
          continue;
        }
        layout.moving[id][static_cast<int>(*label)] = t.target;
        check_move(id, *label, t.target, layout);
      }
    }
    if (marked != plant_.num_marked()) fail("", "only the target ring's hold states are marked");
    return layout;
  }

 private:
  void check_alphabet() const {
    const des::Alphabet& alphabet = plant_.alphabet();
    if (alphabet.size() != events_.size())
      fail("/events", std::to_string(alphabet.size()) + " events where the scenario has " +
                          std::to_string(events_.size()));
    for (des::EventId e = 0; e < alphabet.size(); ++e) {
      const bool controllable = events_.label_of(e).has_value();
      if (alphabet[e].name != name(e) || alphabet[e].controllable() != controllable)
        fail("/events/" + std::to_string(e), "expected the " +
                                                 std::string(controllable ? "" : "un") +
                                                 "controllable event " + name(e) + ", found " +
                                                 alphabet[e].name);
    }
  }

  // A moving state's one event: the detection across the label's exit edge, or d_out.
  void check_move(RegionId id, Label label, des::StateId moving, PlantLayout& layout) const {
    const des::TransitionRange row = plant_.transitions_from(moving);
    const std::optional<RegionId> to = partition_.neighbour(id, *exit_edge(label));
    const des::EventId expected = to ? events_.detection(*to) : events_.outside();
    if (row.size() != 1 || row.begin()->event != expected)
      fail(state(moving), "after " + std::string(label_name(label)) + " in " +
                              partition_.region_name(id) + " the one event is " + name(expected));
    if (!to) layout.outside = row.begin()->target;
  }

  std::string name(des::EventId e) const { return events_.name(partition_, e); }
  std::string detection(RegionId id) const { return detection_event(partition_, id); }
  std::string state(des::StateId s) const { return "state " + plant_.state_label(s); }
  [[noreturn]] void fail(const std::string& place, const std::string& reason) const {
    throw des::InputError(file_, place, "the plant is not the scenario's abstraction: " + reason);
  }

  const PolarPartition& partition_;
  const FormationEvents& events_;
  const des::Automaton& plant_;
  const std::string& file_;
};

}  // namespace

Certification certify_scenario(const Scenario& scenario, const ModelOptions& options) {
  const RealAir& air = scenario.real_air;
  const std::optional<DisturbanceModel> disturbance =
      air.declared ? std::optional<DisturbanceModel>({air.band(), air.disturbance_bound})
                   : std::nullopt;
  Certification certification =
      certify(scenario.partition, scenario.tables, scenario.bound, 0, disturbance);
  if (options.assume_certified) certification.assume_certified(scenario.partition);
  return certification;
}

FormationModel::FormationModel(Scenario scenario, const ModelOptions& options)
    : scenario_(std::move(scenario)),
      certification_(certify_scenario(scenario_, options)),
      abstraction_(build_abstraction(
          scenario_.partition, *certification_,
          forbidden_regions(scenario_.partition, scenario_.leader, scenario_.safety_radius),
          abstraction_options(scenario_, options.state_names))),
      events_(scenario_.partition.num_regions()) {}

FormationModel::FormationModel(Scenario scenario, des::Automaton plant,
                               const std::string& plant_file,
                               std::optional<Certification> certification)
    : scenario_(std::move(scenario)),
      certification_(std::move(certification)),
      events_(scenario_.partition.num_regions()) {
  static_cast<FormationRegions&>(abstraction_) = formation_regions(
      scenario_.partition,
      forbidden_regions(scenario_.partition, scenario_.leader, scenario_.safety_radius),
      scenario_.target_ring);
  abstraction_.layout = PlantReader(partition(), events_, plant, plant_file).read(abstraction_);
  abstraction_.spec = formation_spec(scenario_.partition, abstraction_, plant.alphabet());
  abstraction_.plant = std::move(plant);
}

const Certification& FormationModel::certification() const {
  if (!certification_)
    throw std::logic_error("formation model: a given plant's model holds no certificates");
  return *certification_;
}

nlohmann::ordered_json abstraction_line(const FormationModel& model) {
  const CertificationSummary certified = summarize_certification(model.certification());
  const auto number_or_null = [](double value) {
    return std::isnan(value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value);
  };
  const Abstraction& abstraction = model.abstraction();
  std::size_t forbidden = 0, obstacle = 0;
  for (std::uint8_t f : abstraction.forbidden) forbidden += f;
  for (std::uint8_t o : abstraction.obstacle) obstacle += o;
  nlohmann::ordered_json line;
  line["regions"] = model.partition().num_regions();
  line["labels_available"] = certified.available;
  line["labels_failed"] = certified.failed;
  line["worst_margin"] = number_or_null(certified.worst_margin);
  if (model.certification().robust()) line["max_disturbance_mps"] = number_or_null(certified.max_disturbance);
  line["forbidden_regions"] = forbidden;
  line["obstacle_regions"] = obstacle;
  line["plant_states"] = abstraction.plant.num_states();
  line["plant_transitions"] = abstraction.plant.num_transitions();
  line["spec_states"] = abstraction.spec.num_states();
  return line;
}

}  // namespace abstraction
