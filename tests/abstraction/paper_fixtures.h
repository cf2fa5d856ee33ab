#pragma once
// The paper's partition, leaders and certification (Karimoddini et al., Section V), shared
// by the tests of the formation model's parts.

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "abstraction/certification/certification.h"
#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/vertex_controls.h"
#include "des/support/constants.h"

namespace abstraction::test {

using des::kPi;

inline Certification paper_certification(const PolarPartition& partition) {
  return certify(partition, ControlTables(partition, 1.0), VelocityBound::disc(1.0));
}

inline Vec2 polar(double r, double degrees) {
  return {r * std::cos(degrees * kPi / 180), r * std::sin(degrees * kPi / 180)};
}

// The paper's flight test (Section V) and a leader on the follower's inward path: the
// follower starts at (-17.8, 11.4), at 147.4 deg.
inline const Vec2 kPaperLeader{-5, -15};
inline const Vec2 kLeaderOnPath = polar(11.5, 147.4);
inline constexpr double kSafetyRadius = 3;

inline std::set<std::string> names_of(const PolarPartition& partition,
                               const std::vector<std::uint8_t>& regions) {
  std::set<std::string> names;
  for (RegionId id = 0; id < regions.size(); ++id)
    if (regions[id]) names.insert(partition.region_name(id));
  return names;
}

}  // namespace abstraction::test
