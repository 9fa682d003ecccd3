#pragma once
// What the Stewart–Gough modules (6-UPS, 6-RUS) share (internal header): the platform chain of six
// independent joints (reading it from the URDF, the platform pose and its motion), the damped
// Newton forward map in six dimensions and the NUMERICAL fallback with spherical cuts.

#include "module_geometry.hpp"
#include "stewart_modes.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "spindle/io/urdf.hpp"
#include "spindle/model/model.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/platform_chain.hpp"

namespace spindle::detail {

using PlatformChain = std::array<PlatformJoint, 6>;

/// Slack on the URDF limits, so that a pose exactly at a limit is inside.
inline constexpr double kLimitSlack = 1e-12;

inline bool withinLimits(const JointLimits& l, double x) {
  return x >= l.lower - kLimitSlack && x <= l.upper + kLimitSlack;
}

/// "(y0, ..., y5)" for messages.
inline std::string vec6(const Vector6& x) {
  std::string s = "(";
  for (int i = 0; i < 6; ++i) s += str(x[i]) + (i < 5 ? ", " : ")");
  return s;
}

/// The platform pose in the base frame and the unit twists of the chain joints (base frame, chain
/// order from the base).
struct PlatformPose {
  SE3 T;
  std::array<Motion, 6> S;
};

inline PlatformPose platformPoseOf(const PlatformChain& chain, const Vector6& y) {
  PlatformPose P;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const PlatformJoint& c = chain[k];
    const SE3 Tj = P.T * c.X;
    const Vector3 w = Tj.R * c.axis;
    const double x = y[c.yi];
    if (c.prismatic) {
      P.S[k] = Motion(Vector3::Zero(), w);
      P.T = SE3(Tj.R, Tj.p + x * w);
    } else {
      P.S[k] = revoluteTwist(w, Tj.p);
      P.T = SE3(Tj.R * rotation(c.axis, x), Tj.p);
    }
  }
  return P;
}

/// The platform's twist V and its acceleration A at ÿ = 0 (each joint's screw moves with the
/// links before it: Σ_k V_{k−1} × S_k ẏ_k), and the chain's twists in y order.
inline void platformMotion(const PlatformChain& chain, const PlatformPose& P, const Vector6& yd, Motion& V, Motion& A,
                           std::array<Motion, 6>& S_y) {
  V = Motion();
  A = Motion();
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Motion Sk = P.S[k] * yd[chain[k].yi];
    A += V.cross(Sk);
    V += Sk;
    S_y[static_cast<std::size_t>(chain[k].yi)] = P.S[k];
  }
}

/// The joints of the module that hang from `body`'s link.
inline std::vector<int> moduleChildren(const Model& model, const ModuleSpec& spec, int body) {
  std::vector<int> out;
  for (int n : model.children[body]) {
    if (indexOf(spec.spanning_tree, model.joint_name[n]) >= 0) out.push_back(n);
  }
  return out;
}

/// The bodies (joint indices) around the platform chain.
struct PlatformChainRoles {
  int first = -1;     ///< the chain's first joint
  int base = -1;      ///< the base link (parent of the first joint)
  int platform = -1;  ///< the platform link (the last joint)
};

/// Reads the chain of the six independent joints: the one whose parent is outside the module,
/// then each next one on the previous one's link; `bad(reason)` throws.
template <typename Bad>
PlatformChainRoles readPlatformChain(const Model& model, const ModuleSpec& spec, PlatformChain& chain, Bad&& bad) {
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto inModule = [&](int body) { return coord(body) >= 0; };
  const auto independent = [&](int body) { return body > 0 && indexOf(spec.independent, model.joint_name[body]) >= 0; };
  PlatformChainRoles r;
  for (const std::string& name : spec.independent) {
    const int j = model.jointIndex(name);
    if (inModule(model.parent[j])) continue;
    if (r.first >= 0) {
      bad("independent joints '" + model.joint_name[r.first] + "' and '" + name +
          "' both hang from outside the module");
    }
    r.first = j;
  }
  if (r.first < 0) bad("no independent joint hangs from the module's base link");
  r.base = model.parent[r.first];
  int body = r.first;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (!independent(body)) {
      bad("the independent joints must form one chain of six joints from the base link; '" + model.joint_name[body] +
          "' follows '" + model.joint_name[model.parent[body]] + "'");
    }
    const bool prismatic = model.joint_type[body] == JointType::Prismatic;
    if (!prismatic && model.joint_type[body] != JointType::Revolute) {
      bad("platform joint '" + model.joint_name[body] + "' must be revolute or prismatic");
    }
    PlatformJoint& c = chain[k];
    c.X = model.joint_placement[body];
    c.axis = model.axis[body];
    c.prismatic = prismatic;
    c.coord = coord(body);
    c.yi = indexOf(spec.independent, model.joint_name[body]);
    const std::vector<int> next = moduleChildren(model, spec, body);
    if (k + 1 < chain.size()) {
      if (next.size() != 1) {
        bad("platform joint '" + model.joint_name[body] +
            "' must carry exactly one module joint (the next platform joint)");
      }
      body = next[0];
    } else if (!next.empty()) {
      bad("'" + model.joint_name[next[0]] + "' hangs from the platform; the legs end in spherical cut joints");
    }
  }
  r.platform = body;
  return r;
}

