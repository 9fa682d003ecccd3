#include "spindle/submechanisms/rrpr.hpp"

#include "module_geometry.hpp"
#include "plain_vectors.hpp"

#include "spindle/submechanisms/numerical.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "../spatial/sin_cos.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;
using detail::str;

using Vector2 = Eigen::Vector2d;

// The published module URDFs give angles to five digits, so their "parallel" axes differ by a few
// 1e-5 rad; anything beyond this is a different mechanism, not rounding.
constexpr double kAxisTolerance = 1e-3;  // [rad]
// Relative to the module's length scale: below this the triangle O–B–P has collapsed.
constexpr double kCollapseTolerance = 1e-9;
// On sin α, α being half the angle between the two crank solutions: at α = 0 they merge (the
// crank and the actuator are collinear) and u no longer determines ẏ.
constexpr double kFoldTolerance = 1e-9;

double cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Into [−π, π].
double wrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

struct Roles {
  int crank, passive, actuator;
};

// Module coordinates of the three joints, from the lists of the submechanism file.
Roles rolesOf(const ModuleSpec& spec, const std::string& source) {
  const std::string who = moduleLabel(spec);
  const auto count = [](const std::vector<std::string>& v) { return std::to_string(v.size()); };
  if (spec.spanning_tree.size() != 3) {
    throw ModelError(source, who,
                     "a 1-RRPR module has 3 spanning-tree joints (crank, passive revolute, actuator), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 1) {
    throw ModelError(source, who,
                     "a 1-RRPR module has one independent joint (the crank), not " + count(spec.independent));
  }
  if (spec.active.size() != 1) {
    throw ModelError(source, who, "a 1-RRPR module has one active joint (the actuator), not " + count(spec.active));
  }
  Roles r{indexOf(spec.spanning_tree, spec.independent[0]), -1, indexOf(spec.spanning_tree, spec.active[0])};
  if (r.crank < 0) {
    throw ModelError(source, who, "independent joint '" + spec.independent[0] + "' is not in its spanning tree");
  }
  if (r.actuator < 0) {
    throw ModelError(source, who, "active joint '" + spec.active[0] + "' is not in its spanning tree");
  }
  if (r.crank == r.actuator) {
    throw ModelError(source, who,
                     "joint '" + spec.active[0] + "' cannot be both the independent crank and the actuator");
  }
  r.passive = 3 - r.crank - r.actuator;
  return r;
}

int actuatorOf(const ModuleSpec& spec, const std::string& source) { return rolesOf(spec, source).actuator; }

// Projection onto the plane normal to the passive axis, in the fixed basis (u₁, u₂).
struct PlaneBasis {
  Vector3 u1, u2;
  Vector2 operator()(const Vector3& v) const { return {u1.dot(v), u2.dot(v)}; }
};

}  // namespace

