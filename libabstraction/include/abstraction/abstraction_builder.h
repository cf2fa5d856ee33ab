#pragma once
// The finite abstraction of the polar partition as libdes automata: the plant (decision,
// moving and hold states per region, detection events), the formation specification,
// and the leader's forbidden regions (Karimoddini et al., Sections II-III).
// O(regions) states and transitions, built in two linear passes (sizes, then the rows in
// place), the event names meanwhile on a second thread for large partitions.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "abstraction/certification.h"
#include "abstraction/polar_partition.h"
#include "des/automaton.h"

namespace abstraction {

/// Event names. Labels use label_name(); detections are "d_i_j" (1-based ring i and
/// sector j), the exit through the horizon "d_out", the leader alarm "Ob".
std::string detection_event(const PolarPartition& partition, RegionId id);
inline constexpr const char* kOutsideEvent = "d_out";
inline constexpr const char* kObstacleEvent = "Ob";

/// The Euclidean distance from `point` to the closed annular sector of region `id`; 0
/// inside it. O(1).
double region_distance(const PolarPartition& partition, RegionId id, const Vec2& point);

/// 1 for each region that the closed disc of `safety_radius` about `leader` (a relative
/// position) touches: the exact distance from the point to the closed annular sector is
/// <= safety_radius.
std::vector<std::uint8_t> forbidden_regions(const PolarPartition& partition, const Vec2& leader,
                                            double safety_radius);

/// 1 for each region R_ij, i > 1, that is not forbidden and whose inward neighbour
/// R_{i-1,j} is: entering it raises Ob.
std::vector<std::uint8_t> obstacle_regions(const PolarPartition& partition,
                                           const std::vector<std::uint8_t>& forbidden);

/// Where each kind of plant state lives, by region (des::kNoState where absent).
struct PlantLayout {
  des::StateId initial = des::kNoState;
  des::StateId outside = des::kNoState;
  std::vector<des::StateId> decision;   // D_i_j: the labels, or only Ob in obstacle regions
  std::vector<des::StateId> after_ob;   // A_i_j: the labels after Ob (obstacle regions only)
  std::vector<des::StateId> hold;       // H_i_j: after C0, no events
  /// M_i_j_<label>: after an exit label, only the detection into the neighbour across
  /// the exit edge (or d_out). Indexed [region][label]; kNoState for C0 and unavailable
  /// labels.
  std::vector<std::array<des::StateId, kNumLabels>> moving;
};

struct AbstractionOptions {
  /// 0-based target ring (the paper's ring 1 is 0).
  int target_ring = 0;
  /// Name the states (I, D_i_j, A_i_j, M_i_j_<label>, H_i_j, outside); off for very
  /// large partitions, where ids and the layout suffice.
  bool state_names = true;
};

struct Abstraction {
  /// Events: the five labels (controllable), every d_i_j, d_out and Ob (uncontrollable).
  /// The initial state offers d_i_j into every region that is not forbidden; D_i_j
  /// offers the available labels (only Ob in obstacle regions, then A_i_j offers them);
  /// C0 leads to H_i_j; an exit label to M_i_j_<label>, whose one event is the detection
  /// of the neighbour across the exit edge (d_out beyond the horizon; Cr- is never
  /// available in ring 1). Marked: the hold states of the target ring.
  des::Automaton plant;
  /// The formation specification over the same events, three states: "away" (initial),
  /// "target" (the last detection was in the target ring) and "formed" (C0 issued there;
  /// the only marked state). Detections into forbidden regions and d_out are never
  /// allowed; every other event is allowed where the plant can do it.
  des::Automaton spec;
  PlantLayout layout;
  std::vector<std::uint8_t> forbidden;
  std::vector<std::uint8_t> obstacle;
  /// 1 for each region of the target ring (the rule of fig3_supervisor needs it).
  std::vector<std::uint8_t> target;
};

/// Throws des::ModelError when every region of the target ring is forbidden (the
/// formation is impossible) or target_ring is out of range.
Abstraction build_abstraction(const PolarPartition& partition, const Certification& certification,
                              const std::vector<std::uint8_t>& forbidden,
                              const AbstractionOptions& options = {});

/// The supervisor of the paper's Fig. 3, generated for any partition from its rules: C0
/// in the target ring, Cr- elsewhere, Ctheta+ after Ob. It is the part of the plant
/// reachable when each decision state keeps only its rule's label (a rule whose label
/// is unavailable leaves that decision state without events).
des::Automaton fig3_supervisor(const Abstraction& abstraction);

}  // namespace abstraction
