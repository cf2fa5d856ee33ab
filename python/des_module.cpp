// The Python module des (docs/python.md): the library's exceptions as Python's, then
// the automaton, operation and formation halves. No algorithm lives in the module: each
// function converts its arguments and calls one library entry point.

#include <pybind11/pybind11.h>

#include <exception>

#include "bindings.h"
#include "des/support/error.h"
#include "des/support/interrupt.h"

namespace py = pybind11;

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
  des::python::remember_main_thread();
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

  des::python::bind_automaton(m);
  des::python::bind_operations(m);
  des::python::bind_formation(m);
}
