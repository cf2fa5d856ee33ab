#pragma once
// The actuator of the interface layer (Karimoddini et al., Section III-A.2 and Theorem
// 3): turns the current label into the multi-affine control u_c(x) = sum lambda_m(x)
// u(v_m) over the current region, and on a switch rotates the values at the vertices
// the old and new regions share, so the control has no jump. O(1) per evaluation.

#include <array>

#include "abstraction/partition/control_label.h"
#include "abstraction/partition/polar_partition.h"
#include "abstraction/partition/vertex_controls.h"

namespace abstraction {

struct ActuatorOptions {
  /// Theorem 3's Delta t, in seconds; 0 switches at once.
  double transition_time = 0.5;
  /// false: every vertex takes its new value at once (the control may jump).
  bool smoothing = true;
};

class Actuator {
 public:
  /// `tables` must outlive the actuator. Throws std::invalid_argument when the tables
  /// do not match the partition or the transition time is negative or not finite.
  Actuator(const PolarPartition& partition, const ControlTables& tables,
           const ActuatorOptions& options = {});

  /// Applies `label` in `region` at once, with no rotation: the first label of a run.
  void start(RegionId region, Label label, double t);

  /// Enters `region` at time t under `label`. A vertex of the new region that is also a
  /// vertex of the old one (the same ring and sector boundaries, so the physical vertex
  /// the control passed through) rotates from its current value in the old region to
  /// the new table's value along the shorter arc over transition_time, its magnitude
  /// interpolated linearly, and then equals the new value exactly; the other vertices
  /// take their new values at once. Across an edge those are the edge's two vertices
  /// (leaving by E_r- (v0, v2) is entering by E_r+: old v0 -> new v1, old v2 -> new v3;
  /// E_theta+ (v2, v3) -> E_theta- (v0, v1) across the 2pi seam too); across a corner,
  /// the one vertex there. A switch during a rotation starts from the partially rotated
  /// values at time t (their radius and angle taken from the rotation, not recomputed
  /// from the value), so the control stays continuous through any number of switches.
  /// Without smoothing, or when a value does not change, nothing rotates.
  void switch_to(RegionId region, Label label, double t);

  /// u_c(x, t) over the current region, with x's local coordinates clamped to [0, 1]
  /// (RK4 stages may fall just past an edge). Allocation-free; calls cos and sin only
  /// while a vertex rotates. Only for t at or after the last switch.
  Vec2 control(const Vec2& x, double t) const;

  /// u(v_0), ..., u(v_3) at time t in the current region.
  VertexTable vertex_values(double t) const;

  RegionId region() const { return region_; }
  Label label() const { return label_; }
  /// Whether a vertex is still rotating at t.
  bool rotating(double t) const { return t < rotation_end_; }
  const ActuatorOptions& options() const { return options_; }

 private:
  struct Rotation {
    bool active = false;
    double from_radius = 0, to_radius = 0;
    double from_angle = 0, sweep = 0;  // sweep in [-pi, pi]
  };

  // The part of Delta t the rotations have run at t (only while they run).
  double rotation_fraction(double t) const;
  // A rotation's radius, angle and value at `fraction` of Delta t.
  static double radius_at(const Rotation& rotation, double fraction);
  static double angle_at(const Rotation& rotation, double fraction);
  static Vec2 rotated(const Rotation& rotation, double fraction);

  PolarPartition partition_;
  const ControlTables* tables_;
  ActuatorOptions options_;
  RegionId region_ = 0;
  RegionIndex at_{};  // region_'s, kept since every control asks for it
  Label label_ = Label::C0;
  VertexTable target_{};  // the current table: the values once rotations end
  std::array<Rotation, 4> rotation_{};
  double rotation_start_ = 0;
  double rotation_end_ = 0;  // no vertex rotates at or after this time
};

}  // namespace abstraction
