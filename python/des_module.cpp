// The Python module des (docs/python.md): converts between Python and libdes types and
// calls the library. No algorithm lives here; the dictionary form of an automaton goes
// through the library's own JSON writer and reader, so it is the file format itself.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "des/checks/bisimulation_report.h"
#include "des/checks/check_property.h"
#include "des/checks/supervision.h"
#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"
#include "des/operations/automaton_info.h"
#include "des/operations/determinize.h"
#include "des/operations/minimize.h"
#include "des/operations/projection.h"
#include "des/operations/synchronous_product.h"
#include "des/support/error.h"
#include "des/synthesis/condat_report.h"
#include "des/synthesis/reduction_report.h"
#include "des/synthesis/synthesis_request.h"

namespace py = pybind11;
using des::python::automaton_list;
using des::python::AutomatonList;
using des::python::path_string;

namespace des::python {

namespace {

// Raised by the SIGINT handler of a LongCall; std::atomic<bool> is lock-free here
// (des/support/interrupt.h), so the handler may set it.
std::atomic<bool> sigint_caught{false};
// Python runs its signal handlers in the main thread only, so only a call there takes
// SIGINT over. Set when the module is imported.
unsigned long main_thread_ident = 0;

extern "C" void catch_sigint(int) { sigint_caught.store(true, std::memory_order_relaxed); }

bool on_main_thread() { return PyThread_get_thread_ident() == main_thread_ident; }

}  // namespace

LongCall::LongCall() {
  if (!on_main_thread() || sigaction(SIGINT, nullptr, &python_handler_) != 0) return;
  // SIGINT ignored or left to the system: not Python's to raise, not ours to catch.
  if (python_handler_.sa_handler == SIG_IGN || python_handler_.sa_handler == SIG_DFL) return;
  struct sigaction ours {};
  ours.sa_handler = catch_sigint;
  sigemptyset(&ours.sa_mask);
  sigint_caught.store(false, std::memory_order_relaxed);
  if (sigaction(SIGINT, &ours, nullptr) != 0) return;
  catching_ = true;
  stop_.emplace(sigint_caught);
}

LongCall::~LongCall() {
  if (!catching_) return;
  sigaction(SIGINT, &python_handler_, nullptr);
  // Hands the signal to Python, which raises KeyboardInterrupt at its next check.
  if (sigint_caught.load(std::memory_order_relaxed)) PyErr_SetInterrupt();
}

std::string path_string(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

AutomatonList automaton_list(const py::object& automata, const char* argument) {
  AutomatonList list;
  const auto add = [&](const py::handle item) {
    if (!py::isinstance<Automaton>(item))
      throw py::type_error(std::string(argument) +
                           ": expected a des.Automaton or a sequence of them");
    list.owners.push_back(py::reinterpret_borrow<py::object>(item));
    list.pointers.push_back(&item.cast<const Automaton&>());
  };
  if (py::isinstance<py::sequence>(automata) && !py::isinstance<py::str>(automata))
    for (const py::handle item : automata.cast<py::sequence>()) add(item);
  else
    add(automata);
  return list;
}

py::object to_python(const nlohmann::ordered_json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

}  // namespace des::python

namespace {

std::string json_text(const des::Automaton& automaton) {
  std::ostringstream out;
  des::write_automaton(out, automaton, des::AutomatonFileFormat::json);
  return out.str();
}

des::Automaton from_json_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return des::read_automaton(in, source, des::AutomatonFileFormat::json);
}

py::object event_controllable(const des::Event& event) {
  switch (event.control) {
    case des::Control::controllable: return py::bool_(true);
    case des::Control::uncontrollable: return py::bool_(false);
    case des::Control::unspecified: break;
  }
  return py::none();
}

py::array_t<std::int64_t> transition_array(const des::Automaton& automaton) {
  const std::size_t m = automaton.num_transitions();
  py::array_t<std::int64_t> array({static_cast<py::ssize_t>(m), py::ssize_t{3}});
  auto rows = array.mutable_unchecked<2>();
  py::ssize_t row = 0;
  for (des::StateId source = 0; source < automaton.num_states(); ++source)
    for (const des::Transition& t : automaton.transitions_from(source)) {
      rows(row, 0) = source;
      rows(row, 1) = t.event;
      rows(row, 2) = t.target;
      ++row;
    }
  return array;
}

std::string automaton_repr(const des::Automaton& automaton) {
  std::ostringstream out;
  out << "<des.Automaton " << py::repr(py::str(automaton.name())).cast<std::string>() << ": "
      << automaton.num_states() << " states, " << automaton.alphabet().size() << " events, "
      << automaton.num_transitions() << " transitions>";
  return out.str();
}

using EventList = std::optional<std::vector<std::string>>;
using des::python::to_python;

// The plant components, of which there must be one at least, as --plant requires.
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
};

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
  des::CheckResult result;
  {
    const des::python::LongCall call;
    result = des::check_property(request);
  }
  return to_python(des::to_json(result));
}

