#pragma once
// Diagnosability of fault classes under natural projection (Sampath, Sengupta, Lafortune,
// Sinnamohideen & Teneketzis 1995), decided per class by the verifier of Yoo & Lafortune
// 2002 (Jiang, Huang, Chandra & Kumar 2001): O(n^2 m) per class for n states and m
// transitions of the automaton, usually far less, as only reachable pairs are built.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/checks/supervision.h"
#include "des/core/automaton.h"

namespace des {

/// A fault class: its name (empty: named by position, see fault_model) and its events.
struct FaultClass {
  std::string name;
  std::vector<std::string> events;
};

/// The values of --fault: "NAME=f1,f2" is the class NAME, "f1,f2" an unnamed class; one
/// class per value. InputError(source, "", ...) for a value without events or a name
/// that fault_model would refuse.
std::vector<FaultClass> parse_fault_classes(const std::vector<std::string>& values,
                                            const std::string& source);

/// The fault classes and the observation resolved against one automaton's alphabet.
struct FaultModel {
  /// In the order given; a single unnamed class is "F", else unnamed class i is "F<i>"
  /// (1-based).
  std::vector<std::string> class_names;
  /// Per event: bit i set iff the event is a fault of class i.
  std::vector<std::uint32_t> fault_mask;
  /// Per event: 1 iff observable.
  std::vector<std::uint8_t> observable;
};

/// Resolves `classes` on `automaton`'s alphabet, observability being its attributes or
/// exactly `events.observable` when given. InputError(fault_source, "", ...) naming the
/// fault event that the alphabet lacks or that is observable (a fault is unobservable
/// by definition), an empty or repeated class name, none or more than 32 classes;
/// InputError(events.observable_source, ...) for an unknown observable event.
FaultModel fault_model(const Automaton& automaton, const std::vector<FaultClass>& classes,
                       const EventOverrides& events, const std::string& fault_source);

/// A run that ends in a cycle, as strings: prefix, then cycle repeated without end.
struct Lasso {
  std::vector<std::string> prefix, cycle;
};

struct ClassDiagnosis {
  std::string name;
  std::vector<std::string> faults;
  bool diagnosable = true;
  /// When not diagnosable: a run with a fault of the class in its prefix whose cycle may
  /// be repeated any number of times, a fault-free run whose prefix and cycle have the
  /// same projections, and those projections.
  Lasso faulty, normal, observation;
  /// The faulty cycle has no observable event: after the fault the system can run on
  /// unobserved (a cycle of unobservable events, which Sampath et al. assume away).
  bool unobservable_cycle = false;
  /// Reachable states of this class's verifier.
  std::size_t verifier_states = 0;
};

struct DiagnosabilityResult {
  std::vector<ClassDiagnosis> classes;
  /// Sampath et al.'s assumptions, checked on the accessible part, not required: every
  /// accessible state has a transition (a string that stops has no long continuation,
  /// so a fault after which the system may stop satisfies the definition there
  /// vacuously), and no accessible cycle of unobservable events.
  bool live = true;
  std::vector<std::string> dead_end;  // when not live: a shortest string to a state without transitions
  bool unobservable_cycle = false;

  bool holds() const;
};

/// Decides each class: it is not diagnosable iff its verifier (pairs of a run that may
/// have the class's faults and a run that has none, moving together on observable events
/// and alone on unobservable ones) has a reachable cycle through pairs whose first run
/// has the fault that moves the first run. `max_states` > 0 bounds each verifier
/// (ResourceLimit beyond).
DiagnosabilityResult diagnosability(const Automaton& automaton, const FaultModel& faults,
                                    std::size_t max_states = 0);

/// The report of des check diagnosable beyond holds: classes (name, faults, diagnosable,
/// verifier_states and, when not diagnosable, reason, faulty, normal, observation as
/// {prefix, cycle}), live, dead_end (when not live), unobservable_cycle.
nlohmann::json to_json(const DiagnosabilityResult& result);

}  // namespace des
