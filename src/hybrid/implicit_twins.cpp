#include "implicit_twins.hpp"

#include <cmath>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/rrpr.hpp"
#include "spindle/submechanisms/sprr2u1.hpp"
#include "spindle/submechanisms/spu2u1.hpp"

namespace spindle::detail {

namespace {

ConstraintAxis axisOf(const std::string& name, const Vector3& w, const Vector3& v) {
  ConstraintAxis ax;
  ax.name = name;
  ax.axis << w, v;
  return ax;
}

void addTranslations(LoopConstraintSpec& lc) {
  for (int k = 0; k < 3; ++k) {
    Vector3 e = Vector3::Zero();
    e[k] = 1.0;
    lc.axes.push_back(axisOf(std::string("loopT") + "XYZ"[k], Vector3::Zero(), e));
  }
}

// The module's geometry at q = 0, from the URDF it was built from (its own, or the spanning tree).
struct Source {
  Model model;
  Data data;
  bool is_tree;
  explicit Source(const ModuleSpec& spec)
      : model(spec.file_path.empty()
                  ? throw ModelError("", "module '" + spec.label() + "'", "no URDF to build its cut joints from")
                  : loadUrdf(spec.file_path)),
        data(model),
        is_tree(model.nv > static_cast<int>(spec.spanning_tree.size())) {
    forwardKinematics(model, data, model.neutral());
  }
  int body(const std::string& joint) const { return model.jointIndex(joint); }
  const SE3& pose(int b) const { return data.oMi[b]; }
  Vector3 worldAxis(int b) const { return data.oMi[b].R * model.axis[b]; }
};

std::shared_ptr<const NumericalModule> build(const Submechanism& mod, const Source& src,
                                             std::vector<LoopConstraintSpec> loops, const std::string& source_file) {
  ModuleSpec num = mod.spec();
  num.type = "NUMERICAL";
  num.loop_constraints = std::move(loops);
  std::string tree_file;
  if (src.is_tree) {
    tree_file = num.file_path;
    num.file_path.clear();
  }
  return std::make_shared<const NumericalModule>(num, source_file, tree_file);
}

// The lambda: a revolute cut at the piston end about the passive axis (RrprModule's loop).
std::shared_ptr<const NumericalModule> lambdaTwin(const RrprModule& mod, const std::string& source_file) {
  const ModuleSpec& spec = mod.spec();
  const Source src(spec);
  const int bp = src.body(spec.spanning_tree[mod.passiveIndex()]);
  const int ba = src.body(spec.spanning_tree[mod.actuatorIndex()]);
  const int bc = src.body(spec.spanning_tree[mod.crankIndex()]);
  const Vector3 n = (src.pose(ba).R.transpose() * src.worldAxis(bp)).normalized();
  const Vector3 e1 = n.unitOrthogonal();
  const Vector3 e2 = n.cross(e1);
  LoopConstraintSpec lc;
  lc.cut_joint = spec.spanning_tree[mod.actuatorIndex()] + "_cut";
  lc.predecessor_body = src.model.body_name[ba];
  lc.successor_body = src.model.body_name[bc];
  lc.axes = {axisOf("loopT1", Vector3::Zero(), e1), axisOf("loopT2", Vector3::Zero(), e2)};
  return build(mod, src, {lc}, source_file);
}

// The ankle: at each rod end a universal cut between the rod and the E link, whose axes are the
// rod and the tangent τ of the rod end's circle about E made orthogonal to the rod (the joint the
// analytical closure solves for): three translations and the rotation about τ × rod.
std::shared_ptr<const NumericalModule> ankleTwin(const Sprr2u1Module& mod, const std::string& source_file) {
  const ModuleSpec& spec = mod.spec();
  const Source src(spec);
  std::vector<LoopConstraintSpec> loops;
  for (int i = 0; i < 2; ++i) {
    const Sprr2u1Module::Leg& leg = mod.leg(i);
    const int ba = src.body(spec.spanning_tree[leg.iAct]);
    const int be = src.body(spec.spanning_tree[leg.iE]);
    const SE3& rod_frame = src.pose(ba);
    const Vector3 rod = src.worldAxis(ba).normalized();
    const Vector3 t = src.worldAxis(be).cross(rod_frame.p - src.pose(be).p);
    const Vector3 tau = (t - t.dot(rod) * rod).normalized();
    const Vector3 c = rod_frame.R.transpose() * tau.cross(rod).normalized();
    // NumericalModule fixes the universal joint's first axis in the predecessor: the cut frame's
    // z axis made orthogonal to c (its y axis when c is along z). That must be the rod.
    const Vector3 rod_local = src.model.axis[ba].normalized();
    const Vector3 e = std::abs(c.z()) < 0.9 ? Vector3::UnitZ() : Vector3::UnitY();
    const Vector3 f1 = (e - e.dot(c) * c).normalized();
    if (std::abs(f1.dot(rod_local)) < 1.0 - 1e-9) {
      throw ModelError(source_file, "module '" + spec.label() + "'",
                       "the rod of leg " + std::to_string(i + 1) +
                           " is not along its link frame's z (or y) axis: its universal cut joint cannot be "
                           "expressed as a loop constraint for the implicit dynamics");
    }
    LoopConstraintSpec lc;
    lc.cut_joint = spec.spanning_tree[leg.iAct] + "_rod_end";
    lc.predecessor_body = src.model.body_name[ba];
    lc.successor_body = src.model.body_name[be];
    addTranslations(lc);
    lc.axes.push_back(axisOf("loopR", c, Vector3::Zero()));
    loops.push_back(lc);
  }
  return build(mod, src, loops, source_file);
}

// The torso and wrists: a spherical cut at each rod end, between the rod and the platform.
std::shared_ptr<const NumericalModule> spuTwin(const Spu2u1Module& mod, const std::string& source_file) {
  const ModuleSpec& spec = mod.spec();
  const Source src(spec);
  std::vector<LoopConstraintSpec> loops;
  for (const std::string& a : spec.active) {
    LoopConstraintSpec lc;
    lc.cut_joint = a + "_rod_end";
    lc.predecessor_body = src.model.body_name[src.body(a)];
    lc.successor_body = mod.platformLink();
    addTranslations(lc);
    loops.push_back(lc);
  }
  return build(mod, src, loops, source_file);
}

}  // namespace

std::shared_ptr<const NumericalModule> cutJointTwin(const Submechanism& mod, const std::string& source_file) {
  if (const auto* r = dynamic_cast<const RrprModule*>(&mod)) return lambdaTwin(*r, source_file);
  if (const auto* a = dynamic_cast<const Sprr2u1Module*>(&mod)) return ankleTwin(*a, source_file);
  if (const auto* t = dynamic_cast<const Spu2u1Module*>(&mod)) return spuTwin(*t, source_file);
  return nullptr;
}

}  // namespace spindle::detail
