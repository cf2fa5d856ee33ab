#pragma once
// Certification of vertex controls by the sufficient conditions of Karimoddini et al.:
// Theorem 1 (no exit through an edge), Theorem 2 (exit edge) and Corollary 2 (invariant
// region), decided exactly over whole arcs by the extremes of cos on an interval, and
// membership of every vertex value in U; and, for flight in real air, the largest wind
// under which those conditions still hold over the region grown by the detector's band
// (docs/theory.md, "Flying in real air"). O(1) per region and label.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/velocity_bound.h"
#include "abstraction/partition/vertex_controls.h"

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

/// The disturbance a certification must withstand: winds |w| <= bound, over the band of
/// this width (m) around each region in which the detector may still believe the region.
struct DisturbanceModel {
  double band = 0;
  double bound = 0;
};

/// The largest disturbance bound W under which the label's conditions hold with x' = u + w,
/// |w| <= W, over the region grown by `band`, and by every narrower band: the worst slack
/// of the same conditions against the arcs' normals over the sector widened by
/// band_angle on both sides and against the rays' normals over the fans they sweep when
/// turned outwards by up to band_angle. Each condition bounds a normal velocity n.u by
/// its slack, and a wind changes n.(u + w) by at most |w|, so the slack is the bound.
/// NaN when the label is structurally excluded, a value is not finite, or the widened
/// sector spans pi or more. The margin itself when band = 0, and never above it. O(1).
double max_disturbance(const PolarPartition& partition, RegionId id, Label label,
                       const VertexTable& table, double band);

/// The angle by which a band of width `band` turns the rays of region `id`: asin(band /
/// r) at the region's inner radius r (in ring 1, whose inner arc is the origin, at its
/// middle radius), pi/2 when the band reaches past it.
double band_angle(const PolarPartition& partition, RegionId id, double band);

/// Certifies one table: C0 by Corollary 2 (each vertex against both incident edges,
/// "< 0"); an exit label by Theorem 2 (all four vertices against its exit edge, "> 0";
/// each other edge's two vertices against that edge, "< 0"). In ring 1 the inner arc
/// E_r- has zero length; its condition is kept in the limit r_i -> 0 (it does not depend
/// on the radius), which keeps trajectories off the origin (docs/theory.md).
LabelCertificate certify_label(const PolarPartition& partition, RegionId id, Label label,
                               const VertexTable& table, const VelocityBound& bound);

/// The certificates of every region and label. Stored for 10^6 regions and more: a margin
/// and a flag per label, and the failure texts apart, for the labels that have one.
class Certification {
 public:
  Certification() = default;
  /// Every label unavailable, margin 0, no failure text.
  explicit Certification(std::size_t num_regions)
      : margins_(num_regions * kNumLabels, 0.0), available_(num_regions * kNumLabels, 0) {}

  /// The certificate of `label` in region `id`. O(log failures) for the failure text.
  LabelCertificate at(RegionId id, Label label) const;
  bool available(RegionId id, Label label) const { return available_[index(id, label)] != 0; }
  double margin(RegionId id, Label label) const { return margins_[index(id, label)]; }
  /// Whether certify was given a DisturbanceModel; only then are max_disturbance values
  /// held.
  bool robust() const { return !max_disturbance_.empty(); }
  /// max_disturbance() of the label in the region, under the model certify was given.
  double max_disturbance(RegionId id, Label label) const {
    return max_disturbance_[index(id, label)];
  }
  /// The least max_disturbance over the available labels, the wind the plant's every
  /// label withstands; NaN when none is available or the certification is not robust.
  /// O(regions).
  double least_max_disturbance() const;
  std::size_t num_regions() const { return available_.size() / kNumLabels; }
  /// Makes every label available everywhere except where structurally excluded (Cr- in
  /// ring 1), keeping margins and failures for the report (--assume-certified).
  void assume_certified(const PolarPartition& partition);

 private:
  friend Certification certify(const PolarPartition& partition, const ControlTables& tables,
                               const VelocityBound& bound, unsigned threads,
                               const std::optional<DisturbanceModel>& disturbance);
  static std::size_t index(RegionId id, Label label) {
    return static_cast<std::size_t>(id) * kNumLabels + static_cast<std::size_t>(label);
  }
  std::vector<double> margins_;
  std::vector<std::uint8_t> available_;
  std::vector<double> max_disturbance_;  // empty unless robust()
  DisturbanceModel disturbance_;         // the model, when robust()
  /// (index, text) of the labels that fail, by increasing index; a label that passes
  /// nominally and fails only the disturbance bound has its text made by at().
  std::vector<std::pair<std::size_t, std::string>> failures_;
};

/// Every region and label of `tables`, each as certify_label would certify it. Regions are
/// independent, so large partitions are split among `threads` threads (0: one per
/// hardware thread); the result does not depend on the number of threads. With a
/// disturbance model, each label's max_disturbance is kept too, and a label whose value
/// is not above the model's bound is unavailable, its failure text naming both figures.
Certification certify(const PolarPartition& partition, const ControlTables& tables,
                      const VelocityBound& bound, unsigned threads = 0,
                      const std::optional<DisturbanceModel>& disturbance = std::nullopt);

}  // namespace abstraction
