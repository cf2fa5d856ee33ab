// des check's workflow, shared by the des command and the Python module: each property's
// check with its options and its report.

#include "des/checks/check_property.h"

#include "des/checks/control_consistency.h"
#include "des/checks/control_equivalence.h"
#include "des/checks/controllability.h"
#include "des/checks/language.h"
#include "des/checks/natural_observer.h"
#include "des/checks/nonblocking.h"
#include "des/checks/normality.h"
#include "des/checks/observability.h"
#include "des/checks/supervision.h"
#include "des/support/error.h"
#include "des/symbolic/symbolic_checks.h"

namespace des {

namespace {

constexpr Property kProperties[] = {Property::controllable,   Property::normal,
                                    Property::observable,     Property::nonblocking,
                                    Property::nonconflicting, Property::equivalent,
                                    Property::control_equivalent, Property::diagnosable,
                                    Property::observer,       Property::occ,
                                    Property::lcc};

const Automaton& required(const Automaton* automaton, const char* what, Property property) {
  if (!automaton)
    throw ModelError(std::string("check ") + property_name(property) + " needs " + what);
  return *automaton;
}

void require_inputs(const CheckRequest& request, std::size_t least, std::size_t most) {
  const std::size_t n = request.inputs.size();
  if (n < least || n > most)
    throw ModelError(std::string("check ") + property_name(request.property) + ": " +
                     std::to_string(n) + " automata given");
}

// The first class that fails gives the witness: its faulty run and the fault-free run
// with its observations, each with its cycle once.
Verdict diagnosability_verdict(const DiagnosabilityResult& result) {
  Verdict verdict;
  std::vector<std::string> failing;
  for (const ClassDiagnosis& c : result.classes) {
    if (c.diagnosable) continue;
    if (failing.empty()) {
      verdict.witness = c.faulty.prefix;
      verdict.witness.insert(verdict.witness.end(), c.faulty.cycle.begin(), c.faulty.cycle.end());
      verdict.look_alike = c.normal.prefix;
      verdict.look_alike.insert(verdict.look_alike.end(), c.normal.cycle.begin(), c.normal.cycle.end());
      const auto events = [](std::size_t k) {
        return std::to_string(k) + (k == 1 ? " event" : " events");
      };
      verdict.explanation =
          "after a fault of class '" + c.name + "' the witness can repeat its last " +
          events(c.faulty.cycle.size()) +
          (c.unobservable_cycle ? ", all unobservable," : "") +
          " without end while the fault-free look-alike, repeating its last " +
          events(c.normal.cycle.size()) + ", is observed the same";
    }
    failing.push_back(c.name);
  }
  verdict.holds = failing.empty();
  if (failing.size() > 1) {
    std::string also;
    for (std::size_t i = 1; i < failing.size(); ++i) also += (i > 1 ? ", '" : " '") + failing[i] + "'";
    verdict.explanation += "; classes not diagnosable besides:" + also;
  }
  return verdict;
}

Verdict supervised(const CheckRequest& request) {
  const Automaton& supervisor = required(request.supervisor, "a supervisor", request.property);
  const Alphabet alphabet = supervision_alphabet(request.plants, supervisor, request.events);
  if (request.property == Property::controllable) {
    ControllabilityOptions options;
    options.max_states = request.max_states;
    options.alphabet = &alphabet;
    return is_controllable(request.plants, supervisor, options);
  }
  require_plant_events(request.plants, supervisor, request.names.supervisor);
  ObservationOptions options;
  options.max_states = request.max_states;
  options.alphabet = &alphabet;
  options.closed_only = request.closed_only;
  return request.property == Property::normal ? is_normal(request.plants, supervisor, options)
                                              : is_observable(request.plants, supervisor, options);
}

// observer, occ, lcc: the one automaton's projection onto the kept events.
ProjectionVerdict projection_check(const CheckRequest& request) {
  require_inputs(request, 1, 1);
  const Automaton& a = *request.inputs.front();
  const std::vector<std::uint8_t> kept = kept_event_mask(a, request.keep, request.keep_source);
  if (request.property == Property::observer)
    return check_natural_observer(
        a, kept, request.closed_only ? ObserverLanguage::closed : ObserverLanguage::marked,
        request.max_states);
  Alphabet alphabet = a.alphabet();
  if (request.events.controllable)
    set_controllable(alphabet, *request.events.controllable, request.events.controllable_source);
  const std::vector<std::uint8_t> controllable = controllable_event_mask(alphabet);
  return request.property == Property::occ
             ? check_output_control_consistency(a, kept, controllable)
             : check_local_control_consistency(a, kept, controllable);
}

}  // namespace

const char* property_name(Property property) {
  switch (property) {
    case Property::controllable: return "controllable";
    case Property::normal: return "normal";
    case Property::observable: return "observable";
    case Property::nonblocking: return "nonblocking";
    case Property::nonconflicting: return "nonconflicting";
    case Property::equivalent: return "equivalent";
    case Property::control_equivalent: return "control-equivalent";
    case Property::diagnosable: return "diagnosable";
    case Property::observer: return "observer";
    case Property::occ: return "occ";
    case Property::lcc: return "lcc";
  }
  return "";
}

Property parse_property(const std::string& name, const std::string& source) {
  for (Property p : kProperties)
    if (name == property_name(p)) return p;
  throw InputError(source, "",
                   "unknown property '" + name +
                       "' (expected controllable, normal, observable, nonblocking, "
                       "nonconflicting, equivalent, control-equivalent, diagnosable, observer, occ or "
                       "lcc)");
}

CheckResult check_property(const CheckRequest& request) {
  CheckResult result;
  result.property = request.property;
  result.names = request.names;
  switch (request.property) {
    case Property::controllable: {
      std::vector<const Automaton*> components = request.plants;
      components.push_back(&required(request.supervisor, "a supervisor", request.property));
      if (use_symbolic(request.engine.engine, components, &result.engine_note)) {
        const Alphabet alphabet =
            supervision_alphabet(request.plants, *request.supervisor, request.events);
        ControllabilityOptions options;
        options.alphabet = &alphabet;
        result.verdict = symbolic_is_controllable(request.plants, *request.supervisor, options,
                                                  request.engine.symbolic);
      } else {
        result.verdict = supervised(request);
      }
      break;
    }
    case Property::normal:
    case Property::observable:
      result.verdict = supervised(request);
      break;
    case Property::control_equivalent: {
      const Automaton& supervisor = required(request.supervisor, "a supervisor", request.property);
      const Automaton& reduced = required(request.reduced, "a reduced supervisor", request.property);
      const SupervisedPlant plant = supervised_plant(request.plants, {&supervisor, &reduced});
      result.verdict = control_equivalent(plant.plants, supervisor, reduced, request.max_states);
      break;
    }
    case Property::nonblocking:
      require_inputs(request, 1, 1);
      result.verdict = use_symbolic(request.engine.engine, request.inputs, &result.engine_note)
                           ? symbolic_is_nonconflicting(request.inputs, request.engine.symbolic)
                           : is_nonblocking(*request.inputs.front());
      break;
    case Property::nonconflicting: {
      require_inputs(request, 1, static_cast<std::size_t>(-1));
      // With the symbolic engine the BDDs decide first; the subset search and what they
      // cannot do (a full node table) fall to the explicit and compositional checks, and
      // the other way round without it.
      NonconflictOptions options;
      options.max_states = request.max_states;
      options.symbolic = request.engine.symbolic;
      if (use_symbolic(request.engine.engine, request.inputs, &result.engine_note))
        options.engines = NonconflictEngines::symbolic_first;
      result.nonconflict = check_nonconflict(request.inputs, options);
      if (result.nonconflict->verdict == ConflictVerdict::unknown)
        throw ResourceLimit("nonconflicting: " + result.nonconflict->detail.explanation);
      result.verdict = result.nonconflict->detail;
      result.verdict.holds = result.nonconflict->verdict == ConflictVerdict::nonconflicting;
      break;
    }
    case Property::equivalent: {
      require_inputs(request, 2, 2);
      LanguageOptions options;
      options.max_states = request.max_states;
      result.verdict = languages_equal(*request.inputs[0], *request.inputs[1], options);
      break;
    }
    case Property::diagnosable:
      require_inputs(request, 1, 1);
      result.diagnosability = diagnosability(
          *request.inputs.front(),
          fault_model(*request.inputs.front(), request.faults, request.events, request.fault_source),
          request.max_states);
      result.verdict = diagnosability_verdict(*result.diagnosability);
      break;
    case Property::observer:
    case Property::occ:
    case Property::lcc: {
      ProjectionVerdict checked = projection_check(request);
      result.verdict = std::move(checked.verdict);
      result.projection = std::move(checked.projection);
      result.continuation = std::move(checked.continuation);
      break;
    }
  }
  return result;
}

namespace {

// The conflicting subset as the caller names the inputs, else by position.
nlohmann::json subset_json(const CheckResult& result) {
  nlohmann::json subset = nlohmann::json::array();
  for (std::size_t i : result.nonconflict->subset)
    subset.push_back(result.names.inputs.empty() ? nlohmann::json(i)
                                                 : nlohmann::json(result.names.inputs.at(i)));
  return subset;
}

}  // namespace

nlohmann::json to_json(const CheckResult& result) {
  const Verdict& verdict = result.verdict;
  nlohmann::json line = {{"property", property_name(result.property)}, {"holds", verdict.holds}};
  if (result.nonconflict) line["method"] = result.nonconflict->method;
  if (result.diagnosability) line.update(to_json(*result.diagnosability));
  if (verdict.holds) return line;
  line["witness"] = verdict.witness;
  line["explanation"] = verdict.explanation;
  if (result.property == Property::normal || result.property == Property::observable ||
      result.property == Property::diagnosable || result.property == Property::observer)
    line["look_alike"] = verdict.look_alike;
  if (result.property == Property::observer || result.property == Property::occ ||
      result.property == Property::lcc)
    line["projection"] = result.projection;
  if (result.property == Property::observer || result.property == Property::lcc)
    line["continuation"] = result.continuation;
  if (result.nonconflict) {
    if (!result.nonconflict->witness_known) line["witness"] = nullptr;
    line["conflicting_subset"] = subset_json(result);
    line["subset_witness"] = result.nonconflict->subset_detail.witness;
  }
  return line;
}

std::string failure_message(const CheckResult& result) {
  if (result.verdict.holds) return {};
  std::string message = std::string(property_name(result.property)) +
                        ": does not hold: " + result.verdict.explanation;
  if (result.nonconflict && !result.nonconflict->subset.empty()) {
    message += "; these conflict by themselves:";
    for (const nlohmann::json& member : subset_json(result))
      message += ' ' + (member.is_string() ? member.get<std::string>() : member.dump());
  }
  return message;
}

}  // namespace des
