#pragma once
// Where the leader's safety disc lies in the follower's partition (Karimoddini et al.,
// Sections II and V): exact distances from a point to the closed annular sectors, the
// forbidden regions the disc touches and the obstacle regions just outside them. O(1)
// per region.

#include <cstdint>
#include <vector>

#include "abstraction/partition/polar_partition.h"

namespace abstraction {

/// The Euclidean distance from `point` to the closed annular sector of region `id`; 0
/// inside it. O(1).
double region_distance(const PolarPartition& partition, RegionId id, const Vec2& point);

/// 1 for each region that the closed disc of `safety_radius` about `leader` (a relative
/// position) touches: the exact distance from the point to the closed annular sector is
/// <= safety_radius.
std::vector<std::uint8_t> forbidden_regions(const PolarPartition& partition, const Vec2& leader,
                                            double safety_radius);

/// 1 for each region R_ij, i > 1, that is not forbidden and whose inward neighbour
/// R_{i-1,j} is: entering it raises Ob.
std::vector<std::uint8_t> obstacle_regions(const PolarPartition& partition,
                                           const std::vector<std::uint8_t>& forbidden);

}  // namespace abstraction