/// Newton on the IK with step halving (the 6-DOF version of damped_newton.hpp): a full step near
/// the workspace edge can jump to where the IK has no solution. `evaluate(y, u, A_or_null)`
/// returns nullptr or why y is outside the workspace.
template <typename Evaluate>
const char* dampedNewton6(Evaluate&& evaluate, const Vector6& u, Vector6& y, int max_iterations, double tolerance) {
  Vector6 uy;
  Vector6 u_try;
  Matrix6 A;
  if (evaluate(y, uy, &A)) {
    y.setZero();
    if (evaluate(y, uy, &A)) return "the reference configuration is outside the workspace";
  }
  double res = (u - uy).cwiseAbs().maxCoeff();
  for (int it = 0; it < max_iterations && res > tolerance; ++it) {
    const Eigen::PartialPivLU<Matrix6> lu(A);
    if (!(lu.rcond() > 1e-12)) return "the actuator Jacobian is singular (actuation singularity)";
    const Vector6 step = lu.solve(u - uy);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-3 && !accepted; lambda *= 0.5) {
      const Vector6 y_try = y + lambda * step;
      if (evaluate(y_try, u_try, nullptr)) continue;
      const double res_try = (u - u_try).cwiseAbs().maxCoeff();
      // Close to convergence rounding may stall the residual; take the full step there anyway.
      if (res_try < res || (lambda == 1.0 && res < 1e3 * tolerance)) {
        y = y_try;
        accepted = true;
      }
    }
    if (!accepted) return "Newton's method stalled (u is outside the workspace?)";
    evaluate(y, uy, &A);
    res = (u - uy).cwiseAbs().maxCoeff();
  }
  if (!(res <= tolerance)) return "Newton's method did not converge (u is outside the workspace?)";
  return nullptr;
}

/// The chain coordinates y of a platform pose: Newton on the pose error twist from y = 0, the
/// revolute coordinates wrapped to (−π, π]; nullptr or why it failed.
inline const char* chainCoordinates(const PlatformChain& chain, const SE3& target, double length_scale, Vector6& y) {
  y.setZero();
  constexpr int kIterations = 60;
  constexpr double kMaxStep = 0.5;  // [rad, m] per step, so that Newton stays on one Euler branch
  for (int it = 0; it < kIterations; ++it) {
    const PlatformPose P = platformPoseOf(chain, y);
    const Eigen::AngleAxisd turn(Matrix3(target.R * P.T.R.transpose()));
    const Vector3 w = turn.angle() * turn.axis();
    const Vector3 dp = target.p - P.T.p;
    if (w.norm() < 1e-14 && dp.norm() < 1e-14 * length_scale) {
      for (const PlatformJoint& c : chain) {
        if (!c.prismatic) y[c.yi] = std::remainder(y[c.yi], 2.0 * std::numbers::pi);
      }
      return nullptr;
    }
    Matrix6 S;
    for (std::size_t k = 0; k < chain.size(); ++k) S.col(chain[k].yi) = P.S[k].toVector();
    Vector6 xi;
    xi << w, dp - w.cross(P.T.p);  // the error as a spatial twist (ω, velocity at the base origin)
    const Eigen::PartialPivLU<Matrix6> lu(S);
    if (!(lu.rcond() > 1e-12)) return "the platform chain is singular at this pose";
    Vector6 step = lu.solve(xi);
    const double biggest = step.cwiseAbs().maxCoeff();
    if (biggest > kMaxStep) step *= kMaxStep / biggest;
    y += step;
  }
  return "Newton's method on the platform chain did not converge";
}

