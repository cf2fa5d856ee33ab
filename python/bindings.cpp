// What the parts of the Python module share (see bindings.h): the scope of a long
// call with its SIGINT handling, argument conversion and the JSON of the libraries as
// Python values.

#include "bindings.h"

#include <pybind11/stl.h>

#include <atomic>
#include <string>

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

void remember_main_thread() {
  main_thread_ident =
      py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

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
