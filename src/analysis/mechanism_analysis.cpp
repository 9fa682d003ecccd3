#include "spindle/analysis/mechanism_analysis.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "spindle/error.hpp"

namespace spindle {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBisectionTolerance = 1e-12;

// A limit of 0 means "not given" in URDF (DFKI's files write 0 for passive joints).
double givenOrInfinite(double v) {
  if (v > 0.0 && std::isfinite(v)) return v;
  return kInf;
}

// Bisection on [a, b] for the boundary between inside(a) and !inside(b).
template <typename Inside>
double boundary(double a, double b, const Inside& inside) {
  while (std::abs(b - a) > kBisectionTolerance) {
    const double mid = 0.5 * (a + b);
    (inside(mid) ? a : b) = mid;
  }
  return 0.5 * (a + b);
}

}  // namespace

ActuatorLimits actuatorLimits(const HybridModel& model, int module_index) {
  if (module_index < 0 || module_index >= model.moduleCount()) {
    throw ModelError(model.submechanism_file, "module #" + std::to_string(module_index + 1),
                     "no such module (the model has " + std::to_string(model.moduleCount()) + ")");
  }
  const Submechanism& module = *model.modules[module_index];
  const int p = module.p();
  ActuatorLimits out{VectorX(p), VectorX(p), VectorX(p), VectorX(p)};
  for (int i = 0; i < p; ++i) {
    const JointLimits& l = model.tree.limits[model.tree.jointIndex(module.spec().active[i])];
    out.lower[i] = l.lower;
    out.upper[i] = l.upper;
    out.speed[i] = givenOrInfinite(l.velocity);
    out.force[i] = givenOrInfinite(l.effort);
  }
  return out;
}

MechanismAnalysis::MechanismAnalysis(SubmechanismPtr module) : module_(std::move(module)) {
  if (!module_) throw ModelError("", "", "MechanismAnalysis: no module");
  if (module_->nqy() != module_->m()) {
    throw ModelError(module_->spec().file_path, "module '" + module_->spec().label() + "'",
                     "the geometric analysis needs as many independent positions as velocities (not a free flyer)");
  }
  state_ = module_->createState();
  y_ = state_.y;
}

VectorX MechanismAnalysis::unitDirection(ConstVectorRef direction) const {
  const std::string who = "module '" + module_->spec().label() + "'";
  if (direction.size() != module_->m()) {
    throw ModelError(module_->spec().file_path, who,
                     "direction has " + std::to_string(direction.size()) +
                         " entries, the module has m = " + std::to_string(module_->m()));
  }
  const double n = direction.norm();
  if (!(n > 0.0) || !std::isfinite(n)) {
    throw ModelError(module_->spec().file_path, who, "direction is zero or not finite");
  }
  return direction / n;
}

bool MechanismAnalysis::tryClose(ConstVectorRef y) const {
  try {
    module_->closure(y, state_.yd, state_);
  } catch (const NumericalError&) {
    return false;
  }
  return state_.G.allFinite();
}

VectorX MechanismAnalysis::actuatorsOfState() const {
  VectorX u(module_->p());
  for (int i = 0; i < module_->p(); ++i) u[i] = state_.q[module_->activeIndex()[i]];
  return u;
}

VectorX MechanismAnalysis::actuated(ConstVectorRef y) const {
  module_->closure(y, state_.yd, state_);
  return actuatorsOfState();
}