/// Every real assembly of `legs` (stewartAssemblies) as platform poses, the one nearest
/// `reference` first.
inline std::vector<SE3> platformAssemblies(const StewartLegs& legs, const SE3& reference, double length_scale) {
  // Any fixed γ off a measure-zero set works; a fixed one makes the result reproducible.
  const std::complex<double> gamma(0.6129, -0.7902);
  std::vector<SE3> out;
  for (const StewartPose& P : stewartAssemblies(legs, gamma)) out.emplace_back(P.R, P.p);
  const auto distance = [&](const SE3& T) {
    return (T.R - reference.R).norm() + (T.p - reference.p).norm() / length_scale;
  };
  std::sort(out.begin(), out.end(), [&](const SE3& a, const SE3& b) { return distance(a) < distance(b); });
  return out;
}

/// The y of each pose inside the workspace, nearest y = 0 first: the chain inverted, then Newton
/// on the IK (`solve_forward(u, y)`), which must stay in the pose's mode. `evaluate(y, u, A)` and
/// `pose_of(y)` as in the modules.
template <typename Evaluate, typename SolveForward, typename PoseOf>
std::vector<VectorX> modesInWorkspace(const PlatformChain& chain, const std::vector<SE3>& poses, const Vector6& u,
                                      double length_scale, Evaluate&& evaluate, SolveForward&& solve_forward,
                                      PoseOf&& pose_of) {
  std::vector<VectorX> out;
  for (const SE3& T : poses) {
    Vector6 y;
    Vector6 uy;
    if (chainCoordinates(chain, T, length_scale, y) || evaluate(y, uy)) continue;  // outside the workspace
    if (solve_forward(u, y)) continue;
    const SE3 Ty = pose_of(y);
    if ((Ty.R - T.R).cwiseAbs().maxCoeff() > 1e-8 || (Ty.p - T.p).cwiseAbs().maxCoeff() > 1e-8 * length_scale) {
      continue;
    }
    out.emplace_back(y);
  }
  std::sort(out.begin(), out.end(), [](const VectorX& a, const VectorX& b) { return a.norm() < b.norm(); });
  return out;
}

/// The module as NUMERICAL: a spherical cut joint at each rod end (`rod_end_links[i]`, the link
/// whose origin is the rod end of leg spec.active[i]), three translations relative to the
/// platform link; with a note saying why.
inline SubmechanismPtr numericalStewart(const ModuleSpec& spec, const std::string& source_file, const Model& model,
                                        const std::vector<std::string>& rod_end_links, const std::string& why) {
  // The platform: the independent joint that carries no other independent joint.
  int platform = -1;
  for (const std::string& name : spec.independent) {
    const int j = model.jointIndex(name);
    const bool carries = std::any_of(spec.independent.begin(), spec.independent.end(),
                                     [&](const std::string& o) { return model.parent[model.jointIndex(o)] == j; });
    if (!carries) platform = j;
  }
  ModuleSpec num = spec;
  num.type = "NUMERICAL";
  num.loop_constraints.clear();
  for (std::size_t i = 0; i < spec.active.size(); ++i) {
    LoopConstraintSpec lc;
    lc.cut_joint = spec.active[i] + "_rod_end";
    lc.predecessor_body = rod_end_links[i];
    lc.successor_body = model.body_name[platform];
    for (int k = 0; k < 3; ++k) {
      ConstraintAxis ax;
      ax.name = std::string("translation ") + "xyz"[k];
      ax.axis[3 + k] = 1.0;
      lc.axes.push_back(ax);
    }
    num.loop_constraints.push_back(lc);
  }
  const bool is_tree = model.nv > static_cast<int>(spec.spanning_tree.size());
  std::string tree_file;
  if (is_tree) {
    tree_file = spec.file_path;
    num.file_path.clear();
  }
  auto mod = std::make_shared<NumericalModule>(num, source_file, tree_file);
  mod->addNote(moduleLabel(spec) + ": " + why +
               "; closed numerically with spherical cut joints (three translations) at the rod ends instead");
  return mod;
}

}  // namespace spindle::detail
