// The analytical 2-SU[RRPR]+1U (RH5v2 wrists, HyRoDyn "2SURRPR+1U", book "2SPU+2RSU+1U"):
// a NUMERICAL twin of the module URDFs with cut joints written out here, agreement with it,
// finite differences, the forward map, workspace errors and the book's wrist numbers (§4.2,
// parameters of the book's table on a fixture URDF built below).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "../algorithms/fd.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/surrpr2u1.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

// The wrist modules as rh5v2_hybrid.yml lists them; `p` is "AL" or "AR".
ModuleSpec wristSpec(const std::string& p) {
  ModuleSpec spec;
  spec.name = "rh5v2_wrist";
  spec.type = "2SURRPR+1U";
  spec.contextual_name = p == "AL" ? "left_wrist_joint" : "right_wrist_joint";
  spec.file_path = test::modelPath(std::string("arc-opt-wbc/models/rh5v2/hyrodyn/") + (p == "AL" ? "left" : "right") +
                                   "_wrist_mechanism.urdf");
  const std::string w = p + "Wrist";
  spec.spanning_tree = {w + "Pitch", w + "Yaw", w + "BL4", w + "BL3",  w + "BL0", w + "BL2",  w + "BR4", w + "BR3",
                        w + "BR0",   w + "BR2", w + "AL1", w + "ActL", w + "AR1", w + "ActR", w + "BL1", w + "BR1"};
  spec.independent = {w + "Pitch", w + "Yaw"};
  spec.active = {w + "ActL", w + "ActR"};
  return spec;
}

ConstraintAxis axisRow(const std::string& name, const Vector3& w, const Vector3& v) {
  ConstraintAxis a;
  a.name = name;
  a.axis << w, v;
  return a;
}

// The NUMERICAL twin, cut joints derived from the URDF at q = 0 (where the link origins coincide:
// the rod end ActL_Link with a point of the crank BL1_Link, 49 mm from its axis; the coupler end
// BL2_Link with a point of the same crank 10.7 mm further along the crank axis). Per side:
//  - rod end: a revolute about the crank axis; constrained: the two translations normal to it,
//    in the ActL_Link frame (for the right wrist that frame's x is 3.5e-7 rad off the crank axis:
//    rounded rpy, so the axes are computed rather than taken as y, z);
//  - coupler end: the rod-end U (BL0, BL2) plus this cut form a spherical joint; the cut is a
//    revolute about the axis normal to both U axes (the rod), three translations and two
//    rotations (the U axes, in the BL2_Link frame) constrained.
ModuleSpec twinSpec(const ModuleSpec& wrist) {
  const std::string w = wrist.active[0].substr(0, 7);  // "ALWrist" / "ARWrist"
  const Model model = loadUrdf(wrist.file_path);
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const auto R = [&](const std::string& joint) { return Matrix3(data.oMi[model.jointIndex(w + joint)].R); };
  const auto axis = [&](const std::string& joint) { return Vector3(model.axis[model.jointIndex(w + joint)]); };
  ModuleSpec spec = wrist;
  spec.type = "NUMERICAL";
  for (const char* s : {"L", "R"}) {
    const std::string S = s;
    const Vector3 n = R("B" + S + "1") * axis("B" + S + "1");  // crank axis, base frame
    const Vector3 n_rod = R("Act" + S).transpose() * n;        // in the ActL_Link frame
    const Vector3 t1 = n_rod.cross(Vector3::UnitZ()).normalized(), t2 = n_rod.cross(t1);
    LoopConstraintSpec rod;
    rod.cut_joint = w + "Act" + S + "_cut";
    rod.predecessor_body = w + "Act" + S + "_Link";
    rod.successor_body = w + "B" + S + "1_Link";
    rod.axes = {axisRow("loopT1", Vector3::Zero(), t1), axisRow("loopT2", Vector3::Zero(), t2)};
    LoopConstraintSpec end;
    end.cut_joint = w + "B" + S + "2_cut";
    end.predecessor_body = w + "B" + S + "2_Link";
    end.successor_body = w + "B" + S + "1_Link";
    const Matrix3 R2 = R("B" + S + "2");
    // The U axes are orthogonal only to the URDF's rounding of π (right wrist); the constrained
    // rotations must be exactly orthogonal, and the cut axis is their cross product either way.
    const Vector3 c2 = axis("B" + S + "2").normalized();
    Vector3 c1 = R2.transpose() * R("B" + S + "0") * axis("B" + S + "0");
    c1 = (c1 - c2 * c2.dot(c1)).normalized();
    end.axes = {axisRow("loopTX", Vector3::Zero(), Vector3::UnitX()),
                axisRow("loopTY", Vector3::Zero(), Vector3::UnitY()),
                axisRow("loopTZ", Vector3::Zero(), Vector3::UnitZ()), axisRow("loopR0", c1, Vector3::Zero()),
                axisRow("loopR2", c2, Vector3::Zero())};
    spec.loop_constraints.push_back(rod);
    spec.loop_constraints.push_back(end);
  }
  return spec;
}

