#pragma once
// The diagnoser of Sampath et al. 1995 in the form of Cassandras & Lafortune (2nd ed.,
// 2.5.3): the observer of the automaton with each state labelled by the fault classes its
// run has had, each diagnoser state a set of (state, label) pairs closed under
// unobservable moves. The labelled automaton has up to n 2^k states for k classes, the
// diagnoser up to 2 to that many, built by the subset construction.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/diagnosability.h"
#include "des/checks/supervision.h"
#include "des/core/automaton.h"

namespace des {

struct DiagnoserRequest {
  const Automaton* automaton = nullptr;
  std::vector<FaultClass> faults;
  /// `observable`: exactly these events observable, else the automaton's attributes.
  EventOverrides events;
  std::string fault_source = "fault";  // how messages name the fault classes' list
  /// 0: none. Bounds the labelled states and the diagnoser's states (ResourceLimit beyond).
  std::size_t max_states = 0;
};

/// What a diagnoser state says of each fault class: certainly occurred (every pair's
/// label has it), possibly (some), or not (none).
enum class Diagnosis : std::uint8_t { normal, faulty, uncertain };

struct DiagnoserResult {
  /// Over the observable events, states numbered breadth-first; named by their pairs in
  /// the order of state ids and labels, "{1N,3F}" (N: no fault; else the classes of the
  /// label joined by '+', "4A+B"), up to kMaxNamedSubsets states, anonymous beyond.
  Automaton diagnoser;
  std::vector<std::string> class_names;
  /// Per diagnoser state: the classes certain to have occurred and those that only may
  /// have (bit i: class i).
  std::vector<std::uint32_t> certain, possible;
  /// The pairs of diagnoser state x: states[offsets[x], offsets[x+1]) with their labels.
  std::vector<std::uint64_t> offsets;
  std::vector<StateId> states;
  std::vector<std::uint32_t> labels;
  std::size_t labelled_states = 0;  // reachable (state, label) pairs of the automaton
  std::vector<std::string> input_states;  // the automaton's state labels, for the report

  /// normal: no class possible or certain; faulty: some class certain and none only
  /// possible; uncertain: some class only possible.
  Diagnosis diagnosis(StateId x) const;
};

/// InputError as fault_model raises for the fault classes and the observable events.
DiagnoserResult build_diagnoser(const DiagnoserRequest& request);

/// des diagnoser --stats without times: states, transitions, labelled_states, classes,
/// and how many states are normal, faulty, uncertain.
nlohmann::json stats_json(const DiagnoserResult& result);

/// des diagnoser's report: the stats and, per diagnoser state in id order, name,
/// diagnosis ("normal", "faulty", "uncertain"), certain and possible (class names) and
/// pairs ([state, [classes]]).
nlohmann::json to_json(const DiagnoserResult& result);

}  // namespace des