RrprModule::RrprModule(const ModuleSpec& spec, const std::string& source_file)
    : Submechanism(spec, 3, 3, 1, 1, 1, {actuatorOf(spec, source_file)}), source_(source_file) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  if (file.empty()) throw ModelError(source_file, who, "a 1-RRPR module needs a file_path to its URDF");
  const Roles roles = rolesOf(spec, source_file);
  i_crank_ = roles.crank;
  i_passive_ = roles.passive;
  i_act_ = roles.actuator;
  const std::string& crank_name = spec.spanning_tree[i_crank_];
  const std::string& passive_name = spec.spanning_tree[i_passive_];
  const std::string& act_name = spec.spanning_tree[i_act_];

  // The file is the module URDF or a spanning tree containing the module: joints are found by
  // name and placed relative to their common parent, so either works.
  const Model model = loadUrdf(file);
  const int bc = model.jointIndex(crank_name);
  const int bp = model.jointIndex(passive_name);
  const int ba = model.jointIndex(act_name);
  const auto fail = [&](const std::string& reason) { throw ModelError(file, who, reason); };
  if (model.joint_type[bc] != JointType::Revolute) fail("the independent joint '" + crank_name + "' must be revolute");
  if (model.joint_type[bp] != JointType::Revolute) fail("the passive joint '" + passive_name + "' must be revolute");
  if (model.joint_type[ba] != JointType::Prismatic) fail("the active joint '" + act_name + "' must be prismatic");
  if (model.parent[bc] != model.parent[bp]) {
    fail("the crank '" + crank_name + "' and the passive joint '" + passive_name + "' must hang from the same link");
  }
  if (model.parent[ba] != bp) {
    fail("the actuator '" + act_name + "' must hang from the child link of the passive joint '" + passive_name + "'");
  }

  // The loop at q = 0, in the frame of the common parent link.
  const SE3& Xc = model.joint_placement[bc];
  const SE3& Xp = model.joint_placement[bp];
  const SE3& Xa = model.joint_placement[ba];
  const Vector3 O = Xc.p;
  const Vector3 B = Xp.p;
  const Vector3 P0 = Xp.act(Xa.p);
  const Vector3 a_c = Xc.R * model.axis[bc];
  const Vector3 a_B = Xp.R * model.axis[bp];
  const Vector3 e3 = Xp.R * (Xa.R * model.axis[ba]);
  const double tilt = std::asin(std::min(1.0, a_c.cross(a_B).norm()));
  if (tilt > kAxisTolerance) {
    throw NonPlanarLambdaError(file, who,
                               "the axes of '" + crank_name + "' and '" + passive_name + "' are not parallel (" +
                                   str(tilt) + " rad apart); a 1-RRPR module is planar");
  }
  const double skew_angle = std::asin(std::min(1.0, std::abs(e3.dot(a_B))));
  if (skew_angle > kAxisTolerance) {
    fail("the axis of '" + act_name + "' is not normal to the revolute axes (" + str(skew_angle) + " rad off)");
  }

  if (std::max(tilt, skew_angle) > 1e-12) {
    notes_.push_back(who + ": axes parallel to " + str(tilt) + " rad and the actuator axis normal to " +
                     str(skew_angle) + " rad; the loop is closed in the plane normal to '" + passive_name + "'");
  }

  PlaneBasis X;
  const Vector3 BP = P0 - B;
  const Vector3 BP_plane = BP - a_B * a_B.dot(BP);
  X.u1 = BP_plane.norm() > 0.0 ? Vector3(BP_plane.normalized()) : a_B.unitOrthogonal();
  X.u2 = a_B.cross(X.u1);

  // P(θ) − B = (O − B) + Rot(a_c, θ) r, expanded by Rodrigues' formula.
  const Vector3 r = P0 - O;
  const Vector3 r_axial = a_c * a_c.dot(r);
  geo_.c0 = X(O - B + r_axial);
  geo_.c1 = X(r - r_axial);
  geo_.c2 = X(a_c.cross(r));
  const Vector2 e = X(e3);
  const Vector2 s0 = X(BP);
  geo_.eps = e.norm();
  geo_.e_hat = e / geo_.eps;
  const Vector2 n_hat(-geo_.e_hat.y(), geo_.e_hat.x());
  geo_.sigma = s0.dot(geo_.e_hat);
  geo_.h = s0.dot(n_hat);
  geo_.mode = geo_.sigma >= 0.0 ? 1.0 : -1.0;
  geo_.length_scale = std::max({geo_.c0.norm(), geo_.c1.norm(), s0.norm()});

  const double tiny = kCollapseTolerance * geo_.length_scale;
  if (geo_.c1.norm() <= tiny) fail("the cut point (origin of the actuator's child link) lies on the crank axis");
  if (std::abs(geo_.sigma) <= tiny) {
    fail("at q = 0 the cut point lies on the normal from the passive pivot to the actuator line (collapsed triangle)");
  }
  const double a = 2.0 * geo_.c0.dot(geo_.c1);
  const double b = 2.0 * geo_.c0.dot(geo_.c2);
  if (std::hypot(a, b) <= tiny * geo_.length_scale) {
    fail("the crank pivot coincides with the passive pivot in the plane: the actuator cannot move the crank");
  }

  // The forward map's reference branch is the one that returns θ = 0 for u = 0.
  ref_branch_ = 1.0;
  std::array<double, 2> theta{};
  double sin_alpha = 0.0;
  if (crankAngles(0.0, theta, sin_alpha) == Reach::Inside && std::abs(theta[1]) < std::abs(theta[0])) {
    ref_branch_ = -1.0;
  }
}

ModuleState RrprModule::createState() const {
  ModuleState s = Submechanism::createState();
  closeAt(0.0, 0.0, s);
  return s;
}

void RrprModule::throwOutside(const std::string& what) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), what);
}

// Messages are composed only on the error paths: the callers run inside allocation-free loops.
void RrprModule::throwForActuator(double u, const char* why) const {
  throwOutside("actuator value u = " + (std::isfinite(u) ? str(u) + " m" : str(u)) + why);
}

