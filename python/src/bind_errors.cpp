// tensegrone.InputError (bad input: every fault with FILE:LINE:COL and field) and
// tensegrone.NoPlanError (a search that ends without a plan: the CLI's exit 3).
#include "common.hpp"
#include "tensegrone/core/error.hpp"

namespace tensegrone::python {
namespace {

// Module-lifetime exception types (created once, never freed: the interpreter may still raise them
// while it shuts down).
PyObject* g_input_error = nullptr;
PyObject* g_no_plan_error = nullptr;

void raiseInputError(const InputError& e) {
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object exc = type(e.what());
  exc.attr("faults") = py::cast(e.faults());
  const Fault first = e.faults().empty() ? Fault{} : e.faults().front();
  exc.attr("file") = first.file;
  exc.attr("line") = first.line;
  exc.attr("column") = first.column;
  exc.attr("field") = first.path;
  PyErr_SetObject(g_input_error, exc.ptr());
}

}  // namespace

py::object noPlanError() { return py::reinterpret_borrow<py::object>(g_no_plan_error); }

void bindErrors(py::module_& m) {
  py::class_<Fault>(m, "Fault", "One fault of an input: FILE:LINE:COLUMN: FIELD: message")
      .def_readonly("file", &Fault::file)
      .def_readonly("line", &Fault::line, "1-based; 0 = unknown")
      .def_readonly("column", &Fault::column, "1-based; 0 = unknown")
      .def_readonly("field", &Fault::path, "the field's path, e.g. world.obstacles[3].size[1]")
      .def_readonly("message", &Fault::message)
      .def("__str__", &Fault::str)
      .def("__repr__", [](const Fault& f) { return "<Fault " + f.str() + ">"; });

  g_input_error = PyErr_NewException("tensegrone.InputError", PyExc_ValueError, nullptr);
  g_no_plan_error = PyErr_NewException("tensegrone.NoPlanError", PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("NoPlanError", py::handle(g_no_plan_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raiseInputError(e);
    }
  });
}

}  // namespace tensegrone::python
