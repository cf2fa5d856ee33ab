#pragma once
// The events of the formation plant (Karimoddini et al., Section III): the five control
// labels, a detection d_i_j per region, d_out through the horizon and the leader alarm
// Ob, with the ids the plant gives them. O(1) per id; names are formatted on demand.

#include <optional>
#include <string>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"
#include "des/core/alphabet.h"

namespace abstraction {

/// "d_i_j", the paper's 1-based ring i and sector j.
std::string detection_event(const PolarPartition& partition, RegionId id);
/// "i_j", the suffix that the region's states and detection share.
std::string region_suffix(const PolarPartition& partition, RegionId id);
inline constexpr const char* kOutsideEvent = "d_out";
inline constexpr const char* kObstacleEvent = "Ob";

/// The plant's event ids: the labels in kLabels order, then d_i_j by region id, then
/// d_out and Ob. The plant's rows are sorted by these ids, and every later stage (the
/// detector, the controller, the simulation's event log) exchanges them instead of names.
class FormationEvents {
 public:
  FormationEvents() = default;
  explicit FormationEvents(std::size_t num_regions)
      : num_regions_(static_cast<des::EventId>(num_regions)) {}

  static des::EventId label(Label label) { return static_cast<des::EventId>(label); }
  des::EventId detection(RegionId id) const { return kNumLabels + id; }
  des::EventId outside() const { return kNumLabels + num_regions_; }
  des::EventId obstacle() const { return outside() + 1; }
  std::size_t size() const { return static_cast<std::size_t>(obstacle()) + 1; }

  /// The label of a label event; nullopt for every other event.
  std::optional<Label> label_of(des::EventId event) const;
  /// The region a detection enters; nullopt for every other event.
  std::optional<RegionId> region_of(des::EventId event) const;
  /// The name of any event below size().
  std::string name(const PolarPartition& partition, des::EventId event) const;
  /// The plant's alphabet in id order: the labels controllable, the others not. O(regions).
  des::Alphabet alphabet(const PolarPartition& partition) const;

 private:
  des::EventId num_regions_ = 0;
};

}  // namespace abstraction