// Graphviz is a program, not a library of ours: it runs as a child process, its absence
// an error that says what to install.
std::string automaton_svg(const des::Automaton& automaton) {
  std::ostringstream dot;
  des::write_dot(dot, automaton);
  const py::object program = py::module_::import("shutil").attr("which")("dot");
  if (program.is_none())
    throw std::runtime_error(
        "_repr_svg_: Graphviz's dot is not on PATH (Debian: apt-get install graphviz)");
  const py::object done = py::module_::import("subprocess").attr("run")(
      py::make_tuple(program, "-Tsvg"), py::arg("input") = dot.str(), py::arg("text") = true,
      py::arg("capture_output") = true);
  if (done.attr("returncode").cast<int>() != 0)
    throw std::runtime_error("_repr_svg_: dot -Tsvg failed: " +
                             done.attr("stderr").cast<std::string>());
  return done.attr("stdout").cast<std::string>();
}

}  // namespace

PYBIND11_MODULE(des, m) {
  m.doc() =
      "Discrete-event systems: automata, their operations and checks, supervisor synthesis, "
      "and the leader-follower formation of libabstraction";

  // The library's exceptions, with the library's message (file, place and reason for
  // input errors). InputError also carries the three apart, as attributes file, place
  // and reason, for a caller that points at the place (a notebook, an editor).
  static py::exception<des::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception<des::ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<des::ResourceLimit>(m, "ResourceLimit", PyExc_RuntimeError);
  des::python::main_thread_ident = py::module_::import("threading")
                          .attr("main_thread")()
                          .attr("ident")
                          .cast<unsigned long>();
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const des::InputError& e) {
      py::object error = py::handle(input_error.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("place") = e.place();
      error.attr("reason") = e.reason();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const des::Interrupted&) {
      // Ctrl-C stopped the call (LongCall); Python's handler raises KeyboardInterrupt,
      // or, when it is one of the program's own that does not, the module does: the
      // call has no result.
      if (PyErr_CheckSignals() == 0) PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  py::class_<des::Automaton>(m, "Automaton",
                             "A finite automaton; states and events are numbered from 0.")
      .def_property("name", &des::Automaton::name, &des::Automaton::set_name)
      .def_property_readonly("num_states", &des::Automaton::num_states)
      .def_property_readonly("num_transitions", &des::Automaton::num_transitions)
      .def_property_readonly(
          "states",
          [](const des::Automaton& a) {
            std::vector<std::string> labels;
            labels.reserve(a.num_states());
            for (des::StateId s = 0; s < a.num_states(); ++s) labels.push_back(a.state_label(s));
            return labels;
          },
          "The state names by id (the id in decimal for anonymous states).")
      .def_property_readonly(
          "events",
          [](const des::Automaton& a) {
            py::list events;
            for (const des::Event& e : a.alphabet())
              events.append(py::dict(py::arg("name") = e.name,
                                     py::arg("controllable") = event_controllable(e),
                                     py::arg("observable") = e.observable));
            return events;
          },
          "The events by id as dicts: name, controllable (None when not declared), "
          "observable.")
      .def_property_readonly("initial", &des::Automaton::initial_states,
                             "The ids of the initial states.")
      .def_property_readonly(
          "marked",
          [](const des::Automaton& a) {
            std::vector<des::StateId> marked;
            for (des::StateId s = 0; s < a.num_states(); ++s)
              if (a.is_marked(s)) marked.push_back(s);
            return marked;
          },
          "The ids of the marked states.")
      .def_property_readonly("transitions", &transition_array,
                             "An (m, 3) int64 array of (source, event, target) ids, "
                             "sorted.")
      .def(
          "to_dict",
          [](const des::Automaton& a) {
            return py::module_::import("json").attr("loads")(json_text(a));
          },
          "The automaton in the JSON file form (docs/formats.md) as a dict.")
      .def_static(
          "from_dict",
          [](const py::dict& d) {
            const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
            return from_json_text(text, "<dict>");
          },
          py::arg("d"), "An automaton from a dict in the JSON file form.")
      .def("__repr__", &automaton_repr)
      .def("_repr_svg_", &automaton_svg,
           "The automaton drawn by Graphviz (dot -Tsvg) from the library's DOT writer, as "
           "SVG text: what a notebook shows.");

  m.def(
      "read",
      [](const py::object& path) {
        const std::string file = path_string(path);
        const des::python::LongCall call;
        return des::read_automaton_file(file);
      },
      py::arg("path"), "Reads an automaton from a .json or .gen file.");

  m.def(
      "write",
      [](const des::Automaton& automaton, const py::object& path) {
        const std::string file = path_string(path);
        const des::python::LongCall call;
        des::write_automaton_file(file, automaton);
      },
      py::arg("automaton"), py::arg("path"),
      "Writes an automaton as .json, .gen or .dot by extension; atomically: the whole "
      "file or nothing.");

  m.def(
      "compose",
      [](const py::sequence& automata, std::size_t max_states) {
        const AutomatonList list = automaton_list(automata, "compose");
        des::ProductOptions options;
        options.max_states = max_states;
        const des::python::LongCall call;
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
         const std::string& bdd_schedule, bool bdd_reorder, std::size_t bdd_nodes) {
        const AutomatonList plant_automata = automaton_list(plants, "synth plants");
        const AutomatonList spec_automata = automaton_list(specs, "synth specs");
        if (observable && !observation) throw py::value_error("observable= applies to observation='normal' or 'relative'");
        des::SynthesisRequest request;
        request.plants = plant_automata.pointers;
        request.specs = spec_automata.pointers;
        request.events.controllable = controllable;
        request.events.observable = observable;
        request.closed = closed;
        request.max_states = max_states;
        request.engine = des::engine_choice({engine, bdd_order, bdd_schedule, bdd_reorder, bdd_nodes});
        if (observation) {
          if (*observation != "normal" && *observation != "relative")
            throw py::value_error("observation must be 'normal' or 'relative', not '" + *observation + "'");
          if (engine != "explicit" || modular)
            throw py::value_error("observation= runs on the explicit engine, monolithic");
          request.observation = *observation == "normal" ? des::Observation::normal : des::Observation::relative;
        }
        if (modular && (closed || reduce))
          throw py::value_error("modular=True makes nonblocking local supervisors: not with closed= or reduce=");
        request.modular = modular;
        request.threads = threads;
        request.minimize = minimize;
        request.reduce = reduce;
        des::SynthesisResult result;
        {
          const des::python::LongCall call;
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
        return py::make_tuple(std::move(*result.supervisor), std::move(stats));
      },
      py::arg("plants"), py::arg("specs"), py::arg("closed") = false, py::arg("max_states") = 0,
      py::arg("engine") = "explicit", py::kw_only(), py::arg("observation") = py::none(),
      py::arg("observable") = py::none(), py::arg("controllable") = py::none(),
      py::arg("minimize") = false, py::arg("reduce") = false, py::arg("modular") = false,
      py::arg("threads") = 1, py::arg("bdd_order") = "force", py::arg("bdd_schedule") = "chaining",
      py::arg("bdd_reorder") = false, py::arg("bdd_nodes") = 0,
      "The maximally permissive (nonblocking unless closed) supervisor of the composed "
      "plants under the composed specs, and the statistics of des synth --stats (without "
      "its times and memory). engine='symbolic' computes it on BDDs (des synth --engine "
      "symbolic; max_states then bounds the supervisor returned as an automaton, 10^7 "
      "when 0), engine='auto' as the command decides; bdd_* are its --bdd-* settings. "
      "observation='normal' or 'relative' synthesises under partial observation (des "
      "synth --observation), with exactly the events in observable= observable when "
      "given; controllable= makes exactly those events controllable. minimize= and "
      "reduce= as --minimize and --reduce. modular=True is des synth --modular: a list of "
      "the local supervisors and the stats with their nonconflict verdict.");

  m.def(
      "check",
      [](const std::string& property, const py::args& inputs, const py::object& plant,
         const py::object& supervisor, const py::object& reduced, const EventList& controllable,
         const EventList& observable, std::size_t max_states, bool closed_only,
         const std::string& engine, const std::string& bdd_order, const std::string& bdd_schedule,
         bool bdd_reorder, std::size_t bdd_nodes) {
        return run_check(property, {inputs, plant, supervisor, reduced, controllable, observable,
                                    max_states, closed_only,
                                    {engine, bdd_order, bdd_schedule, bdd_reorder, bdd_nodes}});
      },
      py::arg("property"), py::arg("plant") = py::none(),
      py::arg("supervisor") = py::none(), py::arg("reduced") = py::none(),
      py::arg("controllable") = py::none(), py::arg("observable") = py::none(),
      py::arg("max_states") = 0, py::arg("closed_only") = false,
      py::arg("engine") = "explicit", py::arg("bdd_order") = "force",
      py::arg("bdd_schedule") = "chaining", py::arg("bdd_reorder") = false,
      py::arg("bdd_nodes") = 0,
      "des check PROPERTY: a dict of its JSON line (property, holds and, when it fails, "
      "witness and explanation; look_alike for normal and observable; method, "
      "conflicting_subset and subset_witness for nonconflicting). controllable, normal, "
      "observable: plant=, supervisor=, controllable=, observable= (normal, observable), "
      "closed_only= (observable); nonblocking: one automaton; nonconflicting: one or more; "
      "equivalent: two; control-equivalent: plant=, supervisor=, reduced=. controllable, "
      "nonblocking and nonconflicting take engine='explicit', 'symbolic' or 'auto' and "
      "bdd_order=, bdd_schedule=, bdd_reorder=, bdd_nodes= (des check --engine, --bdd-*).");

  m.def(
      "minimize",
      [](const des::Automaton& input, bool bisim, std::size_t max_states) {
        const des::python::LongCall call;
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
        const des::python::LongCall call;
        return des::project(input, keep, max_states);
      },
      py::arg("automaton"), py::arg("keep"), py::kw_only(), py::arg("max_states") = 0,
      "des project --keep: the natural projection onto the kept events, determinized.");

  m.def(
      "bisimilar",
      [](const des::Automaton& a, const des::Automaton& b) {
        des::BisimulationVerdict verdict;
        {
          const des::python::LongCall call;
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
          const des::python::LongCall call;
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
          const des::python::LongCall call;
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
      "info",
      [](const des::Automaton& automaton) { return to_python(des::to_json(des::automaton_info(automaton))); },
      py::arg("automaton"),
      "des info --json: name, states, transitions, initial, marked, events, "
      "controllable_events, accessible_states, deterministic, strongly_connected_components.");

  des::python::bind_formation(m);
}
