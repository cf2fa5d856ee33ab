// Names and ids of the formation plant's events: labels, detections d_i_j, d_out, Ob.
// Names are formatted with to_chars in place, since a plant names 10^6 and more
// detections. O(1) per event.

#include "abstraction/model/event_naming.h"

#include <charconv>
#include <stdexcept>
#include <vector>

#include "des/support/large_array.h"

namespace abstraction {

namespace {

// Writes "i_j" at `out` (room for 23 bytes) and returns its end.
char* write_suffix(char* out, const PolarPartition& partition, RegionId id) {
  const RegionIndex at = partition.index(id);
  out = std::to_chars(out, out + 11, at.ring + 1).ptr;
  *out++ = '_';
  return std::to_chars(out, out + 11, at.sector + 1).ptr;
}

}  // namespace

std::string detection_event(const PolarPartition& partition, RegionId id) {
  char text[26] = {'d', '_'};
  return std::string(text, write_suffix(text + 2, partition, id));
}

std::string region_suffix(const PolarPartition& partition, RegionId id) {
  char text[24];
  return std::string(text, write_suffix(text, partition, id));
}

std::optional<Label> FormationEvents::label_of(des::EventId event) const {
  if (event >= static_cast<des::EventId>(kNumLabels)) return std::nullopt;
  return kLabels[event];
}

std::optional<RegionId> FormationEvents::region_of(des::EventId event) const {
  if (event < static_cast<des::EventId>(kNumLabels) || event >= outside()) return std::nullopt;
  return event - kNumLabels;
}

std::string FormationEvents::name(const PolarPartition& partition, des::EventId event) const {
  if (const std::optional<Label> l = label_of(event)) return std::string(label_name(*l));
  if (const std::optional<RegionId> region = region_of(event))
    return detection_event(partition, *region);
  if (event == outside()) return kOutsideEvent;
  if (event == obstacle()) return kObstacleEvent;
  throw std::out_of_range("formation events: id " + std::to_string(event) + " is not an event");
}

des::Alphabet FormationEvents::alphabet(const PolarPartition& partition) const {
  std::vector<des::Event> events;
  des::reserve_large(events, size());
  for (Label l : kLabels) events.push_back({std::string(label_name(l)), des::Control::controllable});
  for (RegionId id = 0; id < num_regions_; ++id)
    events.push_back({detection_event(partition, id), des::Control::uncontrollable});
  events.push_back({kOutsideEvent, des::Control::uncontrollable});
  events.push_back({kObstacleEvent, des::Control::uncontrollable});
  return des::Alphabet(std::move(events));
}

}  // namespace abstraction
