#pragma once
// The polar partition of the follower's relative motion space (Karimoddini et al.,
// Section II-A): rings r_i = Rm/(nr-1)(i-1), sectors theta_j = 2pi/(ntheta-1)(j-1), and
// the (nr-1)(ntheta-1) regions R_ij between them. Point location is O(1).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace abstraction {

using Vec2 = Eigen::Vector2d;
using RegionId = std::uint32_t;

/// 0-based ring and sector of a region; the paper's R_ij is {ring = i-1, sector = j-1}.
struct RegionIndex {
  int ring = 0;
  int sector = 0;
  friend bool operator==(RegionIndex a, RegionIndex b) {
    return a.ring == b.ring && a.sector == b.sector;
  }
};

/// The four edges of a region (Fig. 1(b)): E_r+ is the outer arc (v1, v3), E_r- the
/// inner arc (v0, v2), E_theta+ the ray at theta_{j+1} (v2, v3), E_theta- the ray at
/// theta_j (v0, v1).
enum class Edge : std::uint8_t { r_plus, r_minus, theta_plus, theta_minus };
inline constexpr std::array<Edge, 4> kEdges = {Edge::r_plus, Edge::r_minus, Edge::theta_plus,
                                               Edge::theta_minus};
/// The two vertices (indices into the v0..v3 numbering of equation (4)) of each edge.
std::array<int, 2> edge_vertices(Edge edge);
/// The two edges incident with vertex m (0..3).
std::array<Edge, 2> vertex_edges(int m);
/// "E_r+", "E_r-", "E_theta+", "E_theta-".
const char* edge_name(Edge edge);
/// Whether the edge is an arc (E_r+, E_r-), whose outer normal varies along it.
inline bool is_arc(Edge edge) { return edge == Edge::r_plus || edge == Edge::r_minus; }

/// Points built on a boundary (r = k dr, theta = k dtheta) come back from sqrt and
/// atan2 a few ulps off; a quotient r / dr or theta / dtheta within this relative
/// distance below an integer is taken as that integer, so such points go to the region
/// the ownership rule names (locate). Public so that generated code snaps alike.
inline constexpr double kBoundarySnap = 8 * 2.220446049250313e-16;

struct PolarPoint {
  double r = 0;
  double theta = 0;  // in [0, 2pi)
};
PolarPoint to_polar(const Vec2& x);

class PolarPartition {
 public:
  /// Throws std::invalid_argument unless Rm > 0 and finite, nr >= 2 and ntheta >= 3.
  PolarPartition(double Rm, int nr, int ntheta);

  double horizon() const { return Rm_; }
  int nr() const { return nr_; }
  int ntheta() const { return ntheta_; }
  int num_rings() const { return nr_ - 1; }
  int num_sectors() const { return ntheta_ - 1; }
  std::size_t num_regions() const {
    return static_cast<std::size_t>(num_rings()) * static_cast<std::size_t>(num_sectors());
  }
  double ring_width() const { return dr_; }
  double sector_width() const { return dtheta_; }
  /// r of ring boundary k = 0..nr-1 (the paper's r_{k+1}); radius(0) = 0.
  double radius(int k) const { return dr_ * k; }
  /// theta of sector boundary k = 0..ntheta-1 (the paper's theta_{k+1}); angle(ntheta-1) = 2pi.
  double angle(int k) const { return dtheta_ * k; }

  RegionId id(RegionIndex index) const {
    return static_cast<RegionId>(index.ring * num_sectors() + index.sector);
  }
  RegionIndex index(RegionId id) const {
    return {static_cast<int>(id) / num_sectors(), static_cast<int>(id) % num_sectors()};
  }
  /// "R_i_j" with the paper's 1-based i and j.
  std::string region_name(RegionId id) const;

  /// Cartesian vertices v0 = (r_i, theta_j), v1 = (r_{i+1}, theta_j), v2 = (r_i,
  /// theta_{j+1}), v3 = (r_{i+1}, theta_{j+1}); in ring 1, v0 = v2 = the origin.
  std::array<Vec2, 4> vertices(RegionId id) const;

  /// The region that owns x, or nullopt when |x| > Rm. Ownership of boundary points:
  /// r in [r_i, r_{i+1}) and theta in [theta_j, theta_{j+1}), except that the horizon
  /// circle |x| = Rm belongs to the outer ring, and the origin to R_1_1.
  std::optional<RegionId> locate(const Vec2& x) const;
  /// locate for a point already converted by to_polar, so that a caller that also needs
  /// its local coordinates pays for the conversion (sqrt, atan2) once.
  std::optional<RegionId> locate_polar(const PolarPoint& p) const;
  /// Whether x lies inside region id by more than rounding can blur (a relative 1e-12 of
  /// the radii and of |x| off the rays), so that locate(x) == id; false near an edge and
  /// at the origin, where only locate decides. No atan2: r^2 against the radii, cross
  /// products against the rays, which is why a sampled check tests every step this way.
  bool surely_in(RegionId id, const Vec2& x) const;

  /// The region across `edge`; nullopt across E_r+ of the outer ring (the outside) and
  /// across E_r- of ring 1 (the origin, not an edge). Sectors wrap around 2pi.
  std::optional<RegionId> neighbour(RegionId id, Edge edge) const;

  /// The outer unit normal of `edge` at polar angle phi (phi in [theta_j, theta_{j+1}]
  /// for arcs; ignored for rays): E_r+ (cos phi, sin phi), E_r- -(cos phi, sin phi),
  /// E_theta+ at angle theta_{j+1} + pi/2, E_theta- at angle theta_j - pi/2.
  Vec2 outer_normal(RegionId id, Edge edge, double phi) const;

  /// Local coordinates of equation (4): lambda_r = (r - r_i)/(r_{i+1} - r_i) and
  /// lambda_theta = (theta - theta_j)/(theta_{j+1} - theta_j), with theta unwrapped into
  /// the region's sector (so a point just below 2pi in the last sector gets ~1, and
  /// theta = 0 seen from the last sector gets 1). Not clamped: outside the region they
  /// leave [0, 1], which is how crossings are found.
  std::array<double, 2> local_coordinates(RegionId id, const Vec2& x) const;
  /// local_coordinates for a point already converted by to_polar.
  std::array<double, 2> local_coordinates_polar(RegionId id, const PolarPoint& p) const {
    return local_coordinates_polar(index(id), p);
  }
  /// The same for the region's index, which a caller asking often about one region keeps.
  std::array<double, 2> local_coordinates_polar(const RegionIndex& at, const PolarPoint& p) const;

 private:
  double Rm_;
  int nr_, ntheta_;
  double dr_, dtheta_;
  // Local coordinates multiply by these, a division costing several multiplications:
  // they are clamped or compared with a tolerance, never used to own a boundary point.
  double inverse_dr_, inverse_dtheta_;
  std::vector<Vec2> rays_;  // unit vectors at angle(k), k = 0..ntheta-1 (the last one the first)
};

}  // namespace abstraction
