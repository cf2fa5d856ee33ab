// The detector of Karimoddini et al., Section III-A.1: a detection event per region
// entry, followed by the leader alarm Ob in obstacle regions. Names are built once, so
// each query is O(1) and allocation-free.

#include "abstraction/detector.h"

#include <stdexcept>
#include <utility>

#include "abstraction/abstraction_builder.h"

namespace abstraction {

DetectionEvents::DetectionEvents(std::string_view detection, bool obstacle)
    : names_{detection, kObstacleEvent}, size_(obstacle ? 2 : 1) {}

Detector::Detector(const PolarPartition& partition, std::vector<std::uint8_t> obstacle)
    : partition_(partition), obstacle_(std::move(obstacle)) {
  if (obstacle_.size() != partition_.num_regions())
    throw std::invalid_argument("detector: " + std::to_string(obstacle_.size()) +
                                " obstacle flags for " + std::to_string(partition_.num_regions()) +
                                " regions");
  detection_.reserve(partition_.num_regions());
  for (RegionId id = 0; id < partition_.num_regions(); ++id)
    detection_.push_back(detection_event(partition_, id));
}

DetectionEvents Detector::events(std::optional<RegionId> region) const {
  if (!region) return DetectionEvents(kOutsideEvent, false);
  return DetectionEvents(detection_[*region], is_obstacle(*region));
}

}  // namespace abstraction
