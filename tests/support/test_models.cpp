#include "test_models.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace spindle::test {

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path();
  return (dir / ("spindle_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }
std::string dataPath(const std::string& relative) { return std::string(SPINDLE_TEST_DATA_DIR) + "/" + relative; }

namespace {

std::string link(const std::string& name, double mass, const std::string& com) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + com + "\"/><mass value=\"" + std::to_string(mass) +
         "\"/><inertia ixx=\"0.02\" ixy=\"0.001\" ixz=\"-0.002\" iyy=\"0.03\" iyz=\"0.003\" izz=\"0.025\"/>"
         "</inertial></link>";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& xyz, const std::string& rpy, const std::string& axis) {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>" +
         (axis.empty() ? "" : "<axis xyz=\"" + axis + "\"/>") +
         (type == "prismatic" ? "<limit lower=\"-0.5\" upper=\"0.5\" effort=\"100\" velocity=\"1\"/>" : "") +
         "</joint>";
}

// Every joint kind and branch the recursions special-case: a revolute joint about a general axis,
// a free flyer below it (not at the root), prismatic and coordinate-axis (−y) joints, two branches.
Model mixedJointTree() {
  const std::string xml = "<robot name=\"mixed\">" + std::string("<link name=\"base\"/>") +
                          link("l1", 1.5, "0.1 0 0.05") + link("l2", 2.0, "0 0.05 -0.1") +
                          link("l3", 0.8, "0.02 0.03 0.04") + link("l4", 0.6, "0 0 0.1") + link("l5", 0.4, "0.05 0 0") +
                          joint("j1", "continuous", "base", "l1", "0 0 0.3", "0.1 -0.2 0.3", "0.6 0 0.8") +
                          joint("free", "floating", "l1", "l2", "0.2 0 0.1", "0 0.3 0", "") +
                          joint("slide", "prismatic", "l2", "l3", "0 0.1 0", "0.2 0 0", "0 0 1") +
                          joint("j4", "continuous", "l2", "l4", "0 -0.1 0.2", "0 0 0.5", "0 -1 0") +
                          joint("j5", "continuous", "l4", "l5", "0.1 0 0", "0.4 0.1 0", "1 1 0") + "</robot>";
  return loadUrdfString(xml, "mixed_joint_tree.urdf");
}

}  // namespace

const std::vector<NamedModel>& treeModels() {
  static const std::vector<NamedModel> models = [] {
    const std::string base = "arc-opt-wbc/models/";
    UrdfOptions fb;
    fb.floating_base = true;
    std::vector<NamedModel> m;
    m.push_back({"kuka_iiwa", loadUrdf(modelPath(base + "kuka/urdf/kuka_iiwa.urdf"))});
    m.push_back({"rh5_leg", loadUrdf(modelPath(base + "rh5/urdf/rh5_single_leg_hybrid.urdf"))});
    m.push_back({"rh5_legs_ff", loadUrdf(modelPath(base + "rh5/urdf/rh5_legs_hybrid.urdf"), fb)});
    m.push_back({"mixed_joint_tree", mixedJointTree()});
    // The three head actuators (Head_Act1..3) are massless in the published spanning tree, so M is
    // singular there; a small rotor inertia (1e-4 kg m²) on them keeps M regular for the tests.
    Model full = loadUrdf(modelPath(base + "rh5/urdf/rh5_hybrid.urdf"), fb);
    for (const char* j : {"Head_Act1", "Head_Act2", "Head_Act3"}) full.armature[full.idx_v[full.jointIndex(j)]] = 1e-4;
    m.push_back({"rh5_full_ff", std::move(full)});
    return m;
  }();
  return models;
}

VectorX randomVector(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  VectorX x(n);
  for (int i = 0; i < n; ++i) x[i] = d(rng);
  return x;
}

double relErr(const MatrixX& a, const MatrixX& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace spindle::test
