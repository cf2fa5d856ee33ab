#pragma once
// des reduce's workflow, shared by the des command and the Python module: supervisor
// reduction (des/synthesis/supervisor_reduction.h) of a supervisor of plant events, with
// the caller's controllable events, and the sizes it reports. The cost is the reduction's.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/synthesis/supervisor_reduction.h"

namespace des {

struct ReductionRequest {
  std::vector<const Automaton*> plants;
  const Automaton* supervisor = nullptr;
  EventOverrides events;  // the controllable events written into the result
  std::size_t max_states = 0;  // bound on plant x supervisor; ResourceLimit beyond
  std::string supervisor_name = "supervisor";  // how messages name the supervisor
};

/// InputError naming the supervisor when it has an event no plant component has.
ReductionResult reduce_supervisor(const ReductionRequest& request);

/// The sizes of des reduce --stats: supervisor_states, live_states, product_states,
/// states, transitions, marked, merge_tests, merges, merge_order (no times).
nlohmann::json to_json(const ReductionResult& result);

}  // namespace des
