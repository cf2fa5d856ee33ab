// Distance between annular sectors, see abstraction/partition/sector_distance.h. Each boundary is
// at most two arcs and two radial segments; the distance between two compact pieces is
// attained at an end of one, or at a critical point inside both, and those have closed
// forms: for two arcs on the line through both centres, for an arc and a segment at the
// foot of the perpendicular from the arc's centre (or where the segment crosses the
// circle), and two segments meet or are closest at an end.

#include "abstraction/partition/sector_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "des/support/constants.h"

namespace abstraction {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kAngleSlack = 1e-12;

Vec2 direction(double phi) { return {std::cos(phi), std::sin(phi)}; }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether angle phi lies in [begin, begin + span], modulo 2pi.
bool in_range(double phi, double begin, double span) {
  double offset = std::fmod(phi - begin, kTwoPi);
  if (offset < 0) offset += kTwoPi;
  return offset <= span + kAngleSlack || offset >= kTwoPi - kAngleSlack;
}

struct Arc {
  Vec2 centre;
  double radius, begin, span;
  Vec2 end(int k) const { return centre + radius * direction(begin + k * span); }
  bool covers(const Vec2& x) const {
    const Vec2 v = x - centre;
    return in_range(std::atan2(v.y(), v.x()), begin, span);
  }
};

struct Segment {
  Vec2 a, b;
};

double point_segment(const Vec2& p, const Segment& s) {
  const Vec2 ab = s.b - s.a;
  const double length2 = ab.squaredNorm();
  const double t = length2 == 0 ? 0 : std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0);
  return (s.a + t * ab - p).norm();
}

double point_arc(const Vec2& p, const Arc& arc) {
  const Vec2 v = p - arc.centre;
  const double rho = v.norm();
  if (rho == 0) return arc.radius;
  if (arc.covers(p)) return std::abs(rho - arc.radius);
  return std::min((p - arc.end(0)).norm(), (p - arc.end(1)).norm());
}

double segment_segment(const Segment& s, const Segment& t) {
  const Vec2 r = s.b - s.a, q = t.b - t.a, w = t.a - s.a;
  const double denominator = cross(r, q);
  if (denominator != 0) {
    const double u = cross(w, q) / denominator, v = cross(w, r) / denominator;
    if (u >= 0 && u <= 1 && v >= 0 && v <= 1) return 0;
  }
  return std::min({point_segment(s.a, t), point_segment(s.b, t), point_segment(t.a, s),
                   point_segment(t.b, s)});
}

double segment_arc(const Segment& s, const Arc& arc) {
  double best = std::min({point_arc(s.a, arc), point_arc(s.b, arc), point_segment(arc.end(0), s),
                          point_segment(arc.end(1), s)});
  // The part of the segment inside the arc's wedge (convex: span <= pi), where the
  // distance to the arc is | |x - centre| - radius |, a convex |x - centre| against a
  // constant.
  const Vec2 d = s.b - s.a;
  double t0 = 0, t1 = 1;
  const Vec2 u = direction(arc.begin), w = direction(arc.begin + arc.span);
  for (const Vec2& normal : {Vec2(-u.y(), u.x()), Vec2(w.y(), -w.x())}) {
    const double at_a = normal.dot(s.a - arc.centre), slope = normal.dot(d);
    if (slope == 0) {
      if (at_a < 0) return best;
    } else if (slope > 0) {
      t0 = std::max(t0, -at_a / slope);
    } else {
      t1 = std::min(t1, -at_a / slope);
    }
  }
  if (t0 > t1) return best;
  const double length2 = d.squaredNorm();
  const double foot = length2 == 0 ? t0 : std::clamp((arc.centre - s.a).dot(d) / length2, t0, t1);
  const double nearest = (s.a + foot * d - arc.centre).norm();
  const double farthest = std::max((s.a + t0 * d - arc.centre).norm(), (s.a + t1 * d - arc.centre).norm());
  if (nearest <= arc.radius && arc.radius <= farthest) return 0;
  return std::min(best, arc.radius < nearest ? nearest - arc.radius : arc.radius - farthest);
}

