#pragma once
// Whether two followers of a team can hold their target rings together: the regions of
// each target ring that the leader's safety disc leaves free, and a search for a pair of
// them at least a distance apart, by halving runs of adjacent sectors. A few splits on
// rings of 10^5 sectors; where the bound is loose, up to O(|a| x |b|).

#include <vector>

#include "abstraction/model/scenario.h"
#include "abstraction/partition/polar_partition.h"

namespace abstraction {

/// The regions of a follower's target ring that the leader's safety disc leaves free,
/// the places where it may hold its formation, as footprints in the leader's frame.
struct HoldingRegions {
  const PolarPartition* partition;
  int ring;
  Vec2 centre;               // the follower's offset
  std::vector<int> sectors;  // ascending
};

/// Of a follower whose scenario is `scenario` and whose desired position is `offset`
/// from the leader; kept by reference to the scenario's partition.
HoldingRegions holding_regions(const Scenario& scenario, const Vec2& offset);

/// Whether some region of `a` and some of `b` lie at least `apart` from each other.
bool some_holding_pair_apart(const HoldingRegions& a, const HoldingRegions& b, double apart);

}  // namespace abstraction
