#include "spindle/submechanisms/slider_crank.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "module_geometry.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;
using detail::str;

using Matrix32 = Eigen::Matrix<double, 3, 2>;

// Relative to L²: below this discriminant the two slider roots have merged (the rod is normal to
// the slider line) and the slider velocity is undefined.
constexpr double kFoldTolerance = 1e-12;
// A ball's or universal's axes must meet at one point, and the SS spin axis must be the rod.
constexpr double kGeometryTolerance = 1e-9;
// Crank angles sampled at load to tell whether the crank turns fully.
constexpr int kTurnSamples = 720;

struct Roles {
  int crank = -1, b1 = -1, b2 = -1, spin = -1, slider = -1;
};

// Joints of the module by topology: the crank is the independent joint, the slider the one
// prismatic joint, the pin joints the chain that hangs from the crank.
Roles rolesOf(const ModuleSpec& spec, const std::string& source, const Model* model) {
  const std::string who = moduleLabel(spec);
  const auto n = static_cast<int>(spec.spanning_tree.size());
  if (n != 4 && n != 5) {
    throw ModelError(source, who,
                     "a 3D-SLIDER-CRANK module has 4 (SU) or 5 (SS) spanning-tree joints (crank, the rod's pin "
                     "joints, slider), not " +
                         std::to_string(n));
  }
  if (spec.independent.size() != 1 || spec.active.size() != 1 || spec.independent[0] != spec.active[0]) {
    throw ModelError(source, who,
                     "a 3D-SLIDER-CRANK module has one independent joint, the crank, which is also its one active "
                     "joint");
  }
  detail::requireJointsInSpanningTree(spec, source, who);
  Roles r;
  r.crank = indexOf(spec.spanning_tree, spec.independent[0]);
  if (model == nullptr) return r;
  const std::string& file = spec.file_path;
  const auto body = [&](int k) { return model->jointIndex(spec.spanning_tree[k]); };
  for (int k = 0; k < n; ++k) {
    if (model->joint_type[body(k)] == JointType::Prismatic) {
      if (r.slider >= 0) throw ModelError(file, who, "has more than one prismatic joint; the slider is the only one");
      r.slider = k;
    } else if (model->joint_type[body(k)] != JointType::Revolute) {
      throw ModelError(file, who, "joint '" + spec.spanning_tree[k] + "' must be revolute or prismatic");
    }
  }
  if (r.slider < 0) throw ModelError(file, who, "has no prismatic joint (the slider)");
  if (r.slider == r.crank) throw ModelError(file, who, "the crank must be revolute, not the prismatic slider");
  if (model->parent[body(r.slider)] != model->parent[body(r.crank)]) {
    throw ModelError(file, who, "the slider and the crank must hang from the same link (the ground)");
  }
  // Walk the rod chain from the crank: each pin joint hangs from the previous one's link.
  std::array<int, 3> chain{-1, -1, -1};
  int parent_body = body(r.crank);
  const int pins = n - 2;
  for (int c = 0; c < pins; ++c) {
    for (int k = 0; k < n; ++k) {
      if (k != r.crank && k != r.slider && model->parent[body(k)] == parent_body) chain.at(c) = k;
    }
    if (chain.at(c) < 0) {
      throw ModelError(file, who,
                       "the rod's pin joints must form a chain hanging from the crank link (joint " +
                           std::to_string(c + 1) + " of " + std::to_string(pins) + " not found)");
    }
    parent_body = body(chain.at(c));
  }
  r.b1 = chain[0];
  r.b2 = chain[1];
  r.spin = pins == 3 ? chain[2] : -1;
  return r;
}

int crankOf(const ModuleSpec& spec, const std::string& source) { return rolesOf(spec, source, nullptr).crank; }

}  // namespace