double arc_arc(const Arc& p, const Arc& q) {
  double best = std::min({point_arc(p.end(0), q), point_arc(p.end(1), q), point_arc(q.end(0), p),
                          point_arc(q.end(1), p)});
  const Vec2 d = q.centre - p.centre;
  const double distance = d.norm();
  if (distance == 0) {
    // Concentric: any common direction gives |R_p - R_q|, the least possible.
    if (p.covers(q.end(0)) || p.covers(q.end(1)) || q.covers(p.end(0)) || q.covers(p.end(1)))
      best = std::min(best, std::abs(p.radius - q.radius));
    return best;
  }
  const Vec2 u = d / distance;
  if (distance <= p.radius + q.radius && distance >= std::abs(p.radius - q.radius)) {
    // The circles cross: at distance a from p's centre along u, h across it.
    const double a = (distance * distance + p.radius * p.radius - q.radius * q.radius) / (2 * distance);
    const double h = std::sqrt(std::max(0.0, p.radius * p.radius - a * a));
    const Vec2 across(-u.y(), u.x());
    for (const double side : {1.0, -1.0}) {
      const Vec2 x = p.centre + a * u + side * h * across;
      if (p.covers(x) && q.covers(x)) return 0;
    }
  }
  for (const double sp : {1.0, -1.0})
    for (const double sq : {1.0, -1.0}) {
      const Vec2 x = p.centre + sp * p.radius * u, y = q.centre + sq * q.radius * u;
      if (p.covers(x) && q.covers(y)) best = std::min(best, (x - y).norm());
    }
  return best;
}

struct Boundary {
  std::vector<Arc> arcs;
  std::vector<Segment> segments;
};

Boundary boundary(const AnnularSector& s) {
  Boundary b;
  b.arcs.push_back({s.centre, s.outer, s.begin, s.span});
  if (s.inner > 0) b.arcs.push_back({s.centre, s.inner, s.begin, s.span});
  for (const double phi : {s.begin, s.begin + s.span})
    b.segments.push_back({s.centre + s.inner * direction(phi), s.centre + s.outer * direction(phi)});
  return b;
}

}  // namespace

AnnularSector region_sector(const PolarPartition& partition, RegionId id, const Vec2& centre) {
  const RegionIndex index = partition.index(id);
  return {centre, partition.radius(index.ring), partition.radius(index.ring + 1),
          partition.angle(index.sector), partition.sector_width()};
}

bool contains(const AnnularSector& sector, const Vec2& x) {
  const Vec2 v = x - sector.centre;
  const double rho = v.norm(), slack = 1e-12 * std::max(1.0, sector.outer);
  if (rho > sector.outer + slack || rho < sector.inner - slack) return false;
  return rho <= slack || in_range(std::atan2(v.y(), v.x()), sector.begin, sector.span);
}

double sector_distance(const AnnularSector& first, const AnnularSector& second) {
  // Connected and without holes (span <= pi), so when neither boundary meets the other
  // they overlap only if one holds the other whole, and then holds any of its points.
  const Vec2 corner_first = first.centre + first.outer * direction(first.begin);
  const Vec2 corner_second = second.centre + second.outer * direction(second.begin);
  if (contains(first, corner_second) || contains(second, corner_first)) return 0;
  const Boundary p = boundary(first), q = boundary(second);
  double best = std::numeric_limits<double>::infinity();
  for (const Arc& a : p.arcs) {
    for (const Arc& b : q.arcs) best = std::min(best, arc_arc(a, b));
    for (const Segment& t : q.segments) best = std::min(best, segment_arc(t, a));
  }
  for (const Segment& s : p.segments) {
    for (const Arc& b : q.arcs) best = std::min(best, segment_arc(s, b));
    for (const Segment& t : q.segments) best = std::min(best, segment_segment(s, t));
  }
  return best;
}

