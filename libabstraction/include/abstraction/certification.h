#pragma once
// Certification of vertex controls by the sufficient conditions of Karimoddini et al.:
// Theorem 1 (no exit through an edge), Theorem 2 (exit edge) and Corollary 2 (invariant
// region), decided exactly over whole arcs by the extremes of cos on an interval, and
// membership of every vertex value in U. O(1) per region and label.

#include <string>
#include <vector>

#include "abstraction/control_label.h"
#include "abstraction/vertex_controls.h"
#include "abstraction/velocity_bound.h"

namespace abstraction {

struct LabelCertificate {
  /// The label is offered in the region: its conditions hold and it is not structurally
  /// excluded (Cr- in ring 1, whose exit edge would be the origin).
  bool available = false;
  /// The worst slack over the label's conditions, in m/s: min over the conditions of
  /// min_y n(y).u(v_m) for "> 0" and of -max_y n(y).u(v_m) for "< 0". Positive iff all
  /// strict inequalities hold. NaN when the label is structurally excluded.
  double margin = 0;
  /// Empty when available; otherwise why not, naming the vertex, the edge and the value
  /// (e.g. "u(v2) against E_theta+: max n.u = 0.12 m/s, must be < 0"), or a vertex
  /// value outside U, or the structural reason.
  std::string failure;
};

/// The least and the greatest value of n(y).w over the points y of an edge.
struct NormalRange {
  double min = 0;
  double max = 0;
};
/// The range of n(y).w over `edge` of region `id`, exact over an arc: n(phi).w = |w|
/// cos(psi - phi) takes its extremes at the arc's ends, or at +-|w| where w (or -w)
/// points into the sector. Constant on a ray. O(1).
NormalRange normal_range(const PolarPartition& partition, RegionId id, Edge edge, const Vec2& w);

/// Certifies one table: C0 by Corollary 2 (each vertex against both incident edges,
/// "< 0"); an exit label by Theorem 2 (all four vertices against its exit edge, "> 0";
/// each other edge's two vertices against that edge, "< 0"). In ring 1 the inner arc
/// E_r- has zero length; its condition is kept in the limit r_i -> 0 (it does not depend
/// on the radius), which keeps trajectories off the origin (docs/theory.md).
LabelCertificate certify_label(const PolarPartition& partition, RegionId id, Label label,
                               const VertexTable& table, const VelocityBound& bound);

class Certification {
 public:
  Certification() = default;
  explicit Certification(std::size_t num_regions)
      : certificates_(num_regions * kNumLabels) {}

  const LabelCertificate& at(RegionId id, Label label) const {
    return certificates_[index(id, label)];
  }
  LabelCertificate& at(RegionId id, Label label) { return certificates_[index(id, label)]; }
  bool available(RegionId id, Label label) const { return at(id, label).available; }
  std::size_t num_regions() const { return certificates_.size() / kNumLabels; }
  /// Makes every label available everywhere except where structurally excluded (Cr- in
  /// ring 1), keeping margins and failures for the report (--assume-certified).
  void assume_certified(const PolarPartition& partition);

 private:
  static std::size_t index(RegionId id, Label label) {
    return static_cast<std::size_t>(id) * kNumLabels + static_cast<std::size_t>(label);
  }
  std::vector<LabelCertificate> certificates_;
};

/// Every region and label of `tables`.
Certification certify(const PolarPartition& partition, const ControlTables& tables,
                      const VelocityBound& bound);

}  // namespace abstraction
