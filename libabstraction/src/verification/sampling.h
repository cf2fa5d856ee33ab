#pragma once
// Where the verifier's trajectories start and how far they fly: keyed sample points of a
// region in local coordinates (its corners, points near each edge, a jittered grid, then
// uniform points), the region's sizes and a table's speed. O(1) per point.

#include <array>
#include <cstddef>
#include <cstdint>

#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/vertex_controls.h"

namespace abstraction {

// Sample points keep this local distance from the edges, so that they start inside.
constexpr double kEdgeOffset = 1e-4;
// Entry-edge starts: just inside the entered region.
constexpr double kEntryOffset = 1e-7;

/// The sample point of index k of n in local coordinates (lambda_r, lambda_theta) from
/// its key: the four corners, then points near each edge (stratified along it), a
/// jittered grid, and uniform points.
std::array<double, 2> sample_local(std::uint64_t key, std::size_t k, std::size_t n);

/// The point of region `id` at local coordinates (lr, lt).
Vec2 local_point(const PolarPartition& partition, RegionId id, double lr, double lt);

/// The largest vertex value's norm.
double table_speed(const VertexTable& table);

/// The region's smaller extent (ring width or middle arc), and its crossing extent.
double region_size(const PolarPartition& partition, RegionId id);
double region_extent(const PolarPartition& partition, RegionId id);

}  // namespace abstraction
