#pragma once
// Shared declarations of the Python bindings (one file per layer keeps each translation unit's
// pybind11 template load, and so the compile time, modest).

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "spindle/algorithms/rnea.hpp"
#include "spindle/model/model.hpp"

namespace spindle::python {

namespace py = pybind11;

void bindErrors(py::module_& m);
void bindTree(py::module_& m);
void bindHybrid(py::module_& m);

/// Wrenches from an (nbodies × 6) array, rows (n, f) in body coordinates [N m, N]; none for None.
/// Throws spindle::Error for a wrong shape, so that a mistake reads like every other input error.
std::optional<ExternalForces> externalForces(const Model& model, const std::optional<MatrixX>& f_ext);

/// A frame given by name or by index, as an index into Model::frames.
int frameArg(const Model& model, const py::object& frame);

}  // namespace spindle::python