SliderCrankModule::SliderCrankModule(const ModuleSpec& spec, const std::string& source_file)
    : Submechanism(spec, static_cast<int>(spec.spanning_tree.size()), static_cast<int>(spec.spanning_tree.size()), 1, 1,
                   1, {crankOf(spec, source_file)}),
      source_(source_file) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  if (file.empty()) throw ModelError(source_file, who, "a 3D-SLIDER-CRANK module needs a file_path to its URDF");
  const Model model = loadUrdf(file);
  const Roles r = rolesOf(spec, source_file, &model);
  i_crank_ = r.crank;
  i_b1_ = r.b1;
  i_b2_ = r.b2;
  i_spin_ = r.spin;
  i_slider_ = r.slider;
  const auto fail = [&](const std::string& reason) { throw ModelError(file, who, reason); };

  // The geometry in the world at q = 0 (the module's own joints and any others at zero).
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const auto frameOf = [&](int k) -> const SE3& { return data.oMi[model.jointIndex(spec.spanning_tree[k])]; };
  const auto axisOf = [&](int k) -> Vector3 {
    return frameOf(k).R * model.axis[model.jointIndex(spec.spanning_tree[k])];
  };
  crank_axis_ = axisOf(i_crank_);
  crank_point_ = frameOf(i_crank_).p;
  slider_axis_ = axisOf(i_slider_);
  ball0_ = frameOf(i_slider_).p;
  pin0_ = frameOf(i_b1_).p;
  a1_ = axisOf(i_b1_);
  a2_ = axisOf(i_b2_);
  const Vector3 rod = ball0_ - pin0_;
  rod_length_ = rod.norm();
  const double scale = std::max({rod_length_, (pin0_ - crank_point_).norm(), 1e-3});
  const double tol = kGeometryTolerance * scale;
  if ((frameOf(i_b2_).p - pin0_).norm() > tol || (hasSpin() && (frameOf(i_spin_).p - pin0_).norm() > tol)) {
    fail("the rod's pin joints must share one origin (the ball or universal centre at the crank pin)");
  }
  const Vector3 arm = (pin0_ - crank_point_) - crank_axis_ * crank_axis_.dot(pin0_ - crank_point_);
  if (arm.norm() <= tol) fail("the crank pin lies on the crank axis (zero crank radius)");
  if (rod_length_ <= tol) fail("the cut point (origin of the slider link) coincides with the crank pin");
  if (a1_.cross(a2_).norm() <= kGeometryTolerance) fail("the first two pin joint axes are parallel");
  if (hasSpin() && axisOf(i_spin_).cross(rod / rod_length_).norm() > kGeometryTolerance) {
    fail("the third ball axis '" + spec.spanning_tree[i_spin_] +
         "' must lie along the rod (crank pin to the origin of the slider link at q = 0)");
  }
  const double we = rod.dot(slider_axis_);  // = −(w·e) with w = P₀ − B₀
  if (std::abs(we) <= std::sqrt(kFoldTolerance) * rod_length_) {
    fail("at q = 0 the rod is normal to the slider line (the fold): the reference branch is undefined");
  }
  // Roots q = w·e ± √Δ with w·e = −we at q = 0: the reference root 0 needs σ = sign(we).
  branch_ = we > 0.0 ? 1.0 : -1.0;
  double b1 = 0.0;
  double b2 = 0.0;
  double c1 = 0.0;
  double c2 = 0.0;
  if (!detail::pointAlong(a1_, a2_, rod, rod, 1.0, b1, b2) || !detail::pointAlong(a1_, a2_, rod, rod, -1.0, c1, c2)) {
    fail("the pin joints cannot point the rod at its own reference direction");
  }
  pin_branch_ = std::abs(b1) + std::abs(b2) <= std::abs(c1) + std::abs(c2) ? 1.0 : -1.0;

  if (hasSpin()) {
    notes_.push_back(who + ": the rod's spin about its own axis ('" + spec.spanning_tree[i_spin_] +
                     "') is an idle DOF; it is held at its reference value q = 0 (zero rows of G and g)");
  }
  for (int k = 0; k < kTurnSamples && full_turn_; ++k) {
    Vector3 pin;
    double d = 0.0;
    double delta = 0.0;
    full_turn_ = sliderAt(2.0 * std::numbers::pi * k / kTurnSamples, pin, d, delta);
  }
  if (!full_turn_) {
    notes_.push_back(who + ": the rod (" + str(rod_length_) +
                     " m) does not reach the slider line at every crank angle: the crank cannot make a full turn");
  }
}

bool SliderCrankModule::sliderAt(double phi, Vector3& pin, double& d, double& delta) const {
  pin = crank_point_ + detail::rotation(crank_axis_, phi) * (pin0_ - crank_point_);
  const Vector3 w = pin - ball0_;
  const double we = w.dot(slider_axis_);
  delta = we * we - w.squaredNorm() + rod_length_ * rod_length_;
  if (!(delta > kFoldTolerance * rod_length_ * rod_length_)) return false;
  d = we + branch_ * std::sqrt(delta);
  return true;
}

std::vector<double> SliderCrankModule::sliderPositions(double y) const {
  if (!std::isfinite(y)) return {};
  const Vector3 w = crank_point_ + detail::rotation(crank_axis_, y) * (pin0_ - crank_point_) - ball0_;
  const double we = w.dot(slider_axis_);
  const double delta = we * we - w.squaredNorm() + rod_length_ * rod_length_;
  if (!(delta >= 0.0)) return {};
  const double root = std::sqrt(delta);
  return {we + branch_ * root, we - branch_ * root};
}

ModuleState SliderCrankModule::createState() const {
  ModuleState s = Submechanism::createState();
  closeAt(0.0, 0.0, s);
  return s;
}

void SliderCrankModule::throwOutside(const std::string& what) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), what);
}

