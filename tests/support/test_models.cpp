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

const std::vector<NamedModel>& treeModels() {
  static const std::vector<NamedModel> models = [] {
    const std::string base = "arc-opt-wbc/models/";
    UrdfOptions fb;
    fb.floating_base = true;
    std::vector<NamedModel> m;
    m.push_back({"kuka_iiwa", loadUrdf(modelPath(base + "kuka/urdf/kuka_iiwa.urdf"))});
    m.push_back({"rh5_leg", loadUrdf(modelPath(base + "rh5/urdf/rh5_single_leg_hybrid.urdf"))});
    m.push_back({"rh5_legs_ff", loadUrdf(modelPath(base + "rh5/urdf/rh5_legs_hybrid.urdf"), fb)});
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