double point_sector_distance(const AnnularSector& sector, const Vec2& x) {
  if (contains(sector, x)) return 0;
  const Vec2 v = x - sector.centre;
  const double rho = v.norm();
  double best = std::numeric_limits<double>::infinity();
  // The arcs, where x's angle lies within the span; else their ends, which the radial
  // segments hold.
  if (rho > 0 && in_range(std::atan2(v.y(), v.x()), sector.begin, sector.span))
    best = std::min(std::abs(rho - sector.outer), sector.inner > 0 ? std::abs(rho - sector.inner) : best);
  for (const double phi : {sector.begin, sector.begin + sector.span}) {
    const Vec2 u(std::cos(phi), std::sin(phi));
    const double along = std::clamp(v.dot(u), sector.inner, sector.outer);
    best = std::min(best, (v - along * u).norm());
  }
  return best;
}

namespace {

// Calls visit(b) for every region b of `partition` that can meet the disc of radius
// `reach` about q (relative to the partition's centre): its ring range and, when the
// disc leaves out the centre, its sector range. A superset; O(regions visited).
template <typename Visit>
void regions_around(const PolarPartition& partition, const Vec2& q, double reach, Visit visit) {
  const int rings = partition.num_rings(), sectors = partition.num_sectors();
  const double two_pi = 2 * des::kPi;
  const double distance = q.norm();
  const int ring_lo = std::max(0, static_cast<int>(std::floor((distance - reach) / partition.ring_width())));
  const int ring_hi = std::min(rings - 1, static_cast<int>(std::floor((distance + reach) / partition.ring_width())));
  if (ring_lo > ring_hi) return;
  int sector_lo = 0, sector_hi = sectors - 1;  // sectors lo..hi, modulo `sectors`
  if (distance > reach) {
    const double half = std::asin(reach / distance);
    if (2 * half < two_pi - 2 * partition.sector_width()) {
      double from = std::atan2(q.y(), q.x()) - half;
      from -= two_pi * std::floor(from / two_pi);
      sector_lo = static_cast<int>(std::floor(from / partition.sector_width()));
      sector_hi = sector_lo + static_cast<int>(std::ceil(2 * half / partition.sector_width())) + 1;
    }
  }
  for (int ring = ring_lo; ring <= ring_hi; ++ring)
    for (int k = sector_lo; k <= sector_hi && k - sector_lo < sectors; ++k) visit(partition.id({ring, k % sectors}));
}

}  // namespace

std::vector<RegionId> regions_near(const PolarPartition& partition, const Vec2& centre, const Vec2& x,
                                   double distance) {
  std::vector<RegionId> near;
  regions_around(partition, x - centre, distance, [&](RegionId b) {
    if (point_sector_distance(region_sector(partition, b, centre), x) < distance) near.push_back(b);
  });
  std::sort(near.begin(), near.end());
  return near;
}

std::vector<std::pair<RegionId, RegionId>> conflicting_regions(const PolarPartition& first,
                                                               const Vec2& first_centre,
                                                               const PolarPartition& second,
                                                               const Vec2& second_centre,
                                                               double separation) {
  std::vector<std::pair<RegionId, RegionId>> pairs;
  std::vector<RegionId> near;
  for (RegionId a = 0; a < first.num_regions(); ++a) {
    const AnnularSector sa = region_sector(first, a, first_centre);
    // A disc about the middle of a's sector that holds it: its farthest points from the
    // middle are its corners. A region of `second` within `separation` of a meets the
    // disc grown by `separation`.
    const double mid_angle = sa.begin + sa.span / 2, mid_radius = (sa.inner + sa.outer) / 2;
    const Vec2 middle = sa.centre + mid_radius * Vec2(std::cos(mid_angle), std::sin(mid_angle));
    double reach = 0;
    for (const double rho : {sa.inner, sa.outer})
      for (const double phi : {sa.begin, sa.begin + sa.span})
        reach = std::max(reach, (sa.centre + rho * Vec2(std::cos(phi), std::sin(phi)) - middle).norm());
    near.clear();
    regions_around(second, middle - second_centre, reach + separation, [&](RegionId b) {
      if (sector_distance(sa, region_sector(second, b, second_centre)) < separation) near.push_back(b);
    });
    std::sort(near.begin(), near.end());
    for (const RegionId b : near) pairs.emplace_back(a, b);
  }
  return pairs;  // in increasing (a, b)
}

}  // namespace abstraction
