// The Python module des (docs/python.md): converts between Python and libdes types and
// calls the library. No algorithm lives here; the dictionary form of an automaton goes
// through the library's own JSON writer and reader, so it is the file format itself.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "des/automaton.h"
#include "des/automaton_io.h"
#include "des/error.h"
#include "des/supcon.h"
#include "des/synchronous_product.h"

namespace py = pybind11;

namespace {

// A path given as str or os.PathLike.
std::string path_string(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

// The automata of a Python sequence, with the objects kept alive (and their references
// held) while the library runs without the GIL.
struct AutomatonList {
  std::vector<py::object> owners;
  std::vector<const des::Automaton*> pointers;
};

AutomatonList automaton_list(const py::sequence& automata, const char* argument) {
  AutomatonList list;
  for (std::size_t i = 0; i < automata.size(); ++i) {
    const py::object item = automata[i];
    if (!py::isinstance<des::Automaton>(item))
      throw py::type_error(std::string(argument) + ": expected a sequence of des.Automaton");
    list.owners.push_back(item);
    list.pointers.push_back(&item.cast<const des::Automaton&>());
  }
  return list;
}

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

}  // namespace

PYBIND11_MODULE(des, m) {
  m.doc() = "Discrete-event systems: automata, synchronous product and supervisor synthesis";

  // The library's exceptions, with the library's message (file, place and reason for
  // input errors).
  py::register_exception<des::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<des::ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<des::ResourceLimit>(m, "ResourceLimit", PyExc_RuntimeError);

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
      .def("__repr__", &automaton_repr);

  m.def(
      "read",
      [](const py::object& path) {
        const std::string file = path_string(path);
        py::gil_scoped_release release;
        return des::read_automaton_file(file);
      },
      py::arg("path"), "Reads an automaton from a .json or .gen file.");

  m.def(
      "write",
      [](const des::Automaton& automaton, const py::object& path) {
        const std::string file = path_string(path);
        py::gil_scoped_release release;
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
        py::gil_scoped_release release;
        return des::synchronous_product(list.pointers, options);
      },
      py::arg("automata"), py::arg("max_states") = 0,
      "The accessible synchronous product of the automata (max_states 0: unbounded).");

  m.def(
      "synth",
      [](const py::sequence& plants, const py::sequence& specs, bool closed,
         std::size_t max_states) {
        const AutomatonList plant_list = automaton_list(plants, "synth plants");
        const AutomatonList spec_list = automaton_list(specs, "synth specs");
        des::SupconOptions options;
        options.prefix_closed = closed;
        options.max_states = max_states;
        des::SupconResult result;
        {
          py::gil_scoped_release release;
          result = des::supcon(plant_list.pointers, spec_list.pointers, options);
        }
        py::dict stats(py::arg("product_states") = result.stats.product_states,
                       py::arg("product_transitions") = result.stats.product_transitions,
                       py::arg("bad_states") = result.stats.bad_states,
                       py::arg("rounds") = result.stats.rounds);
        return py::make_tuple(std::move(result.supervisor), std::move(stats));
      },
      py::arg("plants"), py::arg("specs"), py::arg("closed") = false, py::arg("max_states") = 0,
      "The maximally permissive (nonblocking unless closed) supervisor of the composed "
      "plants under the composed specs, and statistics of the synthesis.");
}