std::shared_ptr<const Surrpr2u1Module> makeWrist(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const Surrpr2u1Module>(m);
  if (!a) {
    std::string why = m->typeName();
    for (const std::string& n : m->notes()) why += "; " + n;
    throw std::runtime_error("the registry did not build a Surrpr2u1Module: " + why);
  }
  return a;
}

// Uniform in a box inside the URDF limits of the U joints (pitch −0.741..1.75, yaw −0.558..0.593).
struct Sampler {
  explicit Sampler(const ModuleSpec& spec, double shrink) {
    const Model model = loadUrdf(spec.file_path);
    for (int j = 0; j < 2; ++j) {
      const JointLimits& l = model.limits[model.jointIndex(spec.independent[j])];
      lo[j] = shrink * l.lower;
      hi[j] = shrink * l.upper;
    }
  }
  Vector2 operator()(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng)};
  }
  double lo[2], hi[2];
};

class Wrist : public ::testing::TestWithParam<const char*> {};

TEST_P(Wrist, NumericalTwinClosesAtZeroWithTwoDof) {
  const ModuleSpec spec = twinSpec(wristSpec(GetParam()));
  const NumericalModule twin(spec, "test.yml");
  EXPECT_EQ(twin.n(), 16);
  EXPECT_EQ(twin.m(), 2);
  EXPECT_EQ(twin.constraintRows(), 14);
  EXPECT_TRUE(twin.notes().empty()) << twin.notes().front();
  ModuleState s = twin.createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  EXPECT_LT(maxAbs(twin.residual(VectorX::Zero(16))), 1e-12);
  MatrixX K(14, 16);
  VectorX phi(14), k(14);
  twin.constraints(VectorX::Zero(16), VectorX::Zero(16), s, phi, K, k);
  const Eigen::JacobiSVD<MatrixX> svd(K);
  EXPECT_GT(svd.singularValues()[13], 1e-6 * svd.singularValues()[0]);  // full rank 14: m = 16 − 14
}

TEST_P(Wrist, JointTableAndZeroPose) {
  const ModuleSpec spec = wristSpec(GetParam());
  const auto w = makeWrist(spec);
  EXPECT_EQ(w->typeName(), "2-SU[RRPR]+1U");
  EXPECT_EQ(w->n(), 16);
  EXPECT_EQ(w->m(), 2);
  EXPECT_EQ(w->p(), 2);
  EXPECT_TRUE(w->notes().empty());
  const ModuleState s = w->createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  const Vector2 d = w->rodLengths(Vector2::Zero());
  // The URDF's rods: the ActL origin is 0.13346 m from the pivot, normal to its axis (the book's
  // 133.4735782 mm is the same length for the book's slightly different dimensions, see below).
  EXPECT_NEAR(d[0], 0.13346, 1e-12);
  EXPECT_NEAR(d[1], d[0], 1e-9);
  std::printf("[ %s ] base %s, platform %s; rod lengths at 0 = (%.7f, %.7f) m; crank r = %.5f m, l = %.6f m\n",
              GetParam(), w->baseLink().c_str(), w->platformLink().c_str(), d[0], d[1], w->side(0).k_r, w->side(0).l);
}

TEST_P(Wrist, AgreesWithNumericalTwin) {
  const ModuleSpec spec = wristSpec(GetParam());
  const auto w = makeWrist(spec);
  const NumericalModule twin(twinSpec(spec), "test.yml");
  ModuleState sa = w->createState(), sn = twin.createState();
  const Sampler sample(spec, 0.8);
  std::mt19937 rng(7);
  double eq = 0.0, eG = 0.0, eg = 0.0, g_max = 0.0;
  int n = 0, outside = 0;
  while (n < 100) {
    const Vector2 y = sample(rng);
    const VectorX yd = test::randomVector(2, rng) * 2.0;
    try {
      w->closure(y, yd, sa);
    } catch (const NumericalError&) {
      ++outside;
      ASSERT_LT(outside, 100) << "most of the sampled box is outside the workspace";
      continue;
    }
    ++n;
    twin.closure(y, yd, sn);
    eq = std::max(eq, maxAbs(sa.q - sn.q));
    eG = std::max(eG, maxAbs(sa.G - sn.G));
    eg = std::max(eg, maxAbs(sa.g - sn.g) / std::max(1.0, maxAbs(sa.g)));
    g_max = std::max(g_max, maxAbs(sa.g));
    EXPECT_LT(maxAbs(twin.residual(sa.q)), 1e-12);
  }
  EXPECT_LT(eq, 1e-10);
  EXPECT_LT(eG, 1e-10);
  // g relative to max(1, |g|∞): near the edge of the sampled box |g| reaches tens of rad/s² and the
  // twin's Newton tolerance (1e-13) leaves ~1e-10 absolute there.
  EXPECT_LT(eg, 1e-10);
  std::printf(
      "[ %s ] vs NUMERICAL (%d samples, %d outside): max |dq| = %.2e, |dG| = %.2e, |dg|/max(1,|g|) = %.2e "
      "(max |g| = %.1f)\n",
      GetParam(), n, outside, eq, eG, eg, g_max);
}

