// The analytical 2-SU[RRPR]+1U (RH5v2 wrists, HyRoDyn "2SURRPR+1U", book "2SPU+2RSU+1U"):
// a NUMERICAL twin of the module URDFs with cut joints written out here, agreement with it,
// finite differences, the forward map, workspace errors and the book's wrist numbers (§4.2,
// parameters of the book's table on a fixture URDF built below).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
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
ModuleSpec twinSpec(const ModuleSpec& wrist, const std::string& urdf = "") {
  const std::string w = wrist.active[0].substr(0, 7);  // "ALWrist" / "ARWrist"
  const Model model = loadUrdf(urdf.empty() ? wrist.file_path : urdf);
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

// The hybrid loader builds the wrists on rh5v2_hybrid.urdf: the right wrist's module URDF is a
// different (mirrored) layout of the same mechanism than the tree's (BL4 at x = +27 mm there, −27 mm
// in the tree). On the tree, too, the closed form is the NUMERICAL twin.
TEST_P(Wrist, OnTheSpanningTreeAgreesWithNumerical) {
  const std::string tree = test::modelPath("arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf");
  ModuleSpec spec = wristSpec(GetParam());
  ModuleSpec twin_spec = twinSpec(spec, tree);
  spec.file_path = tree;
  twin_spec.file_path.clear();
  const auto w = makeWrist(spec);
  const NumericalModule twin(twin_spec, "test.yml", tree);
  EXPECT_TRUE(twin.notes().empty());
  ModuleState sa = w->createState(), sn = twin.createState();
  const Sampler sample(spec, 0.6);
  std::mt19937 rng(29);
  double e = 0.0;
  for (int it = 0; it < 30; ++it) {
    const Vector2 y = sample(rng), yd = test::randomVector(2, rng);
    w->closure(y, yd, sa);
    twin.closure(y, yd, sn);
    e = std::max({e, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g) / std::max(1.0, maxAbs(sa.g))});
  }
  EXPECT_LT(e, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Rh5v2Wrists, Wrist, ::testing::Values("AL", "AR"));

// ---------------------------------------------------------------------------------------------
// The book's wrist (§4.2 parameter table, mm; base frame at the central U, R = Rz(γ) Rx(α)):
// b_i actuator pivots, c_i crank centres, e_i⁰ platform points, n_i crank axes (outwards),
// r̄ = r = 49 (m_i and k_i circles), h = 12 (k_i's circle is offset along n_i), l = 45 (coupler).
// The RH5v2 URDF has slightly different numbers (crank centres at ±15.5 mm, h = 10.72 mm, l =
// 45.018 mm, zero-pose rod length 133.46 mm), so the book's numbers are checked here only.

std::string triple(const Vector3& v) {
  std::ostringstream o;
  o.precision(17);
  o << v.x() << " " << v.y() << " " << v.z();
  return o.str();
}

// The book's circle–sphere intersection C(c, n, r) ∩ S(s, t) (eqs. 4.7–4.10), sign ±1.
Vector3 circleSphere(const Vector3& c, const Vector3& n, double r, const Vector3& s, double t, double sign) {
  const Vector3 eta = (c - s).dot(n) * n;
  const Vector3 delta = s + eta - c;
  const Vector3 dp = delta / 2.0 + delta * (r * r - t * t + eta.dot(eta)) / (2.0 * delta.dot(delta));
  const Vector3 p = dp.normalized().cross(n) * std::sqrt(r * r - dp.dot(dp));
  return c + dp + sign * p;
}

struct BookSide {
  Vector3 b, c, e0, n;
};

std::array<BookSide, 2> bookSides() {
  const double mm = 1e-3;
  return {
      BookSide{Vector3(15, -178, -34) * mm, Vector3(15, -32, 11) * mm, Vector3(27, 0, -30) * mm, Vector3::UnitX()},
      BookSide{Vector3(-15, -178, -34) * mm, Vector3(-15, -32, 11) * mm, Vector3(-27, 0, -30) * mm, -Vector3::UnitX()}};
}

constexpr double kBookR = 49e-3, kBookH = 12e-3, kBookL = 45e-3;

// The zero-pose coupler end k_i for the k-branch sign (book: RH5 mode k₁⁺, k₂⁻).
Vector3 bookK(const BookSide& sd, double sign) {
  return circleSphere(sd.c + kBookH * sd.n, sd.n, kBookR, sd.e0, kBookL, sign);
}

// A module URDF of the book's wrist assembled at the zero pose in the k-branches `signs`; all joint
// frames are parallel to the base frame (the axes carry the geometry). `pivot_tilt` [rad] turns the
// actuator pivots' axes away from the cranks' (no planar lambda loop: a misfit of the closed form).
std::string bookWristUrdf(const std::array<double, 2>& signs, double pivot_tilt = 0.0) {
  const std::string inertial =
      R"(<inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
  const std::string lim = R"(<limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>)";
  std::ostringstream x;
  x.precision(17);
  x << "<robot name=\"book_wrist\">\n";
  std::vector<std::string> links = {"Base", "TiltLink", "Platform"};
  for (const char* S : {"1", "2"}) {
    for (const char* l : {"E1_", "E2_", "R1_", "R2_", "Crank", "Pivot", "Rod"}) links.push_back(l + std::string(S));
  }
  for (const std::string& l : links) x << "<link name=\"" << l << "\">" << inertial << "</link>\n";
  const auto joint = [&](const std::string& name, const char* type, const std::string& parent, const std::string& child,
                         const Vector3& xyz, const Vector3& axis) {
    x << "<joint name=\"" << name << "\" type=\"" << type << "\"><origin xyz=\"" << triple(xyz)
      << "\" rpy=\"0 0 0\"/><parent link=\"" << parent << "\"/><child link=\"" << child << "\"/><axis xyz=\""
      << triple(axis) << "\"/>" << lim << "</joint>\n";
  };
  const Vector3 zero = Vector3::Zero();
  joint("Tilt", "revolute", "Base", "TiltLink", zero, Vector3::UnitZ());
  joint("Incl", "revolute", "TiltLink", "Platform", zero, Vector3::UnitX());
  const auto sides = bookSides();
  for (int i = 0; i < 2; ++i) {
    const BookSide& sd = sides[i];
    const std::string S = std::to_string(i + 1);
    const Vector3 k = bookK(sd, signs[i]);
    const Vector3 m = sd.c + (k - (sd.c + kBookH * sd.n));  // r̄ = r
    const Vector3 rod = (k - sd.e0).normalized(), u2 = rod.cross(Vector3::UnitX()).normalized();
    joint("Crank" + S, "revolute", "Base", "Crank" + S, sd.c, sd.n);
    joint("Pivot" + S, "revolute", "Base", "Pivot" + S, sd.b,
          Eigen::AngleAxisd(pivot_tilt, Vector3::UnitZ()).toRotationMatrix() * sd.n);
    joint("Act" + S, "prismatic", "Pivot" + S, "Rod" + S, m - sd.b, (m - sd.b).normalized());
    joint("E1_" + S, "revolute", "Platform", "E1_" + S, sd.e0, Vector3::UnitX());
    joint("E2_" + S, "revolute", "E1_" + S, "E2_" + S, zero, u2);
    joint("R1_" + S, "revolute", "E2_" + S, "R1_" + S, k - sd.e0, Vector3::UnitX());
    joint("R2_" + S, "revolute", "R1_" + S, "R2_" + S, zero, u2);
  }
  x << "</robot>\n";
  return x.str();
}

ModuleSpec bookSpec(const std::string& file) {
  ModuleSpec spec;
  spec.name = "book_wrist";
  spec.type = "2SPU+2RSU+1U";
  spec.file_path = file;
  spec.spanning_tree = {"Tilt", "Incl", "E1_1",   "E2_1", "R1_1",   "R2_1", "E1_2",   "E2_2",
                        "R1_2", "R2_2", "Pivot1", "Act1", "Pivot2", "Act2", "Crank1", "Crank2"};
  spec.independent = {"Incl", "Tilt"};  // x = (α, γ): the distal joint first
  spec.active = {"Act1", "Act2"};
  return spec;
}

TEST(BookWrist, ZeroPoseRodLengthsOfTheFourBranches) {
  // Test vector 15: (k₁, k₂) = (+,+) → (133.4735782, 200.2716165), (+,−) → both 133.4735782 (RH5
  // mode), (−,+) → both 200.2716165, (−,−) → (200.2716165, 133.4735782) mm. The zero-pose lengths are
  // the fixture's (from the book's eqs. 4.7–4.10); the module must assemble each of them.
  const double plus = 133.4735782e-3, minus = 200.2716165e-3;
  for (const double s1 : {1.0, -1.0}) {
    for (const double s2 : {1.0, -1.0}) {
      const std::string file = test::writeTempFile("book_wrist.urdf", bookWristUrdf({s1, s2}));
      const auto w = makeWrist(bookSpec(file));
      const Vector2 d = w->rodLengths(Vector2::Zero());
      EXPECT_NEAR(d[0], s1 > 0 ? plus : minus, 1e-10) << s1 << " " << s2;
      EXPECT_NEAR(d[1], s2 > 0 ? minus : plus, 1e-10) << s1 << " " << s2;
      EXPECT_LT(maxAbs(w->createState().q), 1e-12);
    }
  }
}

TEST(BookWrist, InverseKinematicsAndJacobianOfTheRh5Mode) {
  const std::string file = test::writeTempFile("book_wrist.urdf", bookWristUrdf({1.0, -1.0}));
  const auto w = makeWrist(bookSpec(file));
  // §2.5.8 (book parameters, RH5 mode), (α, γ) [rad] → (q₁, q₂) [mm], printed to 4 decimals.
  const struct {
    double a, g, q1, q2;
  } ik[] = {{0.3, 0.0, 142.8770, 142.8770}, {-0.3, 0.0, 124.3440, 124.3440}, {0.0, 0.3, 141.7294, 125.1636},
            {0.5, 0.4, 158.5981, 137.2429}, {1.0, 0.0, 162.4348, 162.4348},  {-0.5, -0.5, 109.6936, 134.7018}};
  for (const auto& v : ik) {
    const Vector2 d = w->rodLengths(Vector2(v.a, v.g)) * 1e3;
    EXPECT_NEAR(d[0], v.q1, 6e-5) << v.a << " " << v.g;
    EXPECT_NEAR(d[1], v.q2, 6e-5) << v.a << " " << v.g;
  }
  // Test vector 16: J(0, 0) = A⁻¹ = [[0.0159633, 0.0159633], [0.0177370, −0.0177370]] rad/mm (rows α, γ).
  const Matrix2 J = w->actuatorJacobian(Vector2::Zero()).inverse() * 1e-3;
  Matrix2 book;
  book << 0.0159633, 0.0159633, 0.0177370, -0.0177370;
  EXPECT_LT(maxAbs(J - book), 6e-8) << J;
  // Test vector 17: for q ∈ [130, 145]² mm the forward map returns to q (RH5 mode).
  ModuleState s = w->createState();
  const double q0 = w->rodLengths(Vector2::Zero())[0] * 1e3;  // u = 0 (133.4735782 mm rounded)
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      const Vector2 q(130.0 + 3.75 * i, 130.0 + 3.75 * j);
      w->independentFromActuated((q - Vector2(q0, q0)) * 1e-3, s);
      EXPECT_LT(maxAbs(w->rodLengths(s.y) * 1e3 - q), 1e-9);
    }
  }
  // Test vector 18: the zero-pose q has the real solutions (0, 0) and (−1.7723, 0) in this branch;
  // from a start near the second, Newton finds it.
  w->closure(Vector2(-1.7, 0.05), Vector2::Zero(), s);
  w->independentFromActuated(Vector2::Zero(), s);
  EXPECT_NEAR(s.y[0], -1.7723, 5e-5);
  EXPECT_NEAR(s.y[1], 0.0, 1e-9);
  // And these two are all the assembly modes there (§2.5.8: the other branch choices have none).
  const std::vector<VectorX> modes = w->assemblyModes(Vector2::Zero());
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_LT(maxAbs(modes[0]), 1e-12);
  EXPECT_NEAR(modes[1][0], -1.7723, 5e-5);
  EXPECT_NEAR(modes[1][1], 0.0, 1e-9);
}

