#pragma once
// Models and helpers shared by the tests.

#include <random>
#include <string>
#include <vector>

#include "spindle/io/urdf.hpp"
#include "spindle/model/data.hpp"

namespace spindle::test {

/// Absolute path of a file under the project's models/ directory.
std::string modelPath(const std::string& relative);
/// Absolute path of a file under tests/data/.
std::string dataPath(const std::string& relative);

/// A named test model: the KUKA iiwa (7 DOF), the RH5 leg spanning tree (18 DOF), RH5 legs with a
/// free flyer, a small tree with every joint kind (general-axis revolute, a free flyer below a
/// revolute joint, prismatic, two branches) and, last, the full RH5 spanning tree with a free
/// flyer (83 DOF).
struct NamedModel {
  std::string name;
  Model model;
};
const std::vector<NamedModel>& treeModels();

/// Writes `text` to a file in the temporary directory and returns its path. The process id is part
/// of the name because ctest runs tests of one binary in parallel processes, and two of them
/// writing the same path make one read a half-written file.
std::string writeTempFile(const std::string& name, const std::string& text);
/// The path writeTempFile would use for `name`, for tests that write the file themselves.
std::string tempPath(const std::string& name);

/// Random vector with entries in [-1, 1].
VectorX randomVector(int n, std::mt19937& rng);

/// ‖a − b‖∞ / max(1, ‖b‖∞).
double relErr(const MatrixX& a, const MatrixX& b);

}  // namespace spindle::test
