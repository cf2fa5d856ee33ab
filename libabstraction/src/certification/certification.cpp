// Certification of vertex tables by Theorem 2 and Corollary 2 of Karimoddini et al.: the
// sign of n(y).u(v_m) over whole edges, with the exact extremes of |u| cos(psi - phi) on
// an arc, and U-membership of every vertex value; and the same conditions against the
// normals of the region grown by the detector's band, whose worst slack is the largest
// wind they withstand. O(1) per region and label.

#include "abstraction/certification/certification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "des/core/alphabet.h"
#include "des/support/constants.h"
#include "des/support/large_array.h"
#include "des/support/parallel_for.h"

namespace abstraction {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 unit_at(const PolarPartition& partition, int k) {
  const double angle = partition.angle(k);
  return {std::cos(angle), std::sin(angle)};
}

// Unit vectors at theta_j and theta_{j+1}: enough for every normal of the region, so a
// region's trigonometry is done once for all its conditions and labels.
struct SectorFrame {
  Vec2 low, high;
};

SectorFrame frame_of(const PolarPartition& partition, RegionId id) {
  const int sector = partition.index(id).sector;
  return {unit_at(partition, sector), unit_at(partition, sector + 1)};
}

// Whether direction w lies in the closed cone from `low` counter-clockwise to `high`;
// the two cross products decide it because a sector spans at most pi (ntheta >= 3).
bool in_sector(const SectorFrame& f, const Vec2& w) {
  return cross(f.low, w) >= 0 && cross(w, f.high) >= 0;
}

// The extremes of (cos phi, sin phi).w over phi in [theta_j, theta_{j+1}]: the arc's
// ends, or |w| (-|w|) when w (-w) points into the sector. Each bound alone, since a
// condition needs one of them.
double arc_min(const SectorFrame& f, const Vec2& w) {
  if (in_sector(f, -w)) return -w.norm();
  return std::min(f.low.dot(w), f.high.dot(w));
}
double arc_max(const SectorFrame& f, const Vec2& w) {
  if (in_sector(f, w)) return w.norm();
  return std::max(f.low.dot(w), f.high.dot(w));
}

// The outer normals of the rays: E_theta+ at theta_{j+1} + pi/2, E_theta- at theta_j - pi/2.
Vec2 theta_plus_normal(const SectorFrame& f) { return {-f.high.y(), f.high.x()}; }
Vec2 theta_minus_normal(const SectorFrame& f) { return {f.low.y(), -f.low.x()}; }

NormalRange range_in_frame(const SectorFrame& f, Edge edge, const Vec2& w) {
  switch (edge) {
    case Edge::r_plus: return {arc_min(f, w), arc_max(f, w)};
    case Edge::r_minus: return {arc_min(f, -w), arc_max(f, -w)};
    case Edge::theta_plus: {
      const double value = theta_plus_normal(f).dot(w);
      return {value, value};
    }
    case Edge::theta_minus: {
      const double value = theta_minus_normal(f).dot(w);
      return {value, value};
    }
  }
  throw std::invalid_argument("normal_range: not an edge");
}

using des::kPi;

bool structurally_excluded(int ring, Label label) { return label == Label::Cr_minus && ring == 0; }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string vertex_name(std::size_t m) { return "u(v" + std::to_string(m) + ")"; }

// The condition that sets a label's margin: the least slack, the first in the order of
// kEdges and, within an edge, of the vertices, when several tie.
struct WorstCondition {
  double slack = std::numeric_limits<double>::infinity();
  std::size_t vertex = 0;
  Edge edge = Edge::r_plus;
  bool must_exit = false;
  double extreme = 0;

