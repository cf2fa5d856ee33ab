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

#include "abstraction/model/event_naming.h"
#include "abstraction/partition/polar_partition.h"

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

/// How deep x lies inside region `id`: its distance (m) to the nearest of the region's
/// edges, the horizon included and ring 1's inner "edge" (the origin) not; for a point
/// of another region, 0. O(1).
double depth_inside(const PolarPartition& partition, RegionId id, const Vec2& x);

/// The detector fed with noisy positions (docs/theory.md, "Flying in real air"): it keeps
/// believing its region until a measured position lies at least `hysteresis` deep inside
/// another one (or `hysteresis` beyond the horizon), and only then declares the change.
/// With hysteresis 0 it declares every region the measurement enters. O(1) per update.
class HysteresisDetector {
 public:
  /// Throws std::invalid_argument for a negative or non-finite hysteresis.
  HysteresisDetector(const PolarPartition& partition, double hysteresis);
  /// Believes the region of the take-off position, which is known rather than measured:
  /// the follower starts from a placed, surveyed point (as in the paper's flight tests).
  /// A first noisy fix could name a neighbour of the true region, whose label the plant
  /// would then follow from outside it (docs/theory.md, "The first belief").
  void start(const Vec2& take_off) { believed_ = partition_.locate(take_off); }
  /// Whether this measurement declares a change of region.
  bool update(const Vec2& measured);
  /// The believed region; nullopt beyond the horizon.
  std::optional<RegionId> believed() const { return believed_; }

 private:
  PolarPartition partition_;
  double hysteresis_;
  std::optional<RegionId> believed_;
};

/// A region the detector declared, and when.
struct Declaration {
  double t = 0;
  std::optional<RegionId> region;  // nullopt beyond the horizon
};

/// The declared changes that went back to the region before them within `window`
/// seconds: the k-th declaration (k >= 1) counts when the next one, at most `window`
/// after it, names the region of the (k-1)-th. O(declarations).
std::size_t count_chatter(const std::vector<Declaration>& declarations, double window = 1.0);

}  // namespace abstraction
