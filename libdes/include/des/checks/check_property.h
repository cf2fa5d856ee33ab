#pragma once
// One entry point per property that des check and the Python module's des.check decide:
// the request maps each property to its check (the engine chosen as
// des/symbolic/engine_choice.h says), and the result gives the one JSON line and the one
// message of both front ends. The cost is the chosen check's.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/diagnosability.h"
#include "des/checks/nonconflict.h"
#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/core/verdict.h"
#include "des/symbolic/engine_choice.h"

namespace des {

enum class Property {
  controllable,
  normal,
  observable,
  nonblocking,
  nonconflicting,
  equivalent,
  control_equivalent,
  diagnosable,
  observer,
  occ,
  lcc,
};

/// "controllable", ..., "control-equivalent", "diagnosable": the names of des check's subcommands.
const char* property_name(Property property);
/// The property of that name; InputError(source, "", ...) listing the names otherwise.
Property parse_property(const std::string& name, const std::string& source);

/// How messages and the report name the inputs: the command names files, Python its
/// arguments.
struct CheckNames {
  std::string supervisor = "supervisor", reduced = "reduced";
  /// The names of `inputs` in the conflicting subset; when empty, their positions.
  std::vector<std::string> inputs;
};

struct CheckRequest {
  Property property = Property::controllable;
  /// controllable, normal, observable, control-equivalent: the plant components and the
  /// supervisor (every one of its events a plant event, except for controllable).
  std::vector<const Automaton*> plants;
  const Automaton* supervisor = nullptr;
  const Automaton* reduced = nullptr;  // control-equivalent
  /// nonblocking: one automaton; nonconflicting: one or more; equivalent: two.
  std::vector<const Automaton*> inputs;
  /// controllable, normal, observable: the lists of controllable events and (normal,
  /// observable) observable events that replace the files' attributes.
  EventOverrides events;
  /// 0: none. Bounds the check's states or pairs (ResourceLimit beyond); the symbolic
  /// checks ignore it.
  std::size_t max_states = 0;
  /// observable: the closed-language condition alone; observer: the L(G)-observer in
  /// place of the Lm(G)-observer.
  bool closed_only = false;
  /// controllable, nonblocking, nonconflicting: the engine and its settings.
  EngineChoice engine;
  CheckNames names;
  /// diagnosable: one automaton in `inputs`, its fault classes, and how messages name
  /// their list; `events.observable` replaces the file's observability.
  std::vector<FaultClass> faults;
  std::string fault_source = "fault";
  /// observer, occ, lcc (one automaton in `inputs`, controllability from `events` for
  /// occ and lcc): the events the projection keeps, and how messages name that list.
  std::vector<std::string> keep;
  std::string keep_source = "keep";
};

struct CheckResult {
  Property property = Property::controllable;
  /// Whether the property holds, the witness and the explanation; for nonconflicting,
  /// the nonconflict verdict's detail.
  Verdict verdict;
  /// nonconflicting only: what decided it and the conflicting subset.
  std::optional<NonconflictResult> nonconflict;
  CheckNames names;
  /// When auto chose the symbolic engine, why; else empty.
  std::string engine_note;
  /// diagnosable only: the verdict of each fault class and the assumptions.
  std::optional<DiagnosabilityResult> diagnosability;
  /// observer, occ, lcc when they fail: the projection of the witness and (observer, lcc)
  /// the continuation of ProjectionVerdict.
  std::vector<std::string> projection, continuation;
};

/// Decides the property. Nonconflict left undecided within the bounds is a
/// ResourceLimit ("nonconflicting: undecided: ..."); the checks' own refusals stand.
CheckResult check_property(const CheckRequest& request);

/// des check's JSON line: property and holds; when it fails, witness and explanation
/// (and look_alike for normal, observable and observer; projection for observer, occ and
/// lcc, continuation for observer and lcc); for nonconflicting, method and, on a
/// conflict, conflicting_subset (by names, else positions) and subset_witness; for
/// diagnosable, whether or not it holds, the fields of to_json(DiagnosabilityResult), and
/// on failure look_alike (the fault-free run of the first class that fails).
nlohmann::json to_json(const CheckResult& result);

/// What the command says on stderr when the property fails, "P: does not hold: ..."
/// (with the conflicting subset for nonconflicting); empty when it holds.
std::string failure_message(const CheckResult& result);

}  // namespace des
