// The extension module spindle._spindle; the package `spindle` re-exports it.

#include "bindings.hpp"
#include "spindle/error.hpp"

namespace spindle::python {
namespace {

// Exception types live for the whole interpreter; handles are intentionally never released, as
// destroying Python objects during static destruction would run after the interpreter is gone.
PyObject* g_error = nullptr;
PyObject* g_parse_error = nullptr;
PyObject* g_model_error = nullptr;
PyObject* g_numerical_error = nullptr;

void raise(PyObject* type, const Error& e) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(e.what());
  exc.attr("file") = e.file();
  exc.attr("element") = e.element();
  exc.attr("reason") = e.reason();
  PyErr_SetObject(type, exc.ptr());
}

PyObject* newException(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("spindle.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

}  // namespace

void bindErrors(py::module_& m) {
  g_error = newException(m, "Error", PyExc_RuntimeError,
                         "Every spindle failure. Attributes: file, element, reason (the C++ spindle::Error).");
  g_parse_error = newException(m, "ParseError", g_error, "A file could not be read or is malformed.");
  g_model_error = newException(m, "ModelError", g_error, "A model is inconsistent, or a name is unknown.");
  g_numerical_error =
      newException(m, "NumericalError", g_error, "Outside a workspace, singular, or a solve did not converge.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      raise(g_parse_error, e);
    } catch (const ModelError& e) {
      raise(g_model_error, e);
    } catch (const NumericalError& e) {
      raise(g_numerical_error, e);
    } catch (const Error& e) {
      raise(g_error, e);
    }
  });
}

std::optional<ExternalForces> externalForces(const Model& model, const std::optional<MatrixX>& f_ext) {
  if (!f_ext) return std::nullopt;
  if (f_ext->rows() != model.nbodies || f_ext->cols() != 6)
    throw Error("f_ext must be an array of shape (nbodies, 6) = (" + std::to_string(model.nbodies) +
                ", 6), rows (n, f) in body coordinates; got (" + std::to_string(f_ext->rows()) + ", " +
                std::to_string(f_ext->cols()) + ")");
  ExternalForces out(model.nbodies);
  for (int i = 0; i < model.nbodies; ++i) out[i] = Force(Vector6(f_ext->row(i).transpose()));
  return out;
}

int frameArg(const Model& model, const py::object& frame) {
  if (py::isinstance<py::str>(frame)) return model.frameIndex(frame.cast<std::string>());
  const int index = frame.cast<int>();
  if (index < 0 || index >= static_cast<int>(model.frames.size()))
    throw ModelError(model.source_file, "frame " + std::to_string(index),
                     "no such frame index (the model has " + std::to_string(model.frames.size()) + " frames)");
  return index;
}

}  // namespace spindle::python

PYBIND11_MODULE(_spindle, m) {
  m.doc() = "Kinematics and dynamics of series-parallel hybrid robots (C++ core).";
  m.attr("__version__") = SPINDLE_VERSION;
  spindle::python::bindErrors(m);
  spindle::python::bindTree(m);
  spindle::python::bindHybrid(m);
}
