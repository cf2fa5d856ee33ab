#pragma once
// A supervisor as control data over the composed state of its components, the result of
// symbolic synthesis that the guard writers, the supervisor interface and the team's
// controller read: the guards and the reachable set as one plain decision diagram.

#include <cstdint>
#include <string>
#include <vector>

#include "des/core/alphabet.h"
#include "des/core/automaton.h"
#include "des/symbolic/decision_diagram.h"

namespace des {

/// A supervisor as control data over the composed state of its components (plants, then
/// specifications): a controllable event is enabled where every component that has it
/// can move and its guard holds; an uncontrollable one wherever every component can.
struct SymbolicSupervisor {
  std::vector<std::string> component_names;
  std::vector<StateId> component_states;  // states per component
  std::size_t num_plants = 0;
  Alphabet alphabet;  // the union, with controllability
  DecisionDiagram diagram;
  /// The supervisor's composed states (reachable under control).
  std::uint32_t states = DecisionDiagram::kFalse;
  struct Guard {
    EventId event;
    std::uint32_t root;
  };
  /// One per controllable event some component has, in event order. Guards are exact on
  /// the supervisor's states where the components enable the event; elsewhere they are
  /// whatever keeps the diagram small (Coudert & Madre's restrict).
  std::vector<Guard> guards;
};

}  // namespace des
