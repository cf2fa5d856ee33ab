// The detector of Karimoddini et al., Section III-A.1: a detection event per region
// entry, followed by the leader alarm Ob in obstacle regions, as plant event ids, so
// each query is O(1) and allocation-free; and the hysteresis detector of flight in real
// air, which declares a region only a set depth inside it, O(1) per measurement.

#include "abstraction/control/detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "abstraction/model/formation_model.h"

namespace abstraction {

DetectionEvents::DetectionEvents(des::EventId detection, std::optional<des::EventId> obstacle)
    : ids_{detection, obstacle.value_or(detection)}, size_(obstacle ? 2 : 1) {}

Detector::Detector(const PolarPartition& partition, std::vector<std::uint8_t> obstacle)
    : partition_(partition), obstacle_(std::move(obstacle)), events_(partition.num_regions()) {
  if (obstacle_.size() != partition_.num_regions())
    throw std::invalid_argument("detector: " + std::to_string(obstacle_.size()) +
                                " obstacle flags for " + std::to_string(partition_.num_regions()) +
                                " regions");
}

Detector::Detector(const FormationModel& model)
    : Detector(model.partition(), model.abstraction().obstacle) {}

DetectionEvents Detector::events(std::optional<RegionId> region) const {
  if (!region) return DetectionEvents(events_.outside(), std::nullopt);
  return DetectionEvents(events_.detection(*region),
                         is_obstacle(*region) ? std::optional<des::EventId>(events_.obstacle())
                                              : std::nullopt);
}

double depth_inside(const PolarPartition& partition, RegionId id, const Vec2& x) {
  const PolarPoint p = to_polar(x);
  if (partition.locate_polar(p) != id) return 0;
  const RegionIndex index = partition.index(id);
  double depth = partition.radius(index.ring + 1) - p.r;
  if (index.ring > 0) depth = std::min(depth, p.r - partition.radius(index.ring));
  // The distance to a ray from a point at angle `offset` past it: r sin(offset) while the
  // foot of the perpendicular lies on the ray, r (the distance to its start) beyond.
  const auto to_ray = [&p](double offset) {
    return offset < 1.5707963267948966 ? p.r * std::sin(offset) : p.r;
  };
  const double offset = partition.local_coordinates_polar(id, p)[1] * partition.sector_width();
  depth = std::min(depth, to_ray(offset));
  return std::min(depth, to_ray(partition.sector_width() - offset));
}

HysteresisDetector::HysteresisDetector(const PolarPartition& partition, double hysteresis)
    : partition_(partition), hysteresis_(hysteresis) {
  if (!(hysteresis >= 0) || !std::isfinite(hysteresis))
    throw std::invalid_argument("detector: the hysteresis must be finite and not negative");
}

bool HysteresisDetector::update(const Vec2& measured) {
  const std::optional<RegionId> seen = partition_.locate(measured);
  if (seen == believed_) return false;
  const double depth = seen ? depth_inside(partition_, *seen, measured)
                            : measured.norm() - partition_.horizon();
  if (depth < hysteresis_) return false;
  believed_ = seen;
  return true;
}

std::size_t count_chatter(const std::vector<Declaration>& declarations, double window) {
  std::size_t chatter = 0;
  for (std::size_t k = 1; k + 1 < declarations.size(); ++k)
    if (declarations[k + 1].region == declarations[k - 1].region &&
        declarations[k + 1].t - declarations[k].t <= window)
      ++chatter;
  return chatter;
}

}  // namespace abstraction