  void offer(double value, std::size_t m, Edge e, bool exit) {
    const double candidate = exit ? value : -value;
    if (candidate < slack) {
      slack = candidate;
      vertex = m;
      edge = e;
      must_exit = exit;
      extreme = value;
    }
  }
};

// The normals of a region grown by the detector's band, for every band width up to it:
// the arcs over the sector widened on both sides, and the rays' normals over the fans
// they sweep while the rays turn outwards (the conditions must hold at each width, since
// how far the believed region lags depends on the noise).
struct Widening {
  SectorFrame arcs;
  SectorFrame plus_fan, minus_fan;
};

// Theorem 2 (an exit label: every vertex "> 0" against the exit edge, the two vertices of
// each other edge "< 0") and Corollary 2 (C0: no exit edge), in the order of kEdges,
// each condition evaluating only the extreme it needs; over the grown region's normals
// when `grown` is given.
WorstCondition worst_condition(const SectorFrame& region, Label label, const VertexTable& u,
                               const Widening* grown = nullptr) {
  const std::optional<Edge> exit = exit_edge(label);
  const SectorFrame& f = grown ? grown->arcs : region;
  WorstCondition worst;
  if (exit == Edge::r_plus) {
    for (std::size_t m = 0; m < 4; ++m) worst.offer(arc_min(f, u[m]), m, Edge::r_plus, true);
  } else {
    worst.offer(arc_max(f, u[1]), 1, Edge::r_plus, false);
    worst.offer(arc_max(f, u[3]), 3, Edge::r_plus, false);
  }
  if (exit == Edge::r_minus) {
    for (std::size_t m = 0; m < 4; ++m) worst.offer(arc_min(f, -u[m]), m, Edge::r_minus, true);
  } else {
    worst.offer(arc_max(f, -u[0]), 0, Edge::r_minus, false);
    worst.offer(arc_max(f, -u[2]), 2, Edge::r_minus, false);
  }
  const Vec2 plus = theta_plus_normal(region);
  const auto plus_min = [&](const Vec2& w) {
    return grown ? arc_min(grown->plus_fan, w) : plus.dot(w);
  };
  const auto plus_max = [&](const Vec2& w) {
    return grown ? arc_max(grown->plus_fan, w) : plus.dot(w);
  };
  if (exit == Edge::theta_plus) {
    for (std::size_t m = 0; m < 4; ++m) worst.offer(plus_min(u[m]), m, Edge::theta_plus, true);
  } else {
    worst.offer(plus_max(u[2]), 2, Edge::theta_plus, false);
    worst.offer(plus_max(u[3]), 3, Edge::theta_plus, false);
  }
  const Vec2 minus = theta_minus_normal(region);
  const auto minus_min = [&](const Vec2& w) {
    return grown ? arc_min(grown->minus_fan, w) : minus.dot(w);
  };
  const auto minus_max = [&](const Vec2& w) {
    return grown ? arc_max(grown->minus_fan, w) : minus.dot(w);
  };
  if (exit == Edge::theta_minus) {
    for (std::size_t m = 0; m < 4; ++m) worst.offer(minus_min(u[m]), m, Edge::theta_minus, true);
  } else {
    worst.offer(minus_max(u[0]), 0, Edge::theta_minus, false);
    worst.offer(minus_max(u[1]), 1, Edge::theta_minus, false);
  }
  return worst;
}

// The margin, and the failure text unless the label is available. The checks come in
// the order structural exclusion, finite values, U, geometry, so the text names the
// first that fails; the geometry's text names the worst condition, the one that sets the
// margin, so that margin and text always speak of the same vertex and edge.
struct Verdict {
  double margin = 0;
  bool available = false;
  std::string failure;
};

Verdict judge(int ring, const SectorFrame& frame, Label label, const VertexTable& table,
              const VelocityBound& bound) {
  Verdict verdict;
  if (structurally_excluded(ring, label)) {
    verdict.margin = std::numeric_limits<double>::quiet_NaN();
    verdict.failure = "Cr- in ring 1: its exit edge E_r- is the origin";
    return verdict;
  }
  for (std::size_t m = 0; m < 4; ++m)
    if (!table[m].allFinite()) {
      verdict.margin = std::numeric_limits<double>::quiet_NaN();
      verdict.failure = vertex_name(m) + " is not finite";
      return verdict;
    }
  const WorstCondition worst = worst_condition(frame, label, table);
  verdict.margin = worst.slack;
  for (std::size_t m = 0; m < 4; ++m)
    if (!bound.contains(table[m])) {
      verdict.failure = vertex_name(m) + " = (" + number(table[m].x()) + ", " +
                        number(table[m].y()) + ") m/s lies outside U";
      return verdict;
    }
  if (!(worst.slack > 0)) {
    verdict.failure = vertex_name(worst.vertex) + " against " + edge_name(worst.edge) +
                      (worst.must_exit ? ": min n.u = " : ": max n.u = ") +
                      number(worst.extreme) +
                      (worst.must_exit ? " m/s, must be > 0" : " m/s, must be < 0");
    return verdict;
  }
  verdict.available = true;
  return verdict;
}

// The region's normals grown by rays turned outwards by `angle` (0 < angle).
Widening widening(const SectorFrame& f, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const SectorFrame arcs{{c * f.low.x() + s * f.low.y(), -s * f.low.x() + c * f.low.y()},
                         {c * f.high.x() - s * f.high.y(), s * f.high.x() + c * f.high.y()}};
  return {arcs, {theta_plus_normal(f), theta_plus_normal(arcs)},
          {theta_minus_normal(arcs), theta_minus_normal(f)}};
}

// The worst slack against the grown region's normals (the region's own when angle = 0,
// so that without a band it is the margin), or NaN where there is none: a
// structurally excluded label, a value that is not finite, or a grown sector of pi or
// more (in_sector's cross products need less, and such a band leaves no sector to keep).
// The grown region's radial extent does not enter: the actuator clamps the local
// coordinates, so past an arc the field is its value on the arc, against the same
// normals; for the same reason the growth is not clipped by the horizon either.
// `grown` is widening(frame, angle), null for angle = 0: a region's labels share it.
double robust_slack(int ring, const SectorFrame& frame, double sector_width, double angle,
                    const Widening* grown, Label label, const VertexTable& table) {
  if (structurally_excluded(ring, label) || !(sector_width + 2 * angle < kPi))
    return std::numeric_limits<double>::quiet_NaN();
  for (const Vec2& value : table)
    if (!value.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return worst_condition(frame, label, table, grown).slack;
}

// Below this many regions per thread, starting a thread costs more than it saves.
constexpr std::size_t kRegionsPerThread = std::size_t{1} << 15;

}  // namespace

NormalRange normal_range(const PolarPartition& partition, RegionId id, Edge edge, const Vec2& w) {
  return range_in_frame(frame_of(partition, id), edge, w);
}

double band_angle(const PolarPartition& partition, RegionId id, double band) {
  const int ring = partition.index(id).ring;
  // A point B off a ray at radius r lies asin(B / r) off it, most at the inner arc; in
  // ring 1 that is the origin, where every sector meets (docs/theory.md, "The angle").
  const double r = ring > 0 ? partition.radius(ring)
                            : 0.5 * (partition.radius(ring) + partition.radius(ring + 1));
  return band >= r ? kPi / 2 : std::asin(band / r);
}

double max_disturbance(const PolarPartition& partition, RegionId id, Label label,
                       const VertexTable& table, double band) {
  const SectorFrame frame = frame_of(partition, id);
  const double angle = band_angle(partition, id, band);
  const Widening grown = widening(frame, angle);
  return robust_slack(partition.index(id).ring, frame, partition.sector_width(), angle,
                      angle > 0 ? &grown : nullptr, label, table);
}

LabelCertificate certify_label(const PolarPartition& partition, RegionId id, Label label,
                               const VertexTable& table, const VelocityBound& bound) {
  Verdict verdict =
      judge(partition.index(id).ring, frame_of(partition, id), label, table, bound);
  LabelCertificate certificate;
  certificate.available = verdict.available;
  certificate.margin = verdict.margin;
  certificate.failure = std::move(verdict.failure);
  return certificate;
}

LabelCertificate Certification::at(RegionId id, Label label) const {
  const std::size_t k = index(id, label);
  LabelCertificate certificate;
  certificate.available = available_[k] != 0;
  certificate.margin = margins_[k];
  const auto failure = std::lower_bound(
      failures_.begin(), failures_.end(), k,
      [](const std::pair<std::size_t, std::string>& f, std::size_t key) { return f.first < key; });
  if (failure != failures_.end() && failure->first == k)
    certificate.failure = failure->second;
  else if (robust() && !(max_disturbance_[k] > disturbance_.bound))
    certificate.failure = "max_disturbance_mps = " + number(max_disturbance_[k]) +
                          " m/s over the band of " + number(disturbance_.band) +
                          " m does not exceed the disturbance bound " +
                          number(disturbance_.bound) + " m/s";
  return certificate;
}

double Certification::least_max_disturbance() const {
  double least = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < max_disturbance_.size(); ++k) {
    const double value = max_disturbance_[k];
    if (available_[k] && !std::isnan(value) && (std::isnan(least) || value < least)) least = value;
  }
  return least;
}

