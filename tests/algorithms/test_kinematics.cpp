// Kinematics against finite differences of forward kinematics, on every tree model:
// frame Jacobians (body, space, world-aligned), J̇q̇, frame velocity and acceleration, CoM.
#include <gtest/gtest.h>

#include "fd.hpp"
#include "spindle/algorithms/center_of_mass.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

constexpr double kTol = 1e-9;

// Frames to check: every third link, and always the last one (a leaf: foot, flange, hand).
std::vector<int> framesToCheck(const Model& m) {
  std::vector<int> f;
  for (int k = 0; k < static_cast<int>(m.frames.size()); k += 3) f.push_back(k);
  f.push_back(static_cast<int>(m.frames.size()) - 1);
  return f;
}

SE3 placementAt(const Model& m, Data& d, const VectorX& q, int frame) {
  forwardKinematics(m, d, q);
  return framePlacement(m, d, frame);
}

// The twist that moves T0 to T in the given representation, as a vector (log map).
Vector6 twistBetween(const SE3& T0, const SE3& T, ReferenceFrame ref) {
  switch (ref) {
    case ReferenceFrame::Body: return logSE3(T0.inverse() * T).toVector();
    case ReferenceFrame::Space: return logSE3(T * T0.inverse()).toVector();
    case ReferenceFrame::WorldAligned: {
      Vector6 x;
      x << logSO3(T.R * T0.R.transpose()), T.p - T0.p;
      return x;
    }
  }
  return Vector6::Zero();
}

const ReferenceFrame kRefs[] = {ReferenceFrame::Body, ReferenceFrame::Space, ReferenceFrame::WorldAligned};

class TreeKinematics : public ::testing::TestWithParam<int> {
 protected:
  const NamedModel& nm() const { return treeModels()[GetParam()]; }
};

}  // namespace

TEST_P(TreeKinematics, JacobianMatchesDifferentiatedForwardKinematics) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(11);
  Matrix6X J(6, m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    for (int frame : framesToCheck(m)) {
      const SE3 T0 = placementAt(m, d, q, frame);
      for (ReferenceFrame ref : kRefs) {
        forwardKinematics(m, d, q);
        frameJacobian(m, d, frame, ref, J);
        for (int k = 0; k < m.nv; ++k) {
          const VectorX fd = centralDifference([&](double s) {
            VectorX dq = VectorX::Zero(m.nv);
            dq[k] = s;
            return VectorX(twistBetween(T0, placementAt(m, d, integrate(m, q, dq), frame), ref));
          });
          EXPECT_LT(relErr(J.col(k), fd), kTol)
              << nm().name << " frame " << m.frames[frame].name << " column " << k << " ref " << int(ref);
        }
      }
    }
  }
}

TEST_P(TreeKinematics, FrameVelocityIsJacobianTimesVelocity) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(12);
  Matrix6X J(6, m.nv);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng);
  forwardKinematics(m, d, q, v);
  for (int frame : framesToCheck(m))
    for (ReferenceFrame ref : kRefs) {
      frameJacobian(m, d, frame, ref, J);
      EXPECT_LT(relErr(frameVelocity(m, d, frame, ref).toVector(), J * v), 1e-12);
    }
}

TEST_P(TreeKinematics, JdotQdotMatchesDerivativeOfJqdotAlongTrajectory) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(13);
  Matrix6X J(6, m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    const VectorX v = randomVector(m.nv, rng);
    for (int frame : framesToCheck(m))
      for (ReferenceFrame ref : kRefs) {
        // Along q(t) = q ⊕ t v the velocity coordinates stay v, so q̈ = 0 and d/dt(J v) = J̇ v.
        const VectorX fd = centralDifference([&](double t) {
          const VectorX qt = integrate(m, q, v, t);
          forwardKinematics(m, d, qt);
          frameJacobian(m, d, frame, ref, J);
          return VectorX(J * v);
        });
        const Motion jdot = frameJacobianTimeVariationTimesVelocity(m, d, q, v, frame, ref);
        EXPECT_LT(relErr(jdot.toVector(), fd), kTol) << nm().name << " frame " << m.frames[frame].name;
      }
  }
}

TEST_P(TreeKinematics, FrameAccelerationIsJacobianTimesAccelerationPlusBias) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(14);
  Matrix6X J(6, m.nv);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng), a = randomVector(m.nv, rng);
  for (int frame : framesToCheck(m))
    for (ReferenceFrame ref : kRefs) {
      const Motion bias = frameJacobianTimeVariationTimesVelocity(m, d, q, v, frame, ref);
      forwardKinematics(m, d, q, v, a);
      frameJacobian(m, d, frame, ref, J);
      EXPECT_LT(relErr(frameAcceleration(m, d, frame, ref).toVector(), J * a + bias.toVector()), 1e-12);
    }
}

TEST_P(TreeKinematics, CenterOfMassJacobianAndVelocity) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(15);
  for (int trial = 0; trial < 3; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    const VectorX v = randomVector(m.nv, rng);
    const Vector3 c0 = centerOfMass(m, d, q);
    const Eigen::Matrix<double, 3, Eigen::Dynamic> Jc = jacobianCenterOfMass(m, d, q);
    EXPECT_LT((d.com - c0).norm(), 1e-14);
    for (int k = 0; k < m.nv; ++k) {
      const VectorX fd = centralDifference([&](double s) {
        VectorX dq = VectorX::Zero(m.nv);
        dq[k] = s;
        return VectorX(centerOfMass(m, d, integrate(m, q, dq)));
      });
      EXPECT_LT(relErr(Jc.col(k), fd), kTol) << nm().name << " column " << k;
    }
    centerOfMass(m, d, q, v);
    EXPECT_LT(relErr(d.vcom, Jc * v), 1e-12);
  }
}

TEST_P(TreeKinematics, IntegrateAndDifferenceAreInverse) {
  const Model& m = nm().model;
  std::mt19937 rng(16);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng);
  const VectorX q1 = integrate(m, q, v, 0.7);
  EXPECT_LT(relErr(difference(m, q, q1), 0.7 * v), 1e-12);
  checkConfiguration(m, q1, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, TreeKinematics, ::testing::Range(0, 5),
                         [](const auto& info) { return treeModels()[info.param].name; });
