// The operations of the Python module des (docs/python.md): product, synthesis, the
// checks of des check, minimisation, projection, bisimulation, control data, reduction,
// info and the diagnoser. Each converts its arguments and calls the library's one entry
// point, whose report it returns as a dict.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "des/checks/bisimulation_report.h"
#include "des/checks/check_property.h"
#include "des/checks/diagnoser.h"
#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/io/synthesis_problem.h"
#include "des/operations/automaton_info.h"
#include "des/operations/determinize.h"
#include "des/operations/minimize.h"
#include "des/operations/observer_extension.h"
#include "des/operations/projection.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/synthesis/condat_report.h"
#include "des/synthesis/reduction_report.h"
#include "des/synthesis/synthesis_request.h"

namespace des::python {

namespace {

using EventList = std::optional<std::vector<std::string>>;

// The plant components, of which there must be one at least, as --plant requires.
// Copies of the automata of a Python argument, for a problem that owns its components.
std::vector<des::Automaton> copies(const py::sequence& automata, const char* argument) {
  std::vector<des::Automaton> out;
  for (const des::Automaton* automaton : automaton_list(automata, argument).pointers) out.push_back(*automaton);
  return out;
}

// A Python value (dicts, lists, strings, numbers) as the JSON json.dumps gives for it.
nlohmann::json json_value(const py::object& value) {
  return nlohmann::json::parse(py::module_::import("json").attr("dumps")(value).cast<std::string>());
}

// What a writer writes, as text.
template <typename Write>
std::string written(Write write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

AutomatonList plant_list(const py::object& plant) {
  AutomatonList plants = automaton_list(plant, "plant");
  if (plants.pointers.empty()) throw py::value_error("plant: expected at least one automaton");
  return plants;
}

// A supervisor argument: one des.Automaton, kept alive by the caller's reference.
const des::Automaton& one_automaton(const py::object& automaton, const char* argument) {
  if (!py::isinstance<des::Automaton>(automaton))
    throw py::type_error(std::string(argument) + ": expected a des.Automaton");
  return automaton.cast<const des::Automaton&>();
}

// The arguments of des.check, of which each property takes its own.
struct CheckArgs {
  py::tuple inputs;
  py::object plant, supervisor, reduced;
  EventList controllable, observable;
  std::size_t max_states = 0;
  bool closed_only = false;
  des::EngineSettings engine;
  py::object fault;  // diagnosable
  EventList keep;
};

// What a property takes, as the options of its des check subcommand.
struct CheckShape {
  des::Property property;
  std::size_t min_inputs, max_inputs;
  bool supervision, reduced, controllable, observable, bounded, engine, closed_only;
};

constexpr std::size_t kAnyNumber = static_cast<std::size_t>(-1);
constexpr CheckShape kCheckShapes[] = {
    {des::Property::controllable, 0, 0, true, false, true, false, true, true, false},
    {des::Property::normal, 0, 0, true, false, true, true, true, false, false},
    {des::Property::observable, 0, 0, true, false, true, true, true, false, true},
    {des::Property::nonblocking, 1, 1, false, false, false, false, false, true, false},
    {des::Property::nonconflicting, 1, kAnyNumber, false, false, false, false, true, true, false},
    {des::Property::equivalent, 2, 2, false, false, false, false, true, false, false},
    {des::Property::control_equivalent, 0, 0, true, true, false, false, true, false, false},
    {des::Property::diagnosable, 1, 1, false, false, false, true, true, false, false},
    {des::Property::observer, 1, 1, false, false, false, false, true, false, true},
    {des::Property::occ, 1, 1, false, false, true, false, false, false, false},
    {des::Property::lcc, 1, 1, false, false, true, false, false, false, false},
};

// fault=: a list of event names (one class), or a dict of class names to such lists, as
// the --fault values of des check diagnosable and des diagnoser.
std::vector<des::FaultClass> fault_classes(const py::object& fault) {
  const auto events = [](const py::handle& list) {
    if (py::isinstance<py::str>(list)) return std::vector<std::string>{list.cast<std::string>()};
    try {
      return list.cast<std::vector<std::string>>();
    } catch (const py::cast_error&) {
      throw py::type_error("fault: expected a list of event names or a dict of such lists");
    }
  };
  if (py::isinstance<py::dict>(fault)) {
    std::vector<des::FaultClass> classes;
    for (const auto& item : fault.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first)) throw py::type_error("fault: class names must be str");
      classes.push_back({item.first.cast<std::string>(), events(item.second)});
    }
    return classes;
  }
  return {{"", events(fault)}};
}

// The properties of a projection, which need keep= and alone take it.
bool takes_keep(des::Property property) {
  return property == des::Property::observer || property == des::Property::occ ||
         property == des::Property::lcc;
}

// Refuses, with TypeError, the arguments the property does not take and the missing ones.
void require_shape(des::Property property, const CheckArgs& args) {
  const CheckShape* shape = nullptr;
  for (const CheckShape& s : kCheckShapes)
    if (property == s.property) shape = &s;
  const std::string name = des::property_name(property);
  const auto refuse = [&](bool wrong, const std::string& what) {
    if (wrong) throw py::type_error("check('" + name + "'): " + what);
  };
  const std::size_t n = args.inputs.size();
  refuse(n < shape->min_inputs || n > shape->max_inputs,
         shape->max_inputs == 0 ? "takes no positional automata (give plant= and supervisor=)"
         : shape->min_inputs == shape->max_inputs
             ? "takes exactly " + std::to_string(shape->min_inputs) + " automata"
             : "takes one or more automata");
  const bool plant_given = !args.plant.is_none() || !args.supervisor.is_none();
  refuse(shape->supervision && (args.plant.is_none() || args.supervisor.is_none()),
         "needs plant= and supervisor=");
  refuse(!shape->supervision && plant_given, "takes no plant= or supervisor=");
  refuse(shape->reduced == args.reduced.is_none(),
         shape->reduced ? "needs reduced=" : "takes no reduced=");
  refuse(!shape->controllable && args.controllable, "takes no controllable=");
  refuse(!shape->observable && args.observable, "takes no observable=");
  refuse(!shape->bounded && args.max_states != 0, "takes no max_states=");
  refuse(!shape->closed_only && args.closed_only, "takes no closed_only=");
  const bool diagnosable = property == des::Property::diagnosable;
  refuse(diagnosable == args.fault.is_none(), diagnosable ? "needs fault=" : "takes no fault=");
  refuse(takes_keep(property) != args.keep.has_value(),
         takes_keep(property) ? "needs keep=" : "takes no keep=");
  const des::EngineSettings defaults;
  refuse(!shape->engine && (args.engine.engine != defaults.engine ||
                            args.engine.order != defaults.order ||
                            args.engine.schedule != defaults.schedule ||
                            args.engine.reorder || args.engine.max_nodes != 0),
         "takes no engine= or bdd_*=");
}

py::object run_check(const std::string& property_name, const CheckArgs& args) {
  const des::Property property = des::parse_property(property_name, "check");
  require_shape(property, args);
  des::CheckRequest request;
  request.property = property;
  request.events.controllable = args.controllable;
  request.events.observable = args.observable;
  request.max_states = args.max_states;
  request.closed_only = args.closed_only;
  request.engine = des::engine_choice(args.engine);
  if (args.keep) request.keep = *args.keep;
  AutomatonList plants, inputs;
  if (!args.plant.is_none()) {
    plants = plant_list(args.plant);
    request.plants = plants.pointers;
    request.supervisor = &one_automaton(args.supervisor, "supervisor");
    if (!args.reduced.is_none()) request.reduced = &one_automaton(args.reduced, "reduced");
  } else {
    inputs = automaton_list(args.inputs, "check");
    request.inputs = inputs.pointers;
  }
  if (!args.fault.is_none()) request.faults = fault_classes(args.fault);
  des::CheckResult result;
  {
    const LongCall call;
    result = des::check_property(request);
  }
  return to_python(des::to_json(result));
}

}  // namespace