void Certification::assume_certified(const PolarPartition& partition) {
  for (RegionId id = 0; id < num_regions(); ++id)
    for (Label label : kLabels)
      if (!structurally_excluded(partition.index(id).ring, label))
        available_[index(id, label)] = 1;
}

Certification certify(const PolarPartition& partition, const ControlTables& tables,
                      const VelocityBound& bound, unsigned threads,
                      const std::optional<DisturbanceModel>& disturbance) {
  if (tables.num_regions() != partition.num_regions())
    throw std::invalid_argument("certify: the control tables cover " +
                                std::to_string(tables.num_regions()) + " regions, the partition " +
                                std::to_string(partition.num_regions()));
  const std::size_t n = partition.num_regions();
  const std::size_t sectors = static_cast<std::size_t>(partition.num_sectors());
  Certification certification;
  des::reserve_large(certification.margins_, n * kNumLabels);
  des::reserve_large(certification.available_, n * kNumLabels);
  certification.margins_.resize(n * kNumLabels);
  certification.available_.resize(n * kNumLabels);
  if (disturbance) {
    certification.disturbance_ = *disturbance;
    des::reserve_large(certification.max_disturbance_, n * kNumLabels);
    certification.max_disturbance_.resize(n * kNumLabels);
  }
  // The same unit vectors frame_of gives, computed once per sector boundary.
  std::vector<Vec2> units(sectors + 1);
  for (std::size_t k = 0; k <= sectors; ++k) units[k] = unit_at(partition, static_cast<int>(k));

  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t chunks =
      std::max<std::size_t>(1, std::min<std::size_t>(threads, n / kRegionsPerThread));
  // Chunk c holds the regions [n c / chunks, n (c+1) / chunks) and keeps its failures
  // apart; appended in chunk order they are in index order, as one thread would have
  // found them.
  std::vector<std::vector<std::pair<std::size_t, std::string>>> failures(chunks);
  des::parallel_for(chunks, threads, [&](unsigned, std::size_t c) {
    for (std::size_t id = n * c / chunks, last = n * (c + 1) / chunks; id < last; ++id) {
      const std::size_t sector = id % sectors;
      const int ring = static_cast<int>(id / sectors);
      const SectorFrame frame{units[sector], units[sector + 1]};
      const double angle =
          disturbance ? band_angle(partition, static_cast<RegionId>(id), disturbance->band) : 0;
      const Widening grown = angle > 0 ? widening(frame, angle) : Widening{};
      for (Label label : kLabels) {
        const std::size_t k = id * kNumLabels + static_cast<std::size_t>(label);
        const VertexTable& table = tables.table(static_cast<RegionId>(id), label);
        Verdict verdict = judge(ring, frame, label, table, bound);
        if (disturbance) {
          const double robust =
              robust_slack(ring, frame, partition.sector_width(), angle,
                           angle > 0 ? &grown : nullptr, label, table);
          certification.max_disturbance_[k] = robust;
          // Its text is written when asked for (at): on a large partition whole inner
          // rings fail so, and formatting their numbers cost a fifth of certification.
          if (!(robust > disturbance->bound)) verdict.available = false;
        }
        certification.margins_[k] = verdict.margin;
        certification.available_[k] = verdict.available;
        if (!verdict.failure.empty()) failures[c].emplace_back(k, std::move(verdict.failure));
      }
    }
  });
  for (auto& part : failures)
    for (auto& failure : part) certification.failures_.push_back(std::move(failure));
  return certification;
}

}  // namespace abstraction