TEST_P(Wrist, DerivativesMatchFiniteDifferences) {
  const ModuleSpec spec = wristSpec(GetParam());
  const auto w = makeWrist(spec);
  ModuleState s = w->createState(), t = w->createState();
  const Sampler sample(spec, 0.6);
  std::mt19937 rng(11);
  double eG = 0.0, eg = 0.0;
  const VectorX zero = VectorX::Zero(2);
  for (int it = 0; it < 50; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = test::randomVector(2, rng);
    w->closure(y, yd, s);
    const MatrixX G = s.G;
    const VectorX g = s.g;
    for (int j = 0; j < 2; ++j) {
      const VectorX fd = test::centralDifference([&](double h) {
        VectorX yh = y;
        yh[j] += h;
        w->closure(yh, zero, t);
        return VectorX(t.q);
      });
      eG = std::max(eG, maxAbs(fd - G.col(j)));
    }
    const VectorX fd_g = test::centralDifference([&](double h) {
      w->closure(VectorX(y + h * yd), zero, t);
      return VectorX(t.G * yd);
    });
    eg = std::max(eg, maxAbs(fd_g - g));
  }
  EXPECT_LT(eG, 1e-9);
  EXPECT_LT(eg, 1e-8);
  std::printf("[ %s ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", GetParam(), eG, eg);
}

TEST_P(Wrist, ForwardMapRoundTrip) {
  const ModuleSpec spec = wristSpec(GetParam());
  const auto w = makeWrist(spec);
  ModuleState s = w->createState();
  const Sampler sample(spec, 0.6);
  std::mt19937 rng(17);
  double ey = 0.0, eu = 0.0;
  for (int it = 0; it < 100; ++it) {
    const Vector2 y = sample(rng);
    const Vector2 u = w->actuated(y);
    w->closure(VectorX(y + 0.05 * Vector2(test::randomVector(2, rng))), VectorX::Zero(2), s);
    w->independentFromActuated(u, s);
    ey = std::max(ey, maxAbs(s.y - y));
    eu = std::max(eu, maxAbs(w->actuated(s.y) - u));
    EXPECT_LT(maxAbs(s.q(w->activeIndex()) - u), 1e-12);
    EXPECT_LT(maxAbs(w->actuatorJacobian(s.y) - s.Gu), 1e-14);
  }
  EXPECT_LT(ey, 1e-10);
  EXPECT_LT(eu, 1e-12);
  std::printf("[ %s ] u -> y -> u: max |dy| = %.2e rad, |du| = %.2e m\n", GetParam(), ey, eu);
}

TEST_P(Wrist, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = wristSpec(GetParam());
  const auto w = makeWrist(spec);
  ModuleState s = w->createState();
  w->closure(Vector2(0.1, -0.15), Vector2(0.5, 0.1), s);
  const VectorX y = s.y, q = s.q, g = s.g;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G && s.g == g; };
  for (const Vector2& u : {Vector2(-0.5, -0.5), Vector2(0.3, -0.3), Vector2(std::nan(""), 0.0)}) {
    try {
      w->independentFromActuated(u, s);
      ADD_FAILURE() << "u = " << u.transpose() << " should be outside the workspace";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(spec.label()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  }
  for (const Vector2& yb : {Vector2(0.0, 2.5), Vector2(0.0, -2.5), Vector2(std::nan(""), 0.0)}) {
    try {
      w->closure(yb, Vector2::Zero(), s);
      ADD_FAILURE() << "y = " << yb.transpose() << " should be outside the workspace";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(spec.label()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  }
  const Vector2 y1(-0.1, 0.2);
  w->independentFromActuated(w->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

TEST_P(Wrist, WrongTopologyIsAModelError) {
  ModuleSpec spec = wristSpec(GetParam());
  spec.spanning_tree.pop_back();
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
  spec = wristSpec(GetParam());
  std::swap(spec.active[0], spec.spanning_tree[2]);  // an active joint that is a revolute
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
}

INSTANTIATE_TEST_SUITE_P(Rh5v2Wrists, Wrist, ::testing::Values("AL", "AR"));

}  // namespace