void SliderCrankModule::closeAt(double phi, double phi_dot, ModuleState& s) const {
  if (!std::isfinite(phi) || !std::isfinite(phi_dot)) {
    throwOutside("crank angle y = " + str(phi) + " rad (velocity " + str(phi_dot) + ") is not finite");
  }
  Vector3 pin;
  double d = 0.0;
  double delta = 0.0;
  if (!sliderAt(phi, pin, d, delta)) {
    if (delta < 0.0) {
      throwOutside("crank angle y = " + str(phi) + " rad is outside the workspace: the rod (" + str(rod_length_) +
                   " m) is too short to reach the slider line from the crank pin");
    }
    throwOutside("crank angle y = " + str(phi) +
                 " rad is at the fold: the rod is normal to the slider line and the slider velocity is undefined");
  }
  const Matrix3 Rc = detail::rotation(crank_axis_, phi);
  // Per unit φ̇ (one DOF: q̇ = q′ φ̇, q̈ = q′ φ̈ + q″ φ̇²).
  const Vector3 p_dot = crank_axis_.cross(pin - crank_point_);
  const Vector3 p_ddot = crank_axis_.cross(p_dot);
  const Vector3 ball = ball0_ + d * slider_axis_;
  const Vector3 rho = ball - pin;  // the rod, pin → ball
  // |ρ|² = L²: ρ·ρ′ = 0 and ρ·ρ″ + |ρ′|² = 0 with ρ′ = d′ e − ṗ.
  const double den = rho.dot(slider_axis_);
  const double d1 = rho.dot(p_dot) / den;
  const Vector3 rho1 = d1 * slider_axis_ - p_dot;
  const double d2 = (rho.dot(p_ddot) - rho1.squaredNorm()) / den;
  const Vector3 rho2 = d2 * slider_axis_ - p_ddot;

  // Pin angles: Rot(a₁, b₁) Rot(a₂, b₂) ρ₀ = R_cᵀ ρ.
  double b1 = 0.0;
  double b2 = 0.0;
  if (!detail::pointAlong(a1_, a2_, ball0_ - pin0_, Rc.transpose() * rho, pin_branch_, b1, b2)) {
    throwOutside("crank angle y = " + str(phi) + " rad: the rod's pin joints cannot point the rod at the slider");
  }
  const Matrix3 R1 = detail::rotation(a1_, b1);
  const Vector3 w1 = Rc * a1_;
  const Vector3 w2 = Rc * (R1 * a2_);
  // ω_rod × ρ = ρ′ with ω_rod = a_c + w₁ b₁′ + w₂ b₂′ (the spin is idle: its rate is zero).
  Matrix32 J;
  J.col(0) = w1.cross(rho);
  J.col(1) = w2.cross(rho);
  const Eigen::Matrix2d JtJ = J.transpose() * J;
  const Eigen::Matrix2d JtJ_inv = JtJ.inverse();
  const Eigen::Vector2d b_1 = JtJ_inv * (J.transpose() * (rho1 - crank_axis_.cross(rho)));
  const Vector3 omega = crank_axis_ + w1 * b_1[0] + w2 * b_1[1];
  // ρ″ = α × ρ + ω × ρ′, α = w₁ b₁″ + w₂ b₂″ + (a_c × w₁) b₁′ + ((a_c + w₁ b₁′) × w₂) b₂′.
  const Vector3 alpha_bias = crank_axis_.cross(w1) * b_1[0] + (crank_axis_ + w1 * b_1[0]).cross(w2) * b_1[1];
  const Eigen::Vector2d b_2 = JtJ_inv * (J.transpose() * (rho2 - alpha_bias.cross(rho) - omega.cross(rho1)));

  const double pd2 = phi_dot * phi_dot;
  s.y[0] = phi;
  s.q[i_crank_] = phi;
  s.q[i_b1_] = b1;
  s.q[i_b2_] = b2;
  s.q[i_slider_] = d;
  s.G(i_crank_, 0) = 1.0;
  s.G(i_b1_, 0) = b_1[0];
  s.G(i_b2_, 0) = b_1[1];
  s.G(i_slider_, 0) = d1;
  s.g[i_crank_] = 0.0;
  s.g[i_b1_] = b_2[0] * pd2;
  s.g[i_b2_] = b_2[1] * pd2;
  s.g[i_slider_] = d2 * pd2;
  if (hasSpin()) {
    s.q[i_spin_] = 0.0;
    s.G(i_spin_, 0) = 0.0;
    s.g[i_spin_] = 0.0;
  }
  updateActuatorJacobian(s);
}

void SliderCrankModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const { closeAt(y[0], yd[0], s); }

void SliderCrankModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const { closeAt(u[0], 0.0, s); }

std::vector<VectorX> SliderCrankModule::assemblyModes(ConstVectorRef u) const {
  Vector3 pin;
  double d = 0.0;
  double delta = 0.0;
  if (!std::isfinite(u[0]) || !sliderAt(u[0], pin, d, delta)) return {};
  return {VectorX::Constant(1, u[0])};
}

SubmechanismPtr createSliderCrankModule(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<SliderCrankModule>(spec, source_file);
}

}  // namespace spindle
