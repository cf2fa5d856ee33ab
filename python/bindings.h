#pragma once
// What the parts of the Python module des share: the scope of a long call, argument
// conversion, the JSON of the libraries as Python values, and the registration of each
// part.

#include <pybind11/pybind11.h>

#include <signal.h>

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/core/automaton.h"
#include "des/support/interrupt.h"

namespace des::python {

namespace py = pybind11;

/// The scope of a long library call: the GIL released and, on the main thread, Ctrl-C
/// caught. A Ctrl-C meanwhile stops a product exploration within 65536 states
/// (des::StopScope), whose des::Interrupted the module turns into KeyboardInterrupt;
/// otherwise the call runs to its end, and Python's SIGINT handler (KeyboardInterrupt)
/// runs as the call returns, as if the signal had come then.
class LongCall {
 public:
  LongCall();
  ~LongCall();
  LongCall(const LongCall&) = delete;
  LongCall& operator=(const LongCall&) = delete;

 private:
  bool catching_ = false;
  struct sigaction python_handler_ {};
  std::optional<StopScope> stop_;
  py::gil_scoped_release release_;  // last: released once the rest is in place
};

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
py::object to_python(const nlohmann::json& value);

/// Takes the interpreter's main thread, the one whose long calls catch Ctrl-C; at import.
void remember_main_thread();

/// The automaton half (automaton_bindings.cpp): Automaton, read, write.
void bind_automaton(py::module_& m);
/// The operations (operation_bindings.cpp): compose, synth, check, minimize, project,
/// bisimilar, condat, reduce, info.
void bind_operations(py::module_& m);
/// The formation half (formation_bindings.cpp): Scenario, TeamScenario, LABELS, certify,
/// abstract, run, simulate, verify, campaign.
void bind_formation(py::module_& m);

}  // namespace des::python
