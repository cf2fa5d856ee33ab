#pragma once
// What the two halves of the Python module des share: argument conversion, the JSON of
// the libraries as Python values, and the registration of the formation half.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/automaton.h"

namespace des::python {

namespace py = pybind11;

/// A path given as str or os.PathLike.
std::string path_string(const py::object& path);

/// The automata of a Python argument (one des.Automaton or a sequence of them), with the
/// objects kept alive (and their references held) while the library runs without the GIL.
struct AutomatonList {
  std::vector<py::object> owners;
  std::vector<const Automaton*> pointers;
};
/// Throws TypeError naming `argument` for anything else.
AutomatonList automaton_list(const py::object& automata, const char* argument);

/// The JSON value as the Python value json.loads gives for its text: the libraries'
/// reports become dicts with the keys and values the des command prints.
py::object to_python(const nlohmann::ordered_json& value);

/// The formation half (formation_bindings.cpp): Scenario, certify, abstract, run, verify.
void bind_formation(py::module_& m);

}  // namespace des::python