Transmission MechanismAnalysis::transmission(ConstVectorRef y) const {
  module_->closure(y, state_.yd, state_);
  Transmission t;
  t.A = state_.Gu;
  const Eigen::JacobiSVD<MatrixX> svd(t.A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const VectorX& sv = svd.singularValues();
  t.inverse_condition = sv.size() > 0 && sv[0] > 0.0 ? sv[sv.size() - 1] / sv[0] : 0.0;
  const bool square = t.A.rows() == t.A.cols();
  if (square) t.determinant = t.A.determinant();
  if (t.inverse_condition > 1e-14) {
    t.J = square ? MatrixX(t.A.inverse()) : MatrixX(svd.solve(MatrixX::Identity(t.A.rows(), t.A.rows())));
  }
  return t;
}

double MechanismAnalysis::maxSpeed(ConstVectorRef y, ConstVectorRef direction, const ActuatorLimits& limits) const {
  const VectorX e = unitDirection(direction);
  module_->closure(y, state_.yd, state_);
  const VectorX ud = state_.Gu * e;
  double s = kInf;
  for (int i = 0; i < ud.size(); ++i) {
    if (ud[i] != 0.0) s = std::min(s, limits.speed[i] / std::abs(ud[i]));
  }
  return s;
}

double MechanismAnalysis::maxEffort(ConstVectorRef y, ConstVectorRef direction, const ActuatorLimits& limits) const {
  const VectorX e = unitDirection(direction);
  const std::string who = "module '" + module_->spec().label() + "'";
  if (module_->p() != module_->m()) {
    throw ModelError(module_->spec().file_path, who,
                     "maxEffort needs p = m (redundant actuation splits τ_y by choice)");
  }
  const Transmission t = transmission(y);
  if (t.J.size() == 0) throw NumericalError(module_->spec().file_path, who, "actuation singularity: A is singular");
  const VectorX f = t.J.transpose() * e;  // τ_u per unit τ_y along e
  double s = kInf;
  for (int i = 0; i < f.size(); ++i) {
    if (f[i] != 0.0) s = std::min(s, limits.force[i] / std::abs(f[i]));
  }
  return s;
}

double MechanismAnalysis::determinantAt(ConstVectorRef y0, const VectorX& e, double t) const {
  y_ = y0 + t * e;
  if (!tryClose(y_)) return std::numeric_limits<double>::quiet_NaN();
  return state_.Gu.determinant();
}

std::vector<double> MechanismAnalysis::singularitiesAlong(ConstVectorRef y0, ConstVectorRef direction, double t0,
                                                          double t1, int samples) const {
  const VectorX e = unitDirection(direction);
  if (module_->p() != module_->m()) {
    throw ModelError(module_->spec().file_path, "module '" + module_->spec().label() + "'",
                     "singularitiesAlong needs p = m (det A)");
  }
  std::vector<double> out;
  samples = std::max(samples, 2);
  double t_prev = t0;
  double d_prev = determinantAt(y0, e, t0);
  for (int k = 1; k <= samples; ++k) {
    const double t = t0 + (t1 - t0) * k / samples;
    const double d = determinantAt(y0, e, t);
    if (std::isfinite(d) && std::isfinite(d_prev) && (d == 0.0 || d * d_prev < 0.0)) {
      const double sign_prev = d_prev;
      out.push_back(boundary(t_prev, t, [&](double s) {
        const double ds = determinantAt(y0, e, s);
        return std::isfinite(ds) && ds * sign_prev > 0.0;
      }));
    }
    t_prev = t;
    d_prev = d;
  }
  return out;
}

double MechanismAnalysis::distanceToSingularity(ConstVectorRef y0, double reach, int directions) const {
  const int m = module_->m();
  std::vector<VectorX> dirs;
  if (m == 2) {
    const int k = std::max(directions, 4);
    for (int i = 0; i < k; ++i) {
      const double a = 2.0 * std::numbers::pi * i / k;
      dirs.emplace_back(Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  } else {
    for (int i = 0; i < m; ++i) {
      for (const double sign : {1.0, -1.0}) dirs.emplace_back(sign * VectorX::Unit(m, i));
      for (int j = i + 1; j < m; ++j) {
        for (const double a : {1.0, -1.0}) {
          for (const double b : {1.0, -1.0}) {
            dirs.emplace_back((a * VectorX::Unit(m, i) + b * VectorX::Unit(m, j)).normalized());
          }
        }
      }
    }
  }
  double best = kInf;
  const int samples = std::max(16, static_cast<int>(std::ceil(reach / 1e-3)));
  for (const VectorX& e : dirs) {
    const std::vector<double> roots = singularitiesAlong(y0, e, 0.0, reach, std::min(samples, 4000));
    if (!roots.empty()) best = std::min(best, roots.front());
  }
  return best;
}

bool MechanismAnalysis::feasibleAt(ConstVectorRef y0, const VectorX& e, double t, const ActuatorLimits& limits,
                                   double sign) const {
  y_ = y0 + t * e;
  if (!tryClose(y_)) return false;
  const VectorX u = actuatorsOfState();
  for (int i = 0; i < u.size(); ++i) {
    if (u[i] < limits.lower[i] || u[i] > limits.upper[i]) return false;
  }
  if (module_->p() == module_->m()) return state_.Gu.determinant() * sign > 0.0;
  return true;
}

Interval MechanismAnalysis::feasibleInterval(ConstVectorRef y0, ConstVectorRef direction, const ActuatorLimits& limits,
                                             double reach, int samples) const {
  const VectorX e = unitDirection(direction);
  const std::string who = "module '" + module_->spec().label() + "'";
  const double sign = module_->p() == module_->m() ? determinantAt(y0, e, 0.0) : 1.0;
  if (!std::isfinite(sign) || !feasibleAt(y0, e, 0.0, limits, sign)) {
    throw NumericalError(module_->spec().file_path, who,
                         "the start configuration is outside the workspace, the actuator strokes or at a singularity");
  }
  samples = std::max(samples, 2);
  const auto walk = [&](double to) {
    double inside = 0.0;
    for (int k = 1; k <= samples; ++k) {
      const double t = to * k / samples;
      if (!feasibleAt(y0, e, t, limits, sign)) {
        return boundary(inside, t, [&](double s) { return feasibleAt(y0, e, s, limits, sign); });
      }
      inside = t;
    }
    return to;
  };
  const Interval out{walk(-reach), walk(reach)};
  return out;
}

}  // namespace spindle
