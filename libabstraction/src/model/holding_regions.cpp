// The holding regions of a team's followers and the search for a pair apart, see
// holding_regions.h.

#include "model/holding_regions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "abstraction/model/leader_geometry.h"
#include "abstraction/partition/sector_distance.h"
#include "des/support/constants.h"

namespace abstraction {

namespace {

using des::kPi;

// Holding regions [lo, hi) of one follower.
struct Run {
  const HoldingRegions* of;
  std::size_t lo, hi;
  std::size_t size() const { return hi - lo; }
  double mid_angle(std::size_t k) const {
    return of->partition->angle(of->sectors[k]) + of->partition->sector_width() / 2;
  }
  // From the first sector's middle to the last one's, in [0, 2pi).
  double extent() const { return mid_angle(hi - 1) - mid_angle(lo); }
};

struct Disc {
  Vec2 centre;
  double radius;
};

// A disc that holds the points at distance rho from the run's centre at the middle
// angle of each of its sectors (an arc; when it spans at most pi, the disc on its chord).
Disc arc_disc(const Run& run, double rho) {
  const double e = run.extent();
  if (e > kPi) return {run.of->centre, rho};
  const double middle = run.mid_angle(run.lo) + e / 2;
  return {run.of->centre + rho * std::cos(e / 2) * Vec2(std::cos(middle), std::sin(middle)),
          rho * std::sin(e / 2)};
}

// At least the distance of every pair of sectors, one of each run. Each sector holds
// its points at the middle angle on the inner arc, halfway out and on the outer arc, so
// two sectors are no farther apart than any such point of one from any of the other;
// of the nine choices of radii, the least bound is the tightest. Raised by the rounding
// of its terms (a few ulps of the magnitudes involved), so that it stays a bound.
double farthest_bound(const Run& a, const Run& b) {
  const auto radii = [](const Run& run) {
    const double inner = run.of->partition->radius(run.of->ring);
    const double outer = run.of->partition->radius(run.of->ring + 1);
    return std::array<double, 3>{inner, (inner + outer) / 2, outer};
  };
  double best = std::numeric_limits<double>::infinity();
  for (const double ra : radii(a))
    for (const double rb : radii(b)) {
      const Disc da = arc_disc(a, ra), db = arc_disc(b, rb);
      const double terms = da.centre.norm() + db.centre.norm() + da.radius + db.radius;
      best = std::min(best,
                      (da.centre - db.centre).norm() + da.radius + db.radius + 1e-13 * terms);
    }
  return best;
}

// The run as one annular sector, when its sectors are adjacent and span at most pi.
std::optional<AnnularSector> as_one_sector(const Run& run) {
  const PolarPartition& p = *run.of->partition;
  const int first = run.of->sectors[run.lo], last = run.of->sectors[run.hi - 1];
  const double span = (last - first + 1) * p.sector_width();
  if (static_cast<std::size_t>(last - first + 1) != run.size() || span > kPi) return std::nullopt;
  AnnularSector sector = region_sector(p, p.id({run.of->ring, first}), run.of->centre);
  sector.span = span;
  return sector;
}

double region_pair_distance(const HoldingRegions& a, std::size_t k, const HoldingRegions& b,
                            std::size_t l) {
  const PolarPartition &p = *a.partition, &q = *b.partition;
  return sector_distance(region_sector(p, p.id({a.ring, a.sectors[k]}), a.centre),
                         region_sector(q, q.id({b.ring, b.sectors[l]}), b.centre));
}

// Whether some sector of `a` and some of `b` lie at least `apart` from each other, by
// halving the runs: a pair of runs is settled at once when even its farthest bound
// falls short (no pair qualifies) or its union sectors are that far apart (every pair
// does). A clear answer is found after a few splits even on rings of 10^5 sectors
// (tests/abstraction/team_scenario_test.cpp); where the bound is loose, as between
// the apexes of two first rings at a separation just below their distance, runs are
// split down to single sectors and the cost nears the product of the rings' sizes.
bool some_pair_apart(const Run& a, const Run& b, double apart) {
  if (a.size() == 0 || b.size() == 0) return false;
  if (farthest_bound(a, b) < apart) return false;
  const bool single = a.size() == 1 && b.size() == 1;
  bool whole = single;
  if (!single) {
    const std::optional<AnnularSector> sa = as_one_sector(a), sb = as_one_sector(b);
    whole = sa && sb && sector_distance(*sa, *sb) >= apart;
  }
  // The decision is the pairwise distance itself, so that a union rounding the other
  // way cannot contradict it.
  if (whole && region_pair_distance(*a.of, a.lo, *b.of, b.lo) >= apart) return true;
  if (single) return false;
  const bool split_a = b.size() == 1 || (a.size() > 1 && a.extent() >= b.extent());
  const Run& whole_run = split_a ? a : b;
  const std::size_t middle = whole_run.lo + whole_run.size() / 2;
  Run first = whole_run, second = whole_run;
  first.hi = middle;
  second.lo = middle;
  const auto with = [&](const Run& half) {
    return split_a ? std::make_pair(half, b) : std::make_pair(a, half);
  };
  std::pair<Run, Run> near = with(first), far = with(second);
  // The half that may lie farther away is the likelier to hold a pair far enough apart.
  if (farthest_bound(near.first, near.second) > farthest_bound(far.first, far.second))
    std::swap(near, far);
  return some_pair_apart(far.first, far.second, apart) ||
         some_pair_apart(near.first, near.second, apart);
}

}  // namespace

HoldingRegions holding_regions(const Scenario& scenario, const Vec2& offset) {
  const PolarPartition& p = scenario.partition;
  HoldingRegions holding{&p, scenario.target_ring, offset, {}};
  for (int sector = 0; sector < p.num_sectors(); ++sector)
    if (region_distance(p, p.id({scenario.target_ring, sector}), scenario.leader) > scenario.safety_radius)
      holding.sectors.push_back(sector);
  return holding;
}

bool some_holding_pair_apart(const HoldingRegions& a, const HoldingRegions& b, double apart) {
  return some_pair_apart(Run{&a, 0, a.sectors.size()}, Run{&b, 0, b.sectors.size()}, apart);
}

}  // namespace abstraction
