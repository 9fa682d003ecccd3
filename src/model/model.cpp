#include "spindle/model/model.hpp"

#include <array>

#include "spindle/error.hpp"

namespace spindle {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Floating: return "floating";
  }
  return "?";
}

int Model::bodyIndex(const std::string& link) const {
  for (int i = 0; i < nbodies; ++i) {
    if (body_name[i] == link) return i;
  }
  throw ModelError(source_file, "link '" + link + "'", "is not a body of model '" + name + "'");
}

int Model::jointIndex(const std::string& joint) const {
  for (int i = 1; i < nbodies; ++i) {
    if (joint_name[i] == joint) return i;
  }
  throw ModelError(source_file, "joint '" + joint + "'", "is not a movable joint of model '" + name + "'");
}

std::optional<int> Model::findFrame(const std::string& frame) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == frame) return static_cast<int>(i);
  }
  return std::nullopt;
}

int Model::frameIndex(const std::string& frame) const {
  if (auto f = findFrame(frame)) return *f;
  throw ModelError(source_file, "frame '" + frame + "'", "is not a link of model '" + name + "'");
}

double Model::mass() const {
  double m = 0.0;
  for (int i = 1; i < nbodies; ++i) m += inertia[i].mass();
  return m;
}

VectorX Model::neutral() const {
  VectorX q = VectorX::Zero(nq);
  for (int i = 1; i < nbodies; ++i) {
    if (joint_type[i] == JointType::Floating) q[idx_q[i] + 6] = 1.0;
  }
  return q;
}

std::vector<std::string> Model::velocityNames() const {
  std::vector<std::string> names;
  names.reserve(nv);
  static constexpr std::array<const char*, 6> ff = {"wx", "wy", "wz", "vx", "vy", "vz"};
  for (int i = 1; i < nbodies; ++i) {
    if (joint_type[i] == JointType::Floating) {
      for (const char* s : ff) names.push_back(joint_name[i] + "_" + s);
    } else {
      names.push_back(joint_name[i]);
    }
  }
  return names;
}

void Model::finalize() {
  nbodies = static_cast<int>(parent.size());
  auto check_size = [&](std::size_t n, const char* what) {
    if (n != static_cast<std::size_t>(nbodies)) {
      throw ModelError(source_file, what, "per-body array has the wrong size");
    }
  };
  check_size(joint_type.size(), "joint_type");
  check_size(axis.size(), "axis");
  check_size(joint_placement.size(), "joint_placement");
  check_size(inertia.size(), "inertia");
  check_size(body_name.size(), "body_name");
  check_size(joint_name.size(), "joint_name");
  check_size(limits.size(), "limits");

  children.assign(nbodies, {});
  support.assign(nbodies, {});
  joint_nq.assign(nbodies, 0);
  joint_nv.assign(nbodies, 0);
  idx_q.assign(nbodies, 0);
  idx_v.assign(nbodies, 0);
  nq = nv = 0;
  for (int i = 1; i < nbodies; ++i) {
    if (parent[i] < 0 || parent[i] >= i) {
      throw ModelError(source_file, "body '" + body_name[i] + "'",
                       "parent index violates the regular numbering (λ(i) < i)");
    }
    children[parent[i]].push_back(i);
    support[i] = support[parent[i]];
    support[i].push_back(i);
    joint_nq[i] = jointNq(joint_type[i]);
    joint_nv[i] = jointNv(joint_type[i]);
    idx_q[i] = nq;
    idx_v[i] = nv;
    nq += joint_nq[i];
    nv += joint_nv[i];
  }
  if (armature.size() != nv) armature = VectorX::Zero(nv);
  for (const Frame& f : frames) {
    if (f.body < 0 || f.body >= nbodies) {
      throw ModelError(source_file, "frame '" + f.name + "'", "attached to a body that does not exist");
    }
  }
}

}  // namespace spindle
