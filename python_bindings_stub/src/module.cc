// The Python module `sinew`: RBDL-style bindings of the Sinew library.
#include "bindings.h"

#include <Python.h>

namespace sinew_python {
namespace {

/// A new exception class sinew.<name> deriving from `bases` (a tuple).
py::object newException(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("sinew.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  py::object result = py::reinterpret_steal<py::object>(type);
  m.attr(name) = result;
  return result;
}

/// The library's error hierarchy (rbdl_errors.h) as Python exceptions with the
/// same names and messages. Every class derives from sinew.RBDLError (a
/// RuntimeError) and, where Python has a matching built-in, from it too.
void bindErrors(py::module_& m) {
  static py::handle base, invalid_parameter, size_mismatch, dof_mismatch, missing_implementation,
      invalid_file, file_parse;
  // The classes live as long as the interpreter: the module owns them, the
  // handles above only refer to them.
  base = newException(m, "RBDLError", py::make_tuple(py::handle(PyExc_RuntimeError)),
                      "Base class of every error raised by Sinew (C++ Errors::RBDLError).")
             .release();
  invalid_parameter =
      newException(m, "RBDLInvalidParameterError",
                   py::make_tuple(base, py::handle(PyExc_ValueError)),
                   "A parameter has an invalid value (unknown id, non-finite number, ...).")
          .release();
  size_mismatch =
      newException(m, "RBDLSizeMismatchError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                   "A vector or matrix argument has the wrong shape.")
          .release();
  dof_mismatch =
      newException(m, "RBDLDofMismatchError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                   "The number of degrees of freedom does not match.")
          .release();
  missing_implementation =
      newException(m, "RBDLMissingImplementationError",
                   py::make_tuple(base, py::handle(PyExc_NotImplementedError)),
                   "The requested feature is not implemented for these arguments.")
          .release();
  invalid_file =
      newException(m, "RBDLInvalidFileError", py::make_tuple(base, py::handle(PyExc_OSError)),
                   "A file cannot be opened or read.")
          .release();
  file_parse =
      newException(m, "RBDLFileParseError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                   "A file was read but its contents are invalid.")
          .release();

  py::register_exception_translator([](std::exception_ptr error) {
    namespace E = RigidBodyDynamics::Errors;
    try {
      if (error) std::rethrow_exception(error);
    } catch (const E::RBDLInvalidParameterError& e) {
      PyErr_SetString(invalid_parameter.ptr(), e.what());
    } catch (const E::RBDLSizeMismatchError& e) {
      PyErr_SetString(size_mismatch.ptr(), e.what());
    } catch (const E::RBDLDofMismatchError& e) {
      PyErr_SetString(dof_mismatch.ptr(), e.what());
    } catch (const E::RBDLMissingImplementationError& e) {
      PyErr_SetString(missing_implementation.ptr(), e.what());
    } catch (const E::RBDLInvalidFileError& e) {
      PyErr_SetString(invalid_file.ptr(), e.what());
    } catch (const E::RBDLFileParseError& e) {
      PyErr_SetString(file_parse.ptr(), e.what());
    } catch (const E::RBDLError& e) {
      PyErr_SetString(base.ptr(), e.what());
    }
  });
}

}  // namespace
}  // namespace sinew_python

PYBIND11_MODULE(sinew, m) {
  using namespace sinew_python;
  m.doc() =
      "Sinew: rigid-body dynamics in the style of RBDL 3.3 (spatial algebra, models, kinematics, "
      "dynamics, constraints), the URDF reader and Millard 2016 torque muscles.\n\n"
      "Functions have RBDL's names and signatures (CamelCase; results are written into "
      "float64 numpy arrays passed by the caller) and Pythonic snake_case forms that return new "
      "arrays: qdd = sinew.forward_dynamics(model, q, qdot, tau). SI units; spatial vectors are "
      "[angular; linear]; see the Sinew README for the frames.";
  m.attr("__version__") = SINEW_VERSION_STRING;
  m.attr("RBDL_API_VERSION") = RBDL_API_VERSION;
  bindErrors(m);
  bindMathModel(m);
  bindAlgorithms(m);
  bindConstraints(m);
  bindAddons(m);
}
