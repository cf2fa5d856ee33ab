#pragma once
// Vertex control values per region and label: the paper's closed-form tables (Section
// III-A, with alpha = 0.5 |theta_j - theta_{j+1} + pi/2|) scaled by the vertex speed, or
// explicit tables given per region and label. Flat storage, O(1) lookup.

#include <array>
#include <vector>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"

namespace abstraction {

/// u(v_0), ..., u(v_3): Cartesian velocity vectors (m/s) at the region's vertices.
using VertexTable = std::array<Vec2, 4>;

/// The paper's table for `label` in region `id`, each vertex value of norm `speed`:
/// u(v_m) = speed * (cos a_m, sin a_m) with the angles a_m the paper gives for the label.
VertexTable paper_vertex_table(const PolarPartition& partition, RegionId id, Label label,
                               double speed);

/// One table per region and label.
class ControlTables {
 public:
  /// The paper's tables everywhere, at `speed` m/s.
  ControlTables(const PolarPartition& partition, double speed);

  const VertexTable& table(RegionId id, Label label) const {
    return tables_[static_cast<std::size_t>(id) * kNumLabels + static_cast<std::size_t>(label)];
  }
  void set_table(RegionId id, Label label, const VertexTable& table) {
    tables_[static_cast<std::size_t>(id) * kNumLabels + static_cast<std::size_t>(label)] = table;
  }
  std::size_t num_regions() const { return tables_.size() / kNumLabels; }

 private:
  std::vector<VertexTable> tables_;
};

}  // namespace abstraction
