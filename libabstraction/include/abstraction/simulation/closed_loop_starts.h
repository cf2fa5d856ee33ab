#pragma once
// Where keyed closed-loop runs start and how long they fly, shared by des verify's closed
// loop and the flight campaign: points uniform over the horizon disc from 64-bit keys,
// and each start region's reach bound along the abstract path the controller takes from
// it. O(1) per point; O(regions x path length) for the bounds, once per supervisor.

#include <cstdint>
#include <vector>

#include "abstraction/control/controller.h"
#include "abstraction/model/formation_model.h"

namespace abstraction {

/// A number uniform in [0, 1) as the key is over 64-bit words: its top 53 bits.
double unit_interval(std::uint64_t key);

/// The start that `key` names, uniform over the horizon disc: radius Rm sqrt(U1) (just
/// inside the horizon), angle 2 pi U2, with U1 from the key and U2 from its splitmix64
/// successor.
Vec2 disc_start(const PolarPartition& partition, std::uint64_t key);

/// The reach bound of each start region, from the abstract path the controller takes
/// from it, fixed before any run: the exit-time bounds and transition times of its moves
/// until C0 in the target ring; infinite where that path does not form (a forbidden
/// region, a start the supervisor refuses, a path without a ranked label). A start is
/// admissible where its region's bound is finite. `planner` is reset for each region;
/// the model must be certified.
std::vector<double> reach_bounds(const FormationModel& model, Controller& planner);

/// How long a run from a start of reach bound `bound` flies: the scenario's duration, or
/// the bound with two transitions and a second to spare when that is longer.
double run_duration(double duration, double transition_time, double bound);

}  // namespace abstraction