void RrprModule::closeAt(double theta, double theta_dot, ModuleState& s) const {
  const PlanarGeometry& geo = geo_;
  if (!std::isfinite(theta) || !std::isfinite(theta_dot)) {
    throwOutside("crank angle y = " + str(theta) + " rad (velocity " + str(theta_dot) + ") is not finite");
  }
  double sn = 0.0;
  double c = 1.0;
  detail::sinCos(theta, sn, c);
  const Vector2 p = geo.c0 + geo.c1 * c + geo.c2 * sn;  // P − B and its θ-derivatives
  const Vector2 p1 = geo.c2 * c - geo.c1 * sn;
  const Vector2 p2 = -(geo.c1 * c + geo.c2 * sn);
  const double rho2 = p.squaredNorm();
  // Book eq. 7.18 generalised: ℓ = σ + ε d is where P sits along the actuator line.
  const double ell2 = rho2 - geo.h * geo.h;
  const double tiny = kCollapseTolerance * geo.length_scale;
  if (!(ell2 > tiny * tiny)) {
    throwOutside("crank angle y = " + str(theta) +
                 " rad is outside the workspace: the cut point reaches the passive pivot's normal to the actuator line "
                 "(collinear, degenerate triangle)");
  }
  const double ell = geo.mode * std::sqrt(ell2);
  const Vector2 n_hat(-geo.e_hat.y(), geo.e_hat.x());
  const Vector2 w = ell * geo.e_hat + geo.h * n_hat;  // attachment point at φ = 0
  // Book eq. 7.17 generalised: φ turns w onto p.
  // (detail::angleOf: glibc's atan2 was a third of the closure.)
  const double phi = detail::angleOf(cross2(w, p), w.dot(p));

  // φ = ∠p − atan2(h, ℓ), differentiated twice in θ (book eqs. 7.20, 7.22 for h = 0).
  const double pp1 = p.dot(p1);
  const double inv_ell = 1.0 / ell;
  const double inv_rho2 = 1.0 / rho2;
  const double ell_1 = pp1 * inv_ell;
  const double ell_2 = (p1.squaredNorm() + p.dot(p2) - ell_1 * ell_1) * inv_ell;
  const double num_1 = cross2(p, p1) + geo.h * ell_1;
  const double phi_1 = num_1 * inv_rho2;
  const double phi_2 = (cross2(p, p2) + geo.h * ell_2 - 2.0 * phi_1 * pp1) * inv_rho2;

  s.y[0] = theta;
  s.q[i_crank_] = theta;
  s.q[i_passive_] = phi;
  s.q[i_act_] = (ell - geo.sigma) / geo.eps;
  s.G(i_crank_, 0) = 1.0;
  s.G(i_passive_, 0) = phi_1;
  s.G(i_act_, 0) = ell_1 / geo.eps;
  const double td2 = theta_dot * theta_dot;
  s.g[i_crank_] = 0.0;
  s.g[i_passive_] = phi_2 * td2;
  s.g[i_act_] = ell_2 / geo.eps * td2;
  updateActuatorJacobian(s);
}

void RrprModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const { closeAt(y[0], yd[0], s); }

RrprModule::Reach RrprModule::crankAngles(double u, std::array<double, 2>& theta, double& sin_alpha) const {
  const PlanarGeometry& geo = geo_;
  if (!std::isfinite(u)) return Reach::NotFinite;
  const double ell = geo.sigma + geo.eps * u;
  if (geo.mode * ell <= kCollapseTolerance * geo.length_scale) return Reach::ThroughPivot;
  const double R2 = ell * ell + geo.h * geo.h;  // |P − B|² the actuator asks for (book eq. 3.21)
  // |p(θ)|² = k₀ + a cos θ + b sin θ + (second harmonic, zero for exactly parallel axes).
  const double a = 2.0 * geo.c0.dot(geo.c1);
  const double b = 2.0 * geo.c0.dot(geo.c2);
  const double k0 = geo.c0.squaredNorm() + 0.5 * (geo.c1.squaredNorm() + geo.c2.squaredNorm());
  const double cos_alpha = (R2 - k0) / std::hypot(a, b);
  if (!(std::abs(cos_alpha) <= 1.0)) return Reach::BeyondTriangle;
  const double alpha = std::acos(cos_alpha);
  const double psi = std::atan2(b, a);

  // Book eq. 3.23: θ = ψ ± α. The second harmonic of a near-parallel URDF (~1e-10 relative)
  // shifts the roots by ~1e-11; a few Newton steps on |p(θ)|² = R² remove it.
  bool converged = true;
  std::array<double, 2> out{};
  for (int k = 0; k < 2; ++k) {
    double t = psi + (k == 0 ? ref_branch_ : -ref_branch_) * alpha;
    bool done = false;
    for (int it = 0; it < 6 && !done; ++it) {
      double sn = 0.0;
      double c = 1.0;
      detail::sinCos(t, sn, c);
      const Vector2 p = geo.c0 + geo.c1 * c + geo.c2 * sn;
      const double slope = 2.0 * p.dot(geo.c2 * c - geo.c1 * sn);
      if (slope == 0.0) break;
      const double dt = (p.squaredNorm() - R2) / slope;
      t -= dt;
      // Newton converges quadratically: after a step of 1e-9 rad the error is at round-off.
      done = std::abs(dt) <= 1e-9;
    }
    converged = converged && done;
    out[k] = wrapAngle(t);
  }
  theta = out;
  // Near the fold the polish may not settle; treat it as the collinear configuration.
  sin_alpha = converged ? std::sin(alpha) : 0.0;
  return Reach::Inside;
}