void bind_operations(py::module_& m) {
  m.def(
      "compose",
      [](const py::sequence& automata, std::size_t max_states) {
        const AutomatonList list = automaton_list(automata, "compose");
        des::ProductOptions options;
        options.max_states = max_states;
        const LongCall call;
        return des::synchronous_product(list.pointers, options);
      },
      py::arg("automata"), py::arg("max_states") = 0,
      "The accessible synchronous product of the automata (max_states 0: unbounded).");

  m.def(
      "synth",
      [](const py::sequence& plants, const py::sequence& specs, bool closed,
         std::size_t max_states, const std::string& engine, const std::optional<std::string>& observation,
         const EventList& observable, const EventList& controllable, bool minimize, bool reduce,
         bool modular, unsigned threads, const std::string& bdd_order,
         const std::string& bdd_schedule, bool bdd_reorder, std::size_t bdd_nodes,
         const py::object& problem_path, const py::object& forbidden, bool dot, bool guards) {
        des::SynthesisProblem problem;
        if (!problem_path.is_none()) {
          const std::string file = path_string(problem_path);
          const LongCall call;
          problem = des::read_synthesis_problem_file(file);
        }
        des::add_components(problem, copies(plants, "synth plants"), copies(specs, "synth specs"),
                            "problem");
        if (problem.plants.empty()) throw py::value_error("synth: no plant: give plants= or problem=");
        if (!forbidden.is_none()) {
          const std::vector<des::ForbiddenStates> more =
              des::read_forbidden_states(json_value(forbidden), problem.plants, "forbidden");
          problem.forbidden.insert(problem.forbidden.end(), more.begin(), more.end());
        }
        if (controllable) problem.controllable = controllable;
        problem.closed |= closed;
        problem.minimize |= minimize;
        if (max_states != 0) problem.max_states = max_states;
        des::SynthesisRequest request = des::synthesis_request(problem);
        request.events.observable = observable;
        request.engine = des::engine_choice({engine, bdd_order, bdd_schedule, bdd_reorder, bdd_nodes});
        if (observation) {
          if (*observation != "normal" && *observation != "relative")
            throw py::value_error("observation must be 'normal' or 'relative', not '" + *observation + "'");
          request.observation = *observation == "normal" ? des::Observation::normal : des::Observation::relative;
        }
        if (modular && dot) throw py::value_error("dot=True draws one supervisor; not with modular=True");
        request.modular = modular;
        request.threads = threads;
        request.reduce = reduce;
        request.guards = guards;
        request.names = {"observation=", "observable=", "guards=True", "modular=True", "closed=True",
                         "reduce=True", "specs=", "engine=", "engine='symbolic'", "problem"};
        des::SynthesisResult result;
        {
          const LongCall call;
          result = des::synthesize(request);
        }
        py::dict stats = to_python(des::to_json(result, request));
        // Exact counts become Python integers, whatever their size.
        const py::object to_int = py::module_::import("builtins").attr("int");
        for (const auto& item : stats)
          if (py::isinstance<py::str>(item.second) && item.second.cast<std::string>().find_first_not_of("0123456789") == std::string::npos)
            stats[item.first] = to_int(item.second);
        if (modular) {
          py::list supervisors;
          for (des::LocalSupervisor& local : result.locals) supervisors.append(std::move(local.supervisor));
          return py::make_tuple(std::move(supervisors), std::move(stats));
        }
        if (!dot && !guards) return py::make_tuple(std::move(*result.supervisor), std::move(stats));
        py::dict drawings;
        if (dot) drawings["dot"] = written([&](std::ostream& out) { des::write_supervisor_dot(out, result, request); });
        if (guards) {
          drawings["guards"] = py::module_::import("json").attr("loads")(
              written([&](std::ostream& out) { des::write_supervisor_guards(out, result, request); }));
          drawings["guards_dot"] = written([&](std::ostream& out) { des::write_supervisor_guards_dot(out, result); });
        }
        return py::make_tuple(std::move(*result.supervisor), std::move(stats), std::move(drawings));
      },
      py::arg("plants") = py::list(), py::arg("specs") = py::list(), py::arg("closed") = false,
      py::arg("max_states") = 0, py::arg("engine") = "explicit", py::kw_only(),
      py::arg("observation") = py::none(), py::arg("observable") = py::none(),
      py::arg("controllable") = py::none(), py::arg("minimize") = false, py::arg("reduce") = false,
      py::arg("modular") = false, py::arg("threads") = 1, py::arg("bdd_order") = "force",
      py::arg("bdd_schedule") = "chaining", py::arg("bdd_reorder") = false, py::arg("bdd_nodes") = 0,
      py::arg("problem") = py::none(), py::arg("forbidden") = py::none(), py::arg("dot") = false,
      py::arg("guards") = false,
      "The maximally permissive (nonblocking unless closed) supervisor of the composed "
      "plants under the composed specs, and the statistics of des synth --stats (without "
      "its times and memory). engine='symbolic' computes it on BDDs (des synth --engine "
      "symbolic; max_states then bounds the supervisor returned as an automaton, 10^7 "
      "when 0), engine='auto' as the command decides; bdd_* are its --bdd-* settings. "
      "observation='normal' or 'relative' synthesises under partial observation (des "
      "synth --observation), with exactly the events in observable= observable when "
      "given; controllable= makes exactly those events controllable. minimize= and "
      "reduce= as --minimize and --reduce. modular=True is des synth --modular: a list of "
      "the local supervisors and the stats with their nonconflict verdict. problem= reads "
      "a problem file (des synth PROBLEM), whose components come before plants= and "
      "specs=; forbidden= adds forbidden states as the file's \"forbidden\" key gives them "
      "(a list of dicts mapping plant names to state names). dot=True and guards=True (the "
      "symbolic engine) add a third element, a dict with 'dot' (des synth --dot's text), "
      "'guards' (--guards' JSON) and 'guards_dot' (--guards-dot's text).");

  m.def(
      "check",
      [](const std::string& property, const py::args& inputs, const py::object& plant,
         const py::object& supervisor, const py::object& reduced, const EventList& controllable,
         const EventList& observable, std::size_t max_states, bool closed_only,
         const std::string& engine, const std::string& bdd_order, const std::string& bdd_schedule,
         bool bdd_reorder, std::size_t bdd_nodes, const py::object& fault, const EventList& keep) {
        return run_check(property, {inputs, plant, supervisor, reduced, controllable, observable,
                                    max_states, closed_only,
                                    {engine, bdd_order, bdd_schedule, bdd_reorder, bdd_nodes},
                                    fault, keep});
      },
      py::arg("property"), py::arg("plant") = py::none(),
      py::arg("supervisor") = py::none(), py::arg("reduced") = py::none(),
      py::arg("controllable") = py::none(), py::arg("observable") = py::none(),
      py::arg("max_states") = 0, py::arg("closed_only") = false,
      py::arg("engine") = "explicit", py::arg("bdd_order") = "force",
      py::arg("bdd_schedule") = "chaining", py::arg("bdd_reorder") = false,
      py::arg("bdd_nodes") = 0, py::arg("fault") = py::none(), py::arg("keep") = py::none(),
      "des check PROPERTY: a dict of its JSON line (property, holds and, when it fails, "
      "witness and explanation; look_alike for normal and observable; method, "
      "conflicting_subset and subset_witness for nonconflicting). controllable, normal, "
      "observable: plant=, supervisor=, controllable=, observable= (normal, observable), "
      "closed_only= (observable); nonblocking: one automaton; nonconflicting: one or more; "
      "equivalent: two; control-equivalent: plant=, supervisor=, reduced=. controllable, "
      "nonblocking and nonconflicting take engine='explicit', 'symbolic' or 'auto' and "
      "bdd_order=, bdd_schedule=, bdd_reorder=, bdd_nodes= (des check --engine, --bdd-*). "
      "diagnosable: one automaton, fault= (a list of events: one class; a dict of class "
      "names to lists), observable=, max_states=; adds classes, live, unobservable_cycle. "
      "observer, occ, lcc: one automaton and keep= (the kept events); observer takes "
      "closed_only= (the L-observer) and max_states=, occ and lcc controllable=; on "
      "failure the dict has projection and (observer, lcc) continuation, and look_alike "
      "for observer.");

  m.def(
      "minimize",
      [](const des::Automaton& input, bool bisim, std::size_t max_states) {
        const LongCall call;
        des::Automaton result = bisim                     ? des::bisimulation_quotient(input)
                                : input.is_deterministic() ? des::minimize(input)
                                                           : des::minimize(des::determinize(input, max_states));
        result.set_name(input.name());
        return result;
      },
      py::arg("automaton"), py::kw_only(), py::arg("bisim") = false, py::arg("max_states") = 0,
      "des minimize: the minimal deterministic automaton of the same closed and marked "
      "languages (a nondeterministic input determinized first, max_states bounding its "
      "subsets); bisim=True: the bisimulation quotient instead.");

  m.def(
      "project",
      [](const des::Automaton& input, const std::vector<std::string>& keep, std::size_t max_states) {
        const LongCall call;
        return des::project(input, keep, max_states);
      },
      py::arg("automaton"), py::arg("keep"), py::kw_only(), py::arg("max_states") = 0,
      "des project --keep: the natural projection onto the kept events, determinized.");

  m.def(
      "observer",
      [](const des::Automaton& input, const std::vector<std::string>& keep, bool closed_only,
         std::size_t max_states) {
        des::ObserverExtensionRequest request;
        request.automaton = &input;
        request.keep = keep;
        request.language = closed_only ? des::ObserverLanguage::closed : des::ObserverLanguage::marked;
        request.max_states = max_states;
        des::ObserverExtension extension;
        {
          const LongCall call;
          extension = des::extend_to_observer(request);
        }
        py::object report = to_python(des::to_json(extension));
        return py::make_tuple(std::move(extension.projection), std::move(report));
      },
      py::arg("automaton"), py::arg("keep"), py::kw_only(), py::arg("closed_only") = false,
      py::arg("max_states") = 0,
      "des observer --keep: (projection, report): the kept events extended until the "
      "projection onto them is an Lm-observer (an L-observer with closed_only=True), the "
      "minimal deterministic projection onto them, and des observer's JSON line as a dict.");

  m.def(
      "bisimilar",
      [](const des::Automaton& a, const des::Automaton& b) {
        des::BisimulationVerdict verdict;
        {
          const LongCall call;
          verdict = des::bisimilar(a, b);
        }
        return to_python(des::to_json(verdict, a, b));
      },
      py::arg("a"), py::arg("b"),
      "des bisim --json: a dict of bisimilar, formula, witness, explanation (when not "
      "bisimilar), states_a, states_b, blocks.");

  m.def(
      "condat",
      [](const py::object& plant, const py::object& supervisor, const EventList& controllable,
         std::size_t max_states, bool observer, const EventList& observable) {
        if (observable && !observer) throw py::value_error("observable= applies to observer=True");
        const AutomatonList plants = plant_list(plant);
        des::CondatRequest request;
        request.plants = plants.pointers;
        request.supervisor = &one_automaton(supervisor, "supervisor");
        request.events.controllable = controllable;
        request.events.observable = observable;
        request.max_states = max_states;
        request.observer = observer;
        des::CondatResult result;
        {
          const LongCall call;
          result = des::condat(request);
        }
        return to_python(des::to_json(result));
      },
      py::arg("plant"), py::arg("supervisor"), py::kw_only(), py::arg("controllable") = py::none(),
      py::arg("max_states") = 0, py::arg("observer") = false, py::arg("observable") = py::none(),
      "des condat: {'supervisor': name, 'disabled': {state: [controllable events it "
      "disables]}} for the states that disable any; observer=True adds the controller "
      "that runs on observations, as des condat --observer does, with exactly the events "
      "in observable= observable when given.");

  m.def(
      "reduce",
      [](const py::object& plant, const py::object& supervisor, const EventList& controllable,
         std::size_t max_states) {
        const AutomatonList plants = plant_list(plant);
        des::ReductionRequest request;
        request.plants = plants.pointers;
        request.supervisor = &one_automaton(supervisor, "supervisor");
        request.events.controllable = controllable;
        request.max_states = max_states;
        des::ReductionResult result;
        {
          const LongCall call;
          result = des::reduce_supervisor(request);
        }
        py::object stats = to_python(des::to_json(result));
        return py::make_tuple(std::move(result.supervisor), std::move(stats));
      },
      py::arg("plant"), py::arg("supervisor"), py::kw_only(), py::arg("controllable") = py::none(),
      py::arg("max_states") = 0,
      "des reduce: a control-equivalent supervisor with fewer states and the --stats dict "
      "(without its times and memory).");

  m.def(
      "diagnoser",
      [](const des::Automaton& automaton, const py::object& fault, const EventList& observable,
         std::size_t max_states) {
        des::DiagnoserRequest request;
        request.automaton = &automaton;
        request.faults = fault_classes(fault);
        request.events.observable = observable;
        request.max_states = max_states;
        des::DiagnoserResult result;
        {
          const LongCall call;
          result = des::build_diagnoser(request);
        }
        py::object report = to_python(des::to_json(result));
        return py::make_tuple(std::move(result.diagnoser), std::move(report));
      },
      py::arg("automaton"), py::arg("fault"), py::kw_only(), py::arg("observable") = py::none(),
      py::arg("max_states") = 0,
      "des diagnoser: the diagnoser as an automaton (states named by their (state, label) "
      "pairs) and the dict of its --report; fault= as for check('diagnosable').");

  m.def(
      "info",
      [](const des::Automaton& automaton) { return to_python(des::to_json(des::automaton_info(automaton))); },
      py::arg("automaton"),
      "des info --json: name, states, transitions, initial, marked, events, "
      "controllable_events, accessible_states, deterministic, strongly_connected_components.");
}

}  // namespace des::python
