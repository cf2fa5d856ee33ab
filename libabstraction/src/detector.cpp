// The detector of Karimoddini et al., Section III-A.1: a detection event per region
// entry, followed by the leader alarm Ob in obstacle regions, as plant event ids, so
// each query is O(1) and allocation-free.

#include "abstraction/detector.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "abstraction/formation_model.h"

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

}  // namespace abstraction