TEST(BookWrist, AgreesWithItsNumericalSpec) {
  const std::string file = test::writeTempFile("book_wrist.urdf", bookWristUrdf({1.0, -1.0}));
  const ModuleSpec spec = bookSpec(file);
  const auto w = makeWrist(spec);
  const NumericalModule twin(surrpr2u1NumericalSpec(spec, "test.yml"), "test.yml");
  ModuleState sa = w->createState(), sn = twin.createState();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ua(-0.6, 1.2), ug(-0.6, 0.6);
  double e = 0.0;
  for (int it = 0; it < 50; ++it) {
    const Vector2 y(ua(rng), ug(rng)), yd = test::randomVector(2, rng);
    w->closure(y, yd, sa);
    twin.closure(y, yd, sn);
    e = std::max({e, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g) / std::max(1.0, maxAbs(sa.g))});
  }
  EXPECT_LT(e, 1e-10);
}

TEST(BookWrist, NonPlanarLambdaFallsBackToNumerical) {
  const std::string file = test::writeTempFile("book_wrist_tilted.urdf", bookWristUrdf({1.0, -1.0}, 0.01));
  const SubmechanismPtr m = createSubmechanism(bookSpec(file), "test.yml");
  EXPECT_EQ(m->typeName(), "NUMERICAL");
  ASSERT_FALSE(m->notes().empty());
  EXPECT_NE(m->notes().front().find("not parallel"), std::string::npos) << m->notes().front();
  EXPECT_EQ(m->m(), 2);
  ModuleState s = m->createState();
  m->closure(Vector2(0.2, -0.1), Vector2(0.3, 0.1), s);
  EXPECT_TRUE(s.q.allFinite());
}

}  // namespace
