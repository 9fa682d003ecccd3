#include "spindle/algorithms/configuration.hpp"

#include <cmath>

#include "spindle/error.hpp"

namespace spindle {

namespace {
Quaternion quatAt(ConstVectorRef q, int iq) { return Quaternion(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]); }
}  // namespace

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt, Eigen::Ref<VectorX> q_out) {
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i];
    const int iv = model.idx_v[i];
    if (model.joint_type[i] != JointType::Floating) {
      q_out[iq] = q[iq] + dt * v[iv];
      continue;
    }
    const SE3 T(quatAt(q, iq).normalized().toRotationMatrix(), q.segment<3>(iq));
    const Motion V(v.segment<3>(iv) * dt, v.segment<3>(iv + 3) * dt);
    const SE3 Tn = T * expSE3(V);
    Quaternion qn(Tn.R);
    qn.normalize();
    q_out.segment<3>(iq) = Tn.p;
    q_out[iq + 3] = qn.x();
    q_out[iq + 4] = qn.y();
    q_out[iq + 5] = qn.z();
    q_out[iq + 6] = qn.w();
  }
}

VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt) {
  VectorX out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1) {
  VectorX d(model.nv);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i];
    const int iv = model.idx_v[i];
    if (model.joint_type[i] != JointType::Floating) {
      d[iv] = q1[iq] - q0[iq];
      continue;
    }
    const SE3 T0(quatAt(q0, iq).normalized().toRotationMatrix(), q0.segment<3>(iq));
    const SE3 T1(quatAt(q1, iq).normalized().toRotationMatrix(), q1.segment<3>(iq));
    const Motion V = logSE3(T0.inverse() * T1);
    d.segment<3>(iv) = V.w;
    d.segment<3>(iv + 3) = V.v;
  }
  return d;
}

VectorX randomConfiguration(const Model& model, std::mt19937& rng) {
  VectorX q = model.neutral();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal;
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i];
    if (model.joint_type[i] == JointType::Floating) {
      for (int k = 0; k < 3; ++k) q[iq + k] = unit(rng);
      Quaternion r(normal(rng), normal(rng), normal(rng), normal(rng));
      r.normalize();
      q[iq + 3] = r.x();
      q[iq + 4] = r.y();
      q[iq + 5] = r.z();
      q[iq + 6] = r.w();
      continue;
    }
    const JointLimits& L = model.limits[i];
    const double lo = std::isfinite(L.lower) ? std::max(L.lower, -M_PI) : -M_PI;
    const double hi = std::isfinite(L.upper) ? std::min(L.upper, M_PI) : M_PI;
    std::uniform_real_distribution<double> d(lo, hi > lo ? hi : lo + 1e-12);
    q[iq] = (hi > lo) ? d(rng) : lo;
  }
  return q;
}

void checkConfiguration(const Model& model, ConstVectorRef q, double tol) {
  if (q.size() != model.nq) {
    throw Error(
        "", "q",
        "has " + std::to_string(q.size()) + " entries, model '" + model.name + "' needs " + std::to_string(model.nq));
  }
  for (int k = 0; k < model.nq; ++k) {
    if (!std::isfinite(q[k])) throw NumericalError("", "q[" + std::to_string(k) + "]", "is not finite");
  }
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] != JointType::Floating) continue;
    const double n = q.segment<4>(model.idx_q[i] + 3).norm();
    if (std::abs(n - 1.0) > tol) {
      throw Error("", "q (joint '" + model.joint_name[i] + "')",
                  "quaternion has norm " + std::to_string(n) + ", expected a unit quaternion");
    }
  }
}

void checkTangent(const Model& model, ConstVectorRef v, const char* what) {
  if (v.size() != model.nv) {
    throw Error(
        "", what,
        "has " + std::to_string(v.size()) + " entries, model '" + model.name + "' needs " + std::to_string(model.nv));
  }
  for (int k = 0; k < model.nv; ++k) {
    if (!std::isfinite(v[k])) {
      throw NumericalError("", std::string(what) + "[" + std::to_string(k) + "]", "is not finite");
    }
  }
}

}  // namespace spindle
