#pragma once
// Separation of two followers of a team: the composed states of their plants in which
// they occupy conflicting regions (abstraction/partition/sector_distance.h), as forbidden states
// for synthesis. A follower in a moving state counts as being in the region it leaves
// and in the one it enters, the conservative reading while the crossing is under way.
// O(conflicting pairs x states per region squared).

#include <cstddef>
#include <utility>
#include <vector>

#include "abstraction/model/plant_builder.h"
#include "abstraction/partition/polar_partition.h"
#include "des/core/composition.h"

namespace abstraction {

/// The plant states in which a follower counts as being in `region`: its decision,
/// after-Ob, hold and (in a team plant) started states, its moving states, and the
/// moving states of the neighbours whose exit leads into it. Sorted, no repeats.
std::vector<des::StateId> region_states(const PolarPartition& partition, const PlantLayout& layout,
                                        RegionId region);

/// One forbidden pattern per pair of states of follower `first` (plant component
/// `first_component` of the synthesis) and follower `second` that lie in a conflicting
/// pair of regions (a of first, b of second, as conflicting_regions lists them).
std::vector<des::ForbiddenStates> separation_patterns(
    const PolarPartition& first, const PlantLayout& first_layout, std::size_t first_component,
    const PolarPartition& second, const PlantLayout& second_layout, std::size_t second_component,
    const std::vector<std::pair<RegionId, RegionId>>& conflicts);

}  // namespace abstraction
