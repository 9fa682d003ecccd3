#include "spindle/submechanisms/serial.hpp"

#include "module_geometry.hpp"

#include <algorithm>

#include "spindle/error.hpp"

namespace spindle {

namespace {
int indexIn(const std::vector<std::string>& list, const std::string& name) { return detail::indexOf(list, name); }

std::vector<int> activeIndices(const ModuleSpec& spec, const std::string& file) {
  std::vector<int> idx;
  for (const std::string& a : spec.active) {
    const int k = indexIn(spec.spanning_tree, a);
    if (k < 0) {
      throw ModelError(file, "module '" + spec.label() + "'", "active joint '" + a + "' is not in its spanning tree");
    }
    idx.push_back(k);
  }
  return idx;
}

int treeSize(const ModuleSpec& s) { return static_cast<int>(s.spanning_tree.size()); }
}  // namespace

SerialModule::SerialModule(const ModuleSpec& spec, const std::string& source)
    : Submechanism(spec, treeSize(spec), treeSize(spec), treeSize(spec), treeSize(spec), 0,
                   activeIndices(spec, source)) {
  if (spec.independent.size() != spec.spanning_tree.size()) {
    throw ModelError(source, "module '" + spec.label() + "'",
                     "serial module lists " + std::to_string(spec.independent.size()) + " independent joints for " +
                         std::to_string(spec.spanning_tree.size()) + " spanning-tree joints");
  }
  for (const std::string& y : spec.independent) {
    const int k = indexIn(spec.spanning_tree, y);
    if (k < 0) {
      throw ModelError(source, "module '" + spec.label() + "'",
                       "independent joint '" + y + "' is not in its spanning tree");
    }
    q_of_y_.push_back(k);
  }
}

ModuleState SerialModule::createState() const {
  ModuleState s = Submechanism::createState();
  for (int j = 0; j < m(); ++j) s.G(q_of_y_[j], j) = 1.0;
  updateActuatorJacobian(s);
  return s;
}

void SerialModule::closure(ConstVectorRef y, ConstVectorRef /*yd*/, ModuleState& s) const {
  s.y = y;
  for (int j = 0; j < m(); ++j) s.q[q_of_y_[j]] = y[j];
}

void SerialModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  // Only joints that are both actuated and independent are determined by u; the others keep
  // their previous value (a serial module is normally fully actuated, p = m).
  for (int r = 0; r < p(); ++r) {
    const int qi = activeIndex()[r];
    for (int j = 0; j < m(); ++j) {
      if (q_of_y_[j] == qi) s.y[j] = u[r];
    }
  }
  s.yd.setZero();
  closure(s.y, s.yd, s);
}

std::vector<VectorX> SerialModule::assemblyModes(ConstVectorRef u) const {
  const std::string who = "module '" + spec().label() + "'";
  if (u.size() != p()) throw ModelError(spec().file_path, who, "assemblyModes needs u of size " + std::to_string(p()));
  VectorX y = VectorX::Zero(nqy());
  for (int j = 0; j < m(); ++j) {
    const auto r = std::find(activeIndex().begin(), activeIndex().end(), q_of_y_[j]);
    if (r == activeIndex().end()) {
      throw ModelError(spec().file_path, who,
                       "independent joint '" + spec().independent[j] + "' is not actuated: u does not determine it");
    }
    y[j] = u[r - activeIndex().begin()];
  }
  return {y};
}

FreeFlyerModule::FreeFlyerModule(const ModuleSpec& spec) : Submechanism(spec, 7, 6, 7, 6, 0, {}) {
  if (!spec.active.empty()) {
    throw ModelError("", "module '" + spec.label() + "'", "a free-flyer module (3T+3R) has no actuated joints");
  }
}

ModuleState FreeFlyerModule::createState() const {
  ModuleState s = Submechanism::createState();
  s.y[6] = 1.0;
  s.q[6] = 1.0;
  s.G.setIdentity();
  return s;
}

void FreeFlyerModule::closure(ConstVectorRef y, ConstVectorRef /*yd*/, ModuleState& s) const {
  s.y = y;
  s.q = y;
}

void FreeFlyerModule::independentFromActuated(ConstVectorRef /*u*/, ModuleState& /*s*/) const {
  // Nothing is actuated: the base pose stays what it was.
}

}  // namespace spindle
