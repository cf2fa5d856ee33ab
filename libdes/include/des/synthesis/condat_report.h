#pragma once
// des condat's workflow, shared by the des command and the Python module: the control data
// of a supervisor (des/synthesis/control_data.h) with the caller's controllable events
// and, when asked, its P-supervisor (des/synthesis/observer_control.h), and their one
// JSON report. The cost is theirs.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/synthesis/control_data.h"
#include "des/synthesis/observer_control.h"

namespace des {

struct CondatRequest {
  std::vector<const Automaton*> plants;
  const Automaton* supervisor = nullptr;
  /// The controllable events and, for the observer, the observable ones.
  EventOverrides events;
  /// 0: none. Bounds the supervisor x plant pairs and, with the observer, the closed loop
  /// and the observer; ResourceLimit beyond.
  std::size_t max_states = 0;
  /// Also the controller that runs on observations; then every supervisor event must be
  /// a plant event.
  bool observer = false;
  std::string supervisor_name = "supervisor";  // how messages name the supervisor
};

struct CondatResult {
  /// The supervisor with the controllability in force.
  Automaton supervisor;
  ControlData data;
  std::optional<ObserverControl> observer;
};

CondatResult condat(const CondatRequest& request);

/// {"supervisor": name, "disabled": {state: [events]}} for the states that disable any,
/// with the observer when computed: its states, initial, marked, transitions (events
/// named), disabled and ambiguous events per observer state, and exact.
nlohmann::json to_json(const CondatResult& result);

}  // namespace des
