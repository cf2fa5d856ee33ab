#pragma once
// The detector of the interface layer (Karimoddini et al., Section III-A.1): locates the
// follower's relative position in the partition and raises the events of entering its
// region, the detection d_i_j (or d_out) and then Ob in obstacle regions, as the plant's
// event ids (FormationEvents). O(1) per query, allocation-free.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "abstraction/event_naming.h"
#include "abstraction/polar_partition.h"

namespace abstraction {

class FormationModel;

/// The one or two events raised on entering a place, in the order the supervisor takes
/// them.
class DetectionEvents {
 public:
  DetectionEvents(des::EventId detection, std::optional<des::EventId> obstacle);
  const des::EventId* begin() const { return ids_.data(); }
  const des::EventId* end() const { return ids_.data() + size_; }
  std::size_t size() const { return size_; }
  des::EventId operator[](std::size_t k) const { return ids_[k]; }

 private:
  std::array<des::EventId, 2> ids_;
  std::size_t size_;
};

class Detector {
 public:
  /// `obstacle` has one flag per region (abstraction::obstacle_regions). Throws
  /// std::invalid_argument when its size is not the number of regions.
  Detector(const PolarPartition& partition, std::vector<std::uint8_t> obstacle);
  /// The model's partition and obstacle regions.
  explicit Detector(const FormationModel& model);

  /// The region that owns x (PolarPartition::locate), nullopt beyond the horizon.
  std::optional<RegionId> locate(const Vec2& x) const { return partition_.locate(x); }
  /// Entering `region`: d_i_j, then Ob when it is an obstacle region; entering nullopt
  /// (leaving through the horizon): d_out.
  DetectionEvents events(std::optional<RegionId> region) const;
  bool is_obstacle(RegionId region) const { return obstacle_[region] != 0; }
  const PolarPartition& partition() const { return partition_; }
  const FormationEvents& event_ids() const { return events_; }

 private:
  PolarPartition partition_;
  std::vector<std::uint8_t> obstacle_;
  FormationEvents events_;
};

}  // namespace abstraction
