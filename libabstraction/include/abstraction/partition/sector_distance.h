#pragma once
// The exact Euclidean distance between two annular sectors of the plane, the footprints
// of two followers' regions in the leader's frame (a region of the polar partition
// translated by its follower's desired offset). Both are compact, so the distance is 0
// when they meet, else the least distance between their boundaries: arcs and radial
// segments, compared pairwise in closed form (arc-arc along the line of centres,
// arc-segment at the segment's foot from the centre, segment-segment). O(1). The
// distance from a point (the leader) to a region is leader_geometry.h's, which shares
// the partition's rays across its 10^6 regions.

#include <utility>
#include <vector>

#include "abstraction/partition/polar_partition.h"

namespace abstraction {

/// {centre + rho (cos phi, sin phi) : rho in [inner, outer], phi in [begin, begin +
/// span]}, with 0 <= inner < outer and 0 < span <= pi (every sector of a partition with
/// ntheta >= 3); inner = 0 is a circular sector.
struct AnnularSector {
  Vec2 centre = Vec2::Zero();
  double inner = 0, outer = 1;
  double begin = 0, span = 0;
};

/// Region `id` of `partition` centred at `centre`.
AnnularSector region_sector(const PolarPartition& partition, RegionId id, const Vec2& centre);

/// Whether x lies in the sector (boundary included, to within 1e-12 relative).
bool contains(const AnnularSector& sector, const Vec2& x);

/// The least |a - b| over a in `first` and b in `second`; 0 when they meet.
double sector_distance(const AnnularSector& first, const AnnularSector& second);

/// The least |x - y| over y in the sector; 0 when x lies in it. O(1).
double point_sector_distance(const AnnularSector& sector, const Vec2& x);

/// The regions of `partition` (centred at `centre`) that come closer than `distance` to
/// x, sorted. O(regions near x).
std::vector<RegionId> regions_near(const PolarPartition& partition, const Vec2& centre, const Vec2& x,
                                   double distance);

/// The pairs (a, b) of regions of `first` (centred at first_centre) and `second` (at
/// second_centre) whose sectors come closer than `separation`: the region pairs that two
/// followers with these desired offsets must never occupy together. Sorted by a, then
/// b. For each region of `first`, only the regions of `second` that can meet a disc
/// holding it grown by `separation` are evaluated: O(n_first x the regions near one).
std::vector<std::pair<RegionId, RegionId>> conflicting_regions(const PolarPartition& first,
                                                               const Vec2& first_centre,
                                                               const PolarPartition& second,
                                                               const Vec2& second_centre,
                                                               double separation);

}  // namespace abstraction
