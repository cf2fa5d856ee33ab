// The automaton half of the Python module des (docs/python.md): des.Automaton, its
// contents as Python values and NumPy arrays, and read and write. The dictionary form
// goes through the library's own JSON writer and reader, so it is the file format itself.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.h"
#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/io/dot_format.h"

namespace des::python {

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

void bind_automaton(py::module_& m) {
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
        const LongCall call;
        return des::read_automaton_file(file);
      },
      py::arg("path"), "Reads an automaton from a .json, .gen, .ads or .fsm file.");

  m.def(
      "write",
      [](const des::Automaton& automaton, const py::object& path) {
        const std::string file = path_string(path);
        const LongCall call;
        des::write_automaton_file(file, automaton);
      },
      py::arg("automaton"), py::arg("path"),
      "Writes an automaton as .json, .gen, .ads, .fsm or .dot by extension; atomically: the whole "
      "file or nothing.");
}

}  // namespace des::python
