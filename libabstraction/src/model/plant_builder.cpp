// The finite abstraction of the polar partition (Karimoddini et al., Sections II-III):
// plant and formation specification. O(regions): one pass sizes the plant and numbers
// its states, a second writes the rows in state order through des::RowBuilder, while
// another thread names the events of large partitions.

#include "abstraction/model/plant_builder.h"

#include <optional>
#include <string>

#include "abstraction/model/leader_geometry.h"
#include "des/support/error.h"
#include "des/support/large_array.h"
#include "des/support/parallel_for.h"

namespace abstraction {

namespace {

// Below this many regions the events are named faster than a thread starts.
constexpr std::size_t kRegionsForThread = std::size_t{1} << 15;

std::uint8_t bit(Label label) { return static_cast<std::uint8_t>(1u << static_cast<int>(label)); }

// Numbers the plant's states into result.layout and writes its rows in state order.
des::RowBuilder plant_rows(const PolarPartition& partition, const Certification& certification,
                           Abstraction& result, const FormationEvents& events, bool state_names) {
  const std::size_t n = partition.num_regions();
  const std::vector<std::uint8_t>& forbidden = result.forbidden;
  // Numbering: I is 0 and D_i_j is 1 + region, so every detection's target is known up
  // front; then, region by region, A_i_j, H_i_j, the moving states in label order, and
  // the outside state after the first region that can leave through the horizon.
  std::vector<std::uint8_t> offers(n, 0);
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
  des::StateId next = static_cast<des::StateId>(1 + n);
  std::uint64_t num_transitions = 0;
  for (RegionId id = 0; id < n; ++id) {
    const int ring = partition.index(id).ring;
    int count = 0;
    for (Label label : kLabels)
      if (certification.available(id, label) && !(label == Label::Cr_minus && ring == 0)) {
        offers[id] |= bit(label);
        ++count;
      }
    const bool obstacle = result.obstacle[id];
    layout.decision[id] = static_cast<des::StateId>(1 + id);
    if (obstacle) layout.after_ob[id] = next++;
    if (offers[id] & bit(Label::C0)) layout.hold[id] = next++;
    std::array<des::StateId, kNumLabels>& moving = layout.moving[id];
    for (Label label : kLabels)
      if (label != Label::C0 && (offers[id] & bit(label)))
        moving[static_cast<int>(label)] = next++;
    if (layout.outside == des::kNoState && ring + 1 == partition.num_rings() &&
        moving[static_cast<int>(Label::Cr_plus)] != des::kNoState)
      layout.outside = next++;
    // The detection into it, Ob, the labels, and one detection per moving state.
    num_transitions += !forbidden[id] + obstacle + 2 * count - ((offers[id] & bit(Label::C0)) != 0);
  }
  const des::StateId num_states = next;

  des::RowBuilder plant("formation_plant", events.size(), num_states, num_transitions);
  const auto offer_labels = [&](des::StateId chooser, RegionId id) {
    if (offers[id] & bit(Label::C0)) plant.add(chooser, events.label(Label::C0), layout.hold[id]);
    for (Label label : kLabels) {
      const des::StateId m = layout.moving[id][static_cast<int>(label)];
      if (label != Label::C0 && m != des::kNoState) plant.add(chooser, events.label(label), m);
    }
  };
  for (RegionId id = 0; id < n; ++id)
    if (!forbidden[id]) plant.add(layout.initial, events.detection(id), layout.decision[id]);
  for (RegionId id = 0; id < n; ++id) {
    if (result.obstacle[id])
      plant.add(layout.decision[id], events.obstacle(), layout.after_ob[id]);
    else
      offer_labels(layout.decision[id], id);
  }
  for (RegionId id = 0; id < n; ++id) {
    if (result.obstacle[id]) offer_labels(layout.after_ob[id], id);
    for (Label label : kLabels) {
      const des::StateId m = layout.moving[id][static_cast<int>(label)];
      if (label == Label::C0 || m == des::kNoState) continue;
      // Only E_r+ of the outer ring has no region across among the offered exits.
      const std::optional<RegionId> to = partition.neighbour(id, *exit_edge(label));
      if (to)
        plant.add(m, events.detection(*to), layout.decision[*to]);
      else
        plant.add(m, events.outside(), layout.outside);
    }
  }
  plant.add_initial(layout.initial);
  for (RegionId id = 0; id < n; ++id)
    if (layout.hold[id] != des::kNoState && result.target[id]) plant.set_marked(layout.hold[id]);

  if (state_names) {
    std::vector<std::string> names(num_states);
    names[layout.initial] = "I";
    for (RegionId id = 0; id < n; ++id) {
      const std::string suffix = region_suffix(partition, id);
      names[layout.decision[id]] = "D_" + suffix;
      if (layout.after_ob[id] != des::kNoState) names[layout.after_ob[id]] = "A_" + suffix;
      if (layout.hold[id] != des::kNoState) names[layout.hold[id]] = "H_" + suffix;
      for (Label label : kLabels) {
        const des::StateId m = layout.moving[id][static_cast<int>(label)];
        if (label != Label::C0 && m != des::kNoState)
          names[m] = "M_" + suffix + "_" + std::string(label_name(label));
      }
    }
    if (layout.outside != des::kNoState) names[layout.outside] = "outside";
    plant.set_state_names(std::move(names));
  }
  return plant;
}

}  // namespace

FormationRegions formation_regions(const PolarPartition& partition,
                                   std::vector<std::uint8_t> forbidden, int target_ring) {
  const std::size_t n = partition.num_regions();
  if (forbidden.size() != n)
    throw des::ModelError("abstraction: the forbidden regions must cover the partition's " +
                          std::to_string(n) + " regions");
  if (target_ring < 0 || target_ring >= partition.num_rings())
    throw des::ModelError("abstraction: target ring " + std::to_string(target_ring) +
                          " is not one of the partition's rings 0.." +
                          std::to_string(partition.num_rings() - 1));
  FormationRegions regions;
  regions.obstacle = obstacle_regions(partition, forbidden);
  regions.forbidden = std::move(forbidden);
  regions.target.assign(n, 0);
  bool reachable_target = false;
  for (int sector = 0; sector < partition.num_sectors(); ++sector) {
    const RegionId id = partition.id({target_ring, sector});
    regions.target[id] = 1;
    reachable_target |= !regions.forbidden[id];
  }
  if (!reachable_target)
    throw des::ModelError(
        "the leader's safety disc covers the whole target ring: formation impossible");
  return regions;
}

des::Automaton formation_spec(const PolarPartition& partition, const FormationRegions& regions,
                              des::Alphabet alphabet) {
  const FormationEvents events(partition.num_regions());
  // away (0), target (1), formed (2, marked); rows in event order.
  enum : des::StateId { kAway = 0, kTarget = 1, kFormed = 2 };
  des::RowBuilder spec("formation_spec", events.size(), 3);
  for (des::StateId from : {kAway, kTarget}) {
    for (Label label : kLabels)
      spec.add(from, events.label(label), from == kTarget && label == Label::C0 ? kFormed : from);
    for (RegionId id = 0; id < partition.num_regions(); ++id)
      if (!regions.forbidden[id])
        spec.add(from, events.detection(id), regions.target[id] ? kTarget : kAway);
    spec.add(from, events.obstacle(), from);
  }
  spec.add_initial(kAway);
  spec.set_marked(kFormed);
  spec.set_state_names({"away", "target", "formed"});
  return std::move(spec).build(std::move(alphabet));
}

Abstraction build_abstraction(const PolarPartition& partition, const Certification& certification,
                              const std::vector<std::uint8_t>& forbidden,
                              const AbstractionOptions& options) {
  const std::size_t n = partition.num_regions();
  if (certification.num_regions() != n)
    throw des::ModelError("abstraction: the certification must cover the partition's " +
                          std::to_string(n) + " regions");
  // Each region has at most a decision, an after-Ob, a hold and four moving states.
  if (n > (static_cast<std::size_t>(des::kNoState) - 8) / (kNumLabels + 2))
    throw des::ResourceLimit("abstraction: " + std::to_string(n) +
                             " regions exceed the 32-bit state ids");
  Abstraction result;
  static_cast<FormationRegions&>(result) =
      formation_regions(partition, forbidden, options.target_ring);

  const FormationEvents events(n);

  // The event ids are known without the names, so for large partitions a second thread
  // names the events (one per region) and copies them for the specification while the
  // first numbers and writes the states.
  des::Alphabet alphabet, spec_alphabet;
  std::optional<des::RowBuilder> rows;
  des::parallel_for(2, n >= kRegionsForThread ? 2 : 1, [&](unsigned, std::size_t task) {
    if (task == 0) {
      rows.emplace(plant_rows(partition, certification, result, events, options.state_names));
    } else {
      alphabet = events.alphabet(partition);
      spec_alphabet = alphabet;
    }
  });
  result.plant = std::move(*rows).build(std::move(alphabet));
  result.spec = formation_spec(partition, result, std::move(spec_alphabet));
  return result;
}

}  // namespace abstraction