std::vector<VectorX> RrprModule::solutions(ConstVectorRef u) const {
  std::array<double, 2> theta{};
  double sin_alpha = 0.0;
  if (crankAngles(u[0], theta, sin_alpha) != Reach::Inside) return {};
  return {VectorX::Constant(1, theta[0]), VectorX::Constant(1, theta[1])};
}

void RrprModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  const double d = u[0];
  std::array<double, 2> theta{};
  double sin_alpha = 0.0;
  switch (crankAngles(d, theta, sin_alpha)) {
    case Reach::Inside: break;
    case Reach::NotFinite: throwForActuator(d, " is not finite");
    case Reach::ThroughPivot:
      throwForActuator(d, " is outside the workspace: it would move the cut point through the passive pivot");
    case Reach::BeyondTriangle:
      throwForActuator(d, " is outside the workspace: the crank cannot reach that actuator length");
  }
  if (sin_alpha < kFoldTolerance) {
    throwForActuator(d,
                     " gives the collinear (singular) configuration: both assembly modes meet and u does not "
                     "determine the crank");
  }
  // The assembly mode continuous with the previous solution: the nearer of the two, unwrapped
  // around it so that y does not jump by 2π.
  const double prev = std::isfinite(s.y[0]) ? s.y[0] : 0.0;
  const double d0 = wrapAngle(theta[0] - prev);
  const double d1 = wrapAngle(theta[1] - prev);
  closeAt(prev + (std::abs(d0) <= std::abs(d1) ? d0 : d1), 0.0, s);
}

namespace {
// The lambda's loop as NUMERICAL: a revolute cut at the origin of the piston's link (where it is
// pinned to the crank link), constraining the translations normal to the passive axis.
SubmechanismPtr numericalLambda(const ModuleSpec& spec, const std::string& source_file, const std::string& why) {
  const Model model = loadUrdf(spec.file_path);
  const Roles roles = rolesOf(spec, source_file);
  const int bp = model.jointIndex(spec.spanning_tree[roles.passive]);
  const int ba = model.jointIndex(spec.spanning_tree[roles.actuator]);
  const int bc = model.jointIndex(spec.spanning_tree[roles.crank]);
  // Passive axis in the piston link's frame (the piston only translates relative to it).
  const Vector3 n = (model.joint_placement[ba].R.transpose() * model.axis[bp]).normalized();
  const Vector3 e1 = n.unitOrthogonal();
  const Vector3 e2 = n.cross(e1);
  ModuleSpec num = spec;
  num.type = "NUMERICAL";
  LoopConstraintSpec lc;
  lc.cut_joint = spec.spanning_tree[roles.actuator] + "_cut";
  lc.predecessor_body = model.body_name[ba];
  lc.successor_body = model.body_name[bc];
  for (const Vector3& e : {e1, e2}) {
    ConstraintAxis ax;
    ax.name = "in-plane translation";
    ax.axis << Vector3::Zero(), e;
    lc.axes.push_back(ax);
  }
  num.loop_constraints = {lc};
  // The file is either the module URDF or a spanning tree that contains the module.
  const bool is_tree = model.nv > static_cast<int>(spec.spanning_tree.size());
  std::string tree_file;
  if (is_tree) {
    tree_file = spec.file_path;
    num.file_path.clear();
  }
  auto mod = std::make_shared<NumericalModule>(num, source_file, tree_file);
  mod->addNote(moduleLabel(spec) + ": " + why + "; closed numerically with a revolute cut at the piston end instead");
  return mod;
}
}  // namespace

SubmechanismPtr createRrprModule(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<RrprModule>(spec, source_file);
  } catch (const NonPlanarLambdaError& e) {
    return numericalLambda(spec, source_file, e.reason());
  }
}

}  // namespace spindle
