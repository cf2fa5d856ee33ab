#pragma once
// The 64-bit mixer of libdes's hash tables: the finaliser of splitmix64 (des/support/splitmix64.h),
// a bijection whose every output bit depends on every input bit. O(1).

#include <cstdint>

#include "des/support/splitmix64.h"

namespace des::detail {

inline std::uint64_t mix64(std::uint64_t x) { return splitmix64_mix(x); }

/// Seed of a hash chain h = mix64(h + word).
inline constexpr std::uint64_t kHashSeed = kSplitmix64Gamma;

}  // namespace des::detail
