#pragma once
// A verifier task's results and their byte form, every field exact (the counterexamples'
// optional wind and seeds included), for the verifier's all-gather over a process group.
// O(trace lengths + destinations).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "abstraction/verification/verifier.h"
#include "des/support/byte_codec.h"

namespace abstraction {

/// What one task of a check (a region and label, or a closed-loop run) found.
struct TaskResult {
  std::size_t trajectories = 0;
  double largest_exit_time = 0;
  double largest_ratio = 0;
  std::vector<std::int64_t> destinations;  // distinct, as observed
  std::size_t violations = 0;
  std::vector<Counterexample> examples;
  // Closed loop only.
  bool ran = false;
  double largest_step = 0, largest_step_ratio = 0, reach = 0, reach_bound = 0;
};

void put_counterexample(des::ByteWriter& writer, const Counterexample& example);
/// Throws std::runtime_error on bytes put_counterexample did not write.
Counterexample read_counterexample(des::ByteReader& reader);

void put_task(des::ByteWriter& writer, const TaskResult& task);
/// Throws std::runtime_error on bytes put_task did not write.
TaskResult read_task(des::ByteReader& reader);

}  // namespace abstraction
