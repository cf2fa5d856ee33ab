#pragma once
// The detector of the interface layer (Karimoddini et al., Section III-A.1): locates the
// follower's relative position in the partition and names the events that entering its
// region raises, the detection d_i_j (or d_out) and then Ob in obstacle regions. O(1)
// per query; the event names are built once.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "abstraction/polar_partition.h"

namespace abstraction {

/// The one or two events raised on entering a place, in the order the supervisor takes
/// them. Views into the detector's names: valid while the detector lives.
class DetectionEvents {
 public:
  DetectionEvents(std::string_view detection, bool obstacle);
  const std::string_view* begin() const { return names_.data(); }
  const std::string_view* end() const { return names_.data() + size_; }
  std::size_t size() const { return size_; }
  std::string_view operator[](std::size_t k) const { return names_[k]; }

 private:
  std::array<std::string_view, 2> names_;
  std::size_t size_;
};

class Detector {
 public:
  /// `obstacle` has one flag per region (abstraction::obstacle_regions). Throws
  /// std::invalid_argument when its size is not the number of regions.
  Detector(const PolarPartition& partition, std::vector<std::uint8_t> obstacle);

  /// The region that owns x (PolarPartition::locate), nullopt beyond the horizon.
  std::optional<RegionId> locate(const Vec2& x) const { return partition_.locate(x); }
  /// Entering `region`: "d_i_j", then "Ob" when it is an obstacle region; entering
  /// nullopt (leaving through the horizon): "d_out".
  DetectionEvents events(std::optional<RegionId> region) const;
  bool is_obstacle(RegionId region) const { return obstacle_[region] != 0; }
  const PolarPartition& partition() const { return partition_; }

 private:
  PolarPartition partition_;
  std::vector<std::uint8_t> obstacle_;
  std::vector<std::string> detection_;  // d_i_j by region
};

}  // namespace abstraction
