// Certification of vertex tables by Theorem 2 and Corollary 2 of Karimoddini et al.: the
// sign of n(y).u(v_m) over whole edges, with the exact extremes of |u| cos(psi - phi) on
// an arc, and U-membership of every vertex value. O(1) per region and label.

#include "abstraction/certification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace abstraction {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Unit vectors at theta_j and theta_{j+1}: enough for every normal of the region, so a
// region's trigonometry is done once for all its conditions.
struct SectorFrame {
  Vec2 low, high;
};

SectorFrame frame_of(const PolarPartition& partition, RegionId id) {
  int sector = partition.index(id).sector;
  double a = partition.angle(sector), b = partition.angle(sector + 1);
  return {{std::cos(a), std::sin(a)}, {std::cos(b), std::sin(b)}};
}

// Whether direction w lies in the closed cone from `low` counter-clockwise to `high`;
// the two cross products decide it because a sector spans at most pi (ntheta >= 3).
bool in_sector(const SectorFrame& f, const Vec2& w) {
  return cross(f.low, w) >= 0 && cross(w, f.high) >= 0;
}

// (cos phi, sin phi).w over phi in [theta_j, theta_{j+1}].
NormalRange arc_range(const SectorFrame& f, const Vec2& w) {
  double at_low = f.low.dot(w), at_high = f.high.dot(w);
  NormalRange range{std::min(at_low, at_high), std::max(at_low, at_high)};
  if (in_sector(f, w)) range.max = w.norm();
  if (in_sector(f, -w)) range.min = -w.norm();
  return range;
}

NormalRange range_in_frame(const SectorFrame& f, Edge edge, const Vec2& w) {
  switch (edge) {
    case Edge::r_plus: return arc_range(f, w);
    case Edge::r_minus: return arc_range(f, -w);
    case Edge::theta_plus: {
      double value = Vec2(-f.high.y(), f.high.x()).dot(w);
      return {value, value};
    }
    case Edge::theta_minus: {
      double value = Vec2(f.low.y(), -f.low.x()).dot(w);
      return {value, value};
    }
  }
  throw std::invalid_argument("normal_range: not an edge");
}

bool structurally_excluded(const PolarPartition& partition, RegionId id, Label label) {
  return label == Label::Cr_minus && partition.index(id).ring == 0;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string vertex_name(std::size_t m) { return "u(v" + std::to_string(m) + ")"; }

LabelCertificate certify_in_frame(const PolarPartition& partition, RegionId id,
                                  const SectorFrame& frame, Label label,
                                  const VertexTable& table, const VelocityBound& bound) {
  LabelCertificate certificate;
  if (structurally_excluded(partition, id, label)) {
    certificate.margin = std::numeric_limits<double>::quiet_NaN();
    certificate.failure = "Cr- in ring 1: its exit edge E_r- is the origin";
    return certificate;
  }
  for (std::size_t m = 0; m < 4; ++m)
    if (!table[m].allFinite()) {
      certificate.margin = std::numeric_limits<double>::quiet_NaN();
      certificate.failure = vertex_name(m) + " is not finite";
      return certificate;
    }

  // The failure reports the worst condition, the one that sets the margin, so that the
  // margin and the text always speak of the same vertex and edge.
  const std::optional<Edge> exit = exit_edge(label);
  double worst = std::numeric_limits<double>::infinity();
  std::size_t worst_vertex = 0;
  Edge worst_edge = Edge::r_plus;
  bool worst_must_exit = false;
  double worst_extreme = 0;
  auto check = [&](std::size_t m, Edge edge, bool must_exit) {
    NormalRange range = range_in_frame(frame, edge, table[m]);
    double slack = must_exit ? range.min : -range.max;
    if (slack < worst) {
      worst = slack;
      worst_vertex = m;
      worst_edge = edge;
      worst_must_exit = must_exit;
      worst_extreme = must_exit ? range.min : range.max;
    }
  };
  for (Edge edge : kEdges) {
    if (edge == exit) {
      for (std::size_t m = 0; m < 4; ++m) check(m, edge, true);
    } else {
      for (int m : edge_vertices(edge)) check(static_cast<std::size_t>(m), edge, false);
    }
  }
  certificate.margin = worst;

  for (std::size_t m = 0; m < 4; ++m)
    if (!bound.contains(table[m])) {
      certificate.failure = vertex_name(m) + " = (" + number(table[m].x()) + ", " +
                            number(table[m].y()) + ") m/s lies outside U";
      return certificate;
    }
  if (!(worst > 0)) {
    certificate.failure = vertex_name(worst_vertex) + " against " + edge_name(worst_edge) +
                          (worst_must_exit ? ": min n.u = " : ": max n.u = ") +
                          number(worst_extreme) +
                          (worst_must_exit ? " m/s, must be > 0" : " m/s, must be < 0");
    return certificate;
  }
  certificate.available = true;
  return certificate;
}

}  // namespace

NormalRange normal_range(const PolarPartition& partition, RegionId id, Edge edge, const Vec2& w) {
  return range_in_frame(frame_of(partition, id), edge, w);
}

LabelCertificate certify_label(const PolarPartition& partition, RegionId id, Label label,
                               const VertexTable& table, const VelocityBound& bound) {
  return certify_in_frame(partition, id, frame_of(partition, id), label, table, bound);
}

void Certification::assume_certified(const PolarPartition& partition) {
  for (RegionId id = 0; id < num_regions(); ++id)
    for (Label label : kLabels)
      if (!structurally_excluded(partition, id, label)) at(id, label).available = true;
}

Certification certify(const PolarPartition& partition, const ControlTables& tables,
                      const VelocityBound& bound) {
  if (tables.num_regions() != partition.num_regions())
    throw std::invalid_argument("certify: the control tables cover " +
                                std::to_string(tables.num_regions()) + " regions, the partition " +
                                std::to_string(partition.num_regions()));
  Certification certification(partition.num_regions());
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    const SectorFrame frame = frame_of(partition, id);
    for (Label label : kLabels)
      certification.at(id, label) =
          certify_in_frame(partition, id, frame, label, tables.table(id, label), bound);
  }
  return certification;
}

}  // namespace abstraction
