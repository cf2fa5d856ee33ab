#pragma once
// The key of every sampled draw of the verifier, the campaign and the team verifier: a
// chain of splitmix64 over (seed, region, label, index), so that a point never depends on
// the order in which samples are drawn or on the process that draws them. O(1).

#include <cstdint>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"
#include "des/support/splitmix64.h"

namespace abstraction {

/// The key of sample `index` of `label` in `region`.
constexpr std::uint64_t sample_key(std::uint64_t seed, RegionId region, Label label,
                                   std::uint64_t index) {
  std::uint64_t key = des::splitmix64(seed);
  key = des::splitmix64(key ^ region);
  key = des::splitmix64(key ^ static_cast<std::uint64_t>(label));
  return des::splitmix64(key ^ index);
}

}  // namespace abstraction
