#include "hybrid_vectors.hpp"

#include <cmath>
#include <stdexcept>

#include "spindle/error.hpp"
#include "text_table.hpp"

namespace spindle::cli {
namespace {

// A free flyer has 7 position coordinates (x y z, then the quaternion x y z w) for 6 velocities.
bool isFreeFlyer(const Submechanism& mod) { return mod.nqy() != mod.m(); }

std::vector<std::string> positionNames(const Model& tree) {
  static const char* ff[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  std::vector<std::string> names;
  for (int i = 1; i < tree.nbodies; ++i) {
    if (tree.joint_type[i] == JointType::Floating) {
      for (const char* s : ff) names.push_back(tree.joint_name[i] + "_" + s);
    } else {
      names.push_back(tree.joint_name[i]);
    }
  }
  return names;
}

}  // namespace

VectorKind vectorKind(const std::string& key) {
  using S = CoordinateSet;
  if (key == "y") return {S::Independent, true};
  if (key == "yd" || key == "ydd" || key == "tau_y") return {S::Independent, false};
  if (key == "q") return {S::Tree, true};
  if (key == "qd" || key == "qdd" || key == "tau") return {S::Tree, false};
  if (key == "u" || key == "ud" || key == "udd" || key == "tau_u") return {S::Actuated, false};
  throw std::logic_error("unknown vector key '" + key + "'");
}

HybridNames::HybridNames(const HybridModel& hm)
    : y(hm.y_names), tree_position(positionNames(hm.tree)), tree(hm.tree.velocityNames()), u(hm.u_names) {
  // Independent positions module by module: a free flyer's are its spanning-tree positions.
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const auto first = isFreeFlyer(mod) ? tree_position.begin() + hm.q_offset[i] : y.begin() + hm.yd_offset[i];
    y_position.insert(y_position.end(), first, first + mod.nqy());
  }
}

const std::vector<std::string>& HybridNames::of(const std::string& key) const {
  const VectorKind k = vectorKind(key);
  switch (k.set) {
    case CoordinateSet::Independent: return k.position ? y_position : y;
    case CoordinateSet::Tree: return k.position ? tree_position : tree;
    case CoordinateSet::Actuated: return u;
  }
  return u;  // unreachable
}

const VectorX& dataVector(const HybridData& d, const std::string& key) {
  if (key == "y") return d.y;
  if (key == "yd") return d.yd;
  if (key == "ydd") return d.ydd;
  if (key == "q") return d.q;
  if (key == "qd") return d.qd;
  if (key == "qdd") return d.qdd;
  if (key == "u") return d.u;
  if (key == "ud") return d.ud;
  if (key == "udd") return d.udd;
  if (key == "tau") return d.tau;
  if (key == "tau_y") return d.tau_y;
  if (key == "tau_u") return d.tau_u;
  throw std::logic_error("unknown vector key '" + key + "'");
}

std::string sizeReason(const HybridModel& hm, const std::string& key) {
  const std::string model = "model '" + hm.tree.name + "' has ";
  const VectorKind k = vectorKind(key);
  switch (k.set) {
    case CoordinateSet::Actuated: return model + "p = " + std::to_string(hm.p) + " actuated joints";
    case CoordinateSet::Tree:
      return k.position ? model + "nq = " + std::to_string(hm.tree.nq) : model + "n = " + std::to_string(hm.n());
    case CoordinateSet::Independent: break;
  }
  if (!k.position) return model + "m = " + std::to_string(hm.m) + " independent velocities";
  std::string reason = model + "nqy = " + std::to_string(hm.nqy) + " independent positions";
  if (hm.nqy != hm.m) reason += "; a free flyer contributes 7: x y z qx qy qz qw";
  return reason;
}

void checkIndependentPositions(const HybridModel& hm, const HybridNames& names, const VectorX& y,
                               const std::string& what) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    if (!isFreeFlyer(*hm.modules[i])) continue;
    const int first = hm.y_offset[i] + 3;  // after x y z
    const double norm = y.segment(first, 4).norm();
    if (std::abs(norm - 1.0) > 1e-6)
      throw Error("", what,
                  "the quaternion " + names.y_position[first] + " .. " + names.y_position[first + 3] + " (values " +
                      std::to_string(first + 1) + " to " + std::to_string(first + 4) + ") has norm " +
                      formatShort(norm) + ", expected a unit quaternion");
  }
}

}  // namespace spindle::cli
