// The paper's vertex control values (Karimoddini et al., Section III-A): every vertex
// value has norm `speed` and an angle theta_j or theta_{j+1} shifted by alpha or
// pi -+ alpha, alpha = 0.5 |theta_j - theta_{j+1} + pi/2|. O(1) per table.

#include "abstraction/partition/vertex_controls.h"
#include "des/support/constants.h"

#include <cmath>
#include <stdexcept>

namespace abstraction {

namespace {

using des::kPi;

std::array<double, 4> paper_angles(Label label, double a, double b) {
  double alpha = 0.5 * std::abs(a - b + kPi / 2);
  switch (label) {
    case Label::C0: return {a + alpha, a + kPi - alpha, b - alpha, b + kPi + alpha};
    case Label::Cr_plus: return {a + alpha, a + alpha, b - alpha, b - alpha};
    case Label::Cr_minus: return {a + kPi - alpha, a + kPi - alpha, b + kPi + alpha,
                                  b + kPi + alpha};
    case Label::Ctheta_plus: return {a + alpha, a + kPi - alpha, b + alpha, b + kPi - alpha};
    case Label::Ctheta_minus: return {a - alpha, a + kPi + alpha, b - alpha, b + kPi + alpha};
  }
  throw std::invalid_argument("paper_vertex_table: not a label");
}

}  // namespace

VertexTable paper_vertex_table(const PolarPartition& partition, RegionId id, Label label,
                               double speed) {
  int sector = partition.index(id).sector;
  std::array<double, 4> angles =
      paper_angles(label, partition.angle(sector), partition.angle(sector + 1));
  VertexTable table;
  for (std::size_t m = 0; m < 4; ++m)
    table[m] = speed * Vec2(std::cos(angles[m]), std::sin(angles[m]));
  return table;
}

ControlTables::ControlTables(const PolarPartition& partition, double speed)
    : tables_(partition.num_regions() * kNumLabels) {
  // The paper's tables depend on the sector only: compute ring 1 and copy it outwards.
  const RegionId sectors = static_cast<RegionId>(partition.num_sectors());
  for (RegionId id = 0; id < sectors; ++id)
    for (Label label : kLabels) set_table(id, label, paper_vertex_table(partition, id, label, speed));
  for (RegionId id = sectors; id < partition.num_regions(); ++id)
    for (Label label : kLabels) set_table(id, label, table(id % sectors, label));
}

}  // namespace abstraction
