#pragma once
// The finite abstraction of the polar partition as libdes automata (Karimoddini et al.,
// Sections II-III): the plant (decision, moving and hold states per region, detection
// events) and the formation specification. O(regions) states and transitions, written
// row by row through des::RowBuilder after one sizing pass.

#include <array>
#include <cstdint>
#include <vector>

#include "abstraction/certification/certification.h"
#include "abstraction/model/event_naming.h"
#include "abstraction/partition/polar_partition.h"
#include "des/core/automaton.h"

namespace abstraction {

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
  /// P_i_j of a team plant (abstraction/team/team_model.h): the start admitted in the
  /// region, before its detection. Empty in a single follower's plant.
  std::vector<des::StateId> started;
};

struct AbstractionOptions {
  /// 0-based target ring (the paper's ring 1 is 0).
  int target_ring = 0;
  /// Name the states (I, D_i_j, A_i_j, M_i_j_<label>, H_i_j, outside); off for very
  /// large partitions, where ids and the layout suffice.
  bool state_names = true;
};

/// The roles the leader and the mission give the regions, one flag per region.
struct FormationRegions {
  std::vector<std::uint8_t> forbidden;  // the leader's safety disc touches it
  std::vector<std::uint8_t> obstacle;   // entering it raises Ob (obstacle_regions)
  std::vector<std::uint8_t> target;     // it lies in the target ring
};

/// Throws des::ModelError when `forbidden` does not cover the partition, target_ring is
/// out of range or every region of the target ring is forbidden (the formation is
/// impossible). O(regions).
FormationRegions formation_regions(const PolarPartition& partition,
                                   std::vector<std::uint8_t> forbidden, int target_ring);

struct Abstraction : FormationRegions {
  /// Events with the ids of FormationEvents: the five labels (controllable), every
  /// d_i_j, d_out and Ob (uncontrollable). The initial state offers d_i_j into every
  /// region that is not forbidden; D_i_j offers the available labels (only Ob in
  /// obstacle regions, then A_i_j offers them); C0 leads to H_i_j; an exit label to
  /// M_i_j_<label>, whose one event is the detection of the neighbour across the exit
  /// edge (d_out beyond the horizon; Cr- is never available in ring 1). Marked: the hold
  /// states of the target ring.
  des::Automaton plant;
  /// The formation specification over the same events, three states: "away" (initial),
  /// "target" (the last detection was in the target ring) and "formed" (C0 issued there;
  /// the only marked state). Detections into forbidden regions and d_out are never
  /// allowed; every other event is allowed where the plant can do it.
  des::Automaton spec;
  PlantLayout layout;
};

/// The formation specification of Abstraction::spec over `alphabet`, the plant's (the
/// events of FormationEvents). O(regions).
des::Automaton formation_spec(const PolarPartition& partition, const FormationRegions& regions,
                              des::Alphabet alphabet);

/// Throws as formation_regions, and des::ModelError when the certification does not
/// cover the partition.
Abstraction build_abstraction(const PolarPartition& partition, const Certification& certification,
                              const std::vector<std::uint8_t>& forbidden,
                              const AbstractionOptions& options = {});

}  // namespace abstraction
