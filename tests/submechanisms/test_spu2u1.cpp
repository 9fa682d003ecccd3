// The analytical 2-SPU+1U (RH5 torso and wrists, RH5v2 torso): agreement with a NUMERICAL module
// of the same URDF (spherical cut joints at the rod ends), finite differences, the forward map,
// workspace errors, the book's torso numbers (Table 4.4 geometry) and the numerical fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "../algorithms/fd.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/spu2u1.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

// The modules as the RH5 / RH5v2 submechanism files list them.
ModuleSpec spuSpec(const std::string& which) {
  ModuleSpec spec;
  spec.type = "2SPU+1U";
  if (which == "rh5v2_Body") {
    spec.name = "rh5_torso";
    spec.contextual_name = "torso_joint";
    spec.file_path = test::modelPath("arc-opt-wbc/models/rh5v2/hyrodyn/Body.urdf");
    spec.spanning_tree = {"BodyPitch", "BodyRoll", "BodyBL1", "BodyBL2", "BodyActL", "BodyBR1", "BodyBR2", "BodyActR"};
    spec.independent = {"BodyPitch", "BodyRoll"};
    spec.active = {"BodyActL", "BodyActR"};
    return spec;
  }
  spec.file_path = test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/" + which + ".urdf");
  if (which == "Body") {
    spec.name = "rh5_torso";
    spec.contextual_name = "torso_joint";
    spec.spanning_tree = {"BodyPitch", "BodyRoll", "Body_B11", "Body_B12",
                          "Body_Act1", "Body_B21", "Body_B22", "Body_Act2"};
    spec.independent = {"BodyPitch", "BodyRoll"};
    spec.active = {"Body_Act1", "Body_Act2"};
    return spec;
  }
  const std::string p = which;  // ALWrist / ARWrist
  spec.name = "rh5_wrist";
  spec.contextual_name = p == "ALWrist" ? "left_wrist_joint" : "right_wrist_joint";
  spec.spanning_tree = {p + "Yaw",   p + "Pitch", p + "_B11", p + "_B12",
                        p + "_Act1", p + "_B21",  p + "_B22", p + "_Act2"};
  spec.independent = {p + "Yaw", p + "Pitch"};
  spec.active = {p + "_Act1", p + "_Act2"};
  return spec;
}

std::shared_ptr<const Spu2u1Module> makeSpu(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const Spu2u1Module>(m);
  if (!a) {
    std::string why = m->typeName();
    for (const std::string& n : m->notes()) why += "; " + n;
    throw std::runtime_error("the registry did not build a Spu2u1Module: " + why);
  }
  return a;
}

// The NUMERICAL twin: a spherical cut joint at each rod end (Act_i link → platform link).
ModuleSpec sphericalCutTwin(const ModuleSpec& spu, const std::string& platform_link) {
  ModuleSpec spec = spu;
  spec.type = "NUMERICAL";
  const Model model = loadUrdf(spu.file_path);
  for (int i = 0; i < 2; ++i) {
    LoopConstraintSpec cut;
    cut.cut_joint = spu.active[i] + "_rod_end";
    cut.predecessor_body = model.body_name[model.jointIndex(spu.active[i])];
    cut.successor_body = platform_link;
    for (int k = 0; k < 3; ++k) {
      ConstraintAxis t;
      t.name = std::string("translation ") + "xyz"[k];
      t.axis[3 + k] = 1.0;
      cut.axes.push_back(t);
    }
    spec.loop_constraints.push_back(cut);
  }
  return spec;
}

struct LimitSampler {
  // `cap` [rad] bounds the box: the wrists' URDF limits (yaw ±π) go far beyond where the rods
  // reach, into other assembly modes.
  explicit LimitSampler(const ModuleSpec& spec, double shrink = 1.0, double cap = kPi) {
    const Model model = loadUrdf(spec.file_path);
    for (int j = 0; j < 2; ++j) {
      const JointLimits& l = model.limits[model.jointIndex(spec.independent[j])];
      lo[j] = std::max(shrink * l.lower, -cap);
      hi[j] = std::min(shrink * l.upper, cap);
    }
  }
  Vector2 operator()(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng)};
  }
  double lo[2], hi[2];
};

class Spu : public ::testing::TestWithParam<const char*> {};

TEST_P(Spu, JointTableAndRoles) {
  const ModuleSpec spec = spuSpec(GetParam());
  const auto spu = makeSpu(spec);
  EXPECT_EQ(spu->typeName(), "2-SPU+1U");
  EXPECT_EQ(spu->n(), 8);
  EXPECT_EQ(spu->m(), 2);
  EXPECT_EQ(spu->p(), 2);
  EXPECT_EQ(spu->loops(), 2);
  EXPECT_TRUE(spu->notes().empty());
  // The U: the first listed independent joint hangs from the base, the platform is the second's link.
  EXPECT_EQ(spu->proximalIndex(), 0);
  EXPECT_EQ(spu->distalIndex(), 1);
  const ModuleState s = spu->createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  std::printf("[ %s ] base %s, platform %s; f_1 = (%.5f %.5f %.5f), f_2 = (%.5f %.5f %.5f) m; d(0) = (%.5f, %.5f) m\n",
              GetParam(), spu->baseLink().c_str(), spu->platformLink().c_str(), spu->leg(0).f.x(), spu->leg(0).f.y(),
              spu->leg(0).f.z(), spu->leg(1).f.x(), spu->leg(1).f.y(), spu->leg(1).f.z(),
              spu->rodLengths(Vector2::Zero())[0], spu->rodLengths(Vector2::Zero())[1]);
}

TEST_P(Spu, AgreesWithNumericalSphericalCut) {
  const ModuleSpec spec = spuSpec(GetParam());
  const auto spu = makeSpu(spec);
  const NumericalModule numerical(sphericalCutTwin(spec, spu->platformLink()), "test.yml");
  EXPECT_EQ(numerical.constraintRows(), 6);
  EXPECT_TRUE(numerical.notes().empty());
  ModuleState sa = spu->createState(), sn = numerical.createState();
  const LimitSampler sample(spec);
  std::mt19937 rng(7);
  double eq = 0.0, eG = 0.0, eg = 0.0;
  for (int it = 0; it < 200; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = test::randomVector(2, rng) * 2.0;
    spu->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    eq = std::max(eq, maxAbs(sa.q - sn.q));
    eG = std::max(eG, maxAbs(sa.G - sn.G));
    eg = std::max(eg, maxAbs(sa.g - sn.g));
    EXPECT_EQ(maxAbs(sa.Gu - sa.G(spu->activeIndex(), Eigen::all)), 0.0);
    EXPECT_LT(maxAbs(numerical.residual(sa.q)), 1e-12);
  }
  EXPECT_LT(eq, 1e-10);
  EXPECT_LT(eG, 1e-10);
  EXPECT_LT(eg, 1e-10);
  std::printf("[ %s ] vs NUMERICAL: max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", GetParam(), eq, eG, eg);
}

TEST_P(Spu, DerivativesMatchFiniteDifferences) {
  const ModuleSpec spec = spuSpec(GetParam());
  const auto spu = makeSpu(spec);
  ModuleState s = spu->createState();
  const LimitSampler sample(spec, 0.95);
  std::mt19937 rng(11);
  double eG = 0.0, eg = 0.0;
  const VectorX zero = VectorX::Zero(2);
  for (int it = 0; it < 50; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = test::randomVector(2, rng);
    spu->closure(y, yd, s);
    const MatrixX G = s.G;
    const VectorX g = s.g;
    ModuleState t = spu->createState();
    for (int j = 0; j < 2; ++j) {
      const VectorX fd = test::centralDifference([&](double h) {
        VectorX yh = y;
        yh[j] += h;
        spu->closure(yh, zero, t);
        return VectorX(t.q);
      });
      eG = std::max(eG, maxAbs(fd - G.col(j)));
    }
    const VectorX fd_g = test::centralDifference([&](double h) {
      spu->closure(VectorX(y + h * yd), zero, t);
      return VectorX(t.G * yd);
    });
    eg = std::max(eg, maxAbs(fd_g - g));
  }
  EXPECT_LT(eG, 1e-9);
  EXPECT_LT(eg, 1e-8);
  std::printf("[ %s ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", GetParam(), eG, eg);
}

TEST_P(Spu, ForwardMapRoundTrip) {
  const ModuleSpec spec = spuSpec(GetParam());
  const auto spu = makeSpu(spec);
  ModuleState s = spu->createState();
  const LimitSampler sample(spec, 1.0, 0.6);
  std::mt19937 rng(17);
  double ey = 0.0, eu = 0.0;
  for (int it = 0; it < 200; ++it) {
    const Vector2 y = sample(rng);
    const Vector2 u = spu->actuated(y);
    spu->closure(VectorX(y + 0.05 * Vector2(test::randomVector(2, rng))), VectorX::Zero(2), s);
    spu->independentFromActuated(u, s);
    ey = std::max(ey, maxAbs(s.y - y));
    eu = std::max(eu, maxAbs(spu->actuated(s.y) - u));
    EXPECT_LT(maxAbs(s.q(spu->activeIndex()) - u), 1e-12);
    EXPECT_LT(maxAbs(spu->actuatorJacobian(s.y) - s.Gu), 1e-14);
  }
  EXPECT_LT(ey, 1e-10);
  EXPECT_LT(eu, 1e-12);
  std::printf("[ %s ] u -> y -> u: max |dy| = %.2e rad, |du| = %.2e m\n", GetParam(), ey, eu);
}

TEST_P(Spu, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = spuSpec(GetParam());
  const auto spu = makeSpu(spec);
  ModuleState s = spu->createState();
  const Vector2 y0(0.1, -0.15);
  spu->closure(y0, Vector2(0.5, 0.1), s);
  const VectorX y = s.y, q = s.q, g = s.g;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G && s.g == g; };
  for (const Vector2& u : {Vector2(-0.5, -0.5), Vector2(0.8, -0.8), Vector2(std::nan(""), 0.0)}) {
    try {
      spu->independentFromActuated(u, s);
      ADD_FAILURE() << "u = " << u.transpose() << " should be outside the workspace";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(spec.label()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  }
  EXPECT_THROW(spu->closure(Vector2(std::nan(""), 0.0), Vector2::Zero(), s), NumericalError);
  EXPECT_TRUE(unchanged());
  const Vector2 y1(-0.1, 0.2);
  spu->independentFromActuated(spu->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

TEST_P(Spu, TheSpanningTreeGivesTheSameModule) {
  const std::string which = GetParam();
  ModuleSpec spec = spuSpec(which);
  ModuleSpec on_tree = spec;
  on_tree.file_path = test::modelPath(which == "rh5v2_Body" ? "arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf"
                                                            : "arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf");
  const auto a = makeSpu(spec), b = makeSpu(on_tree);
  ModuleState sa = a->createState(), sb = b->createState();
  std::mt19937 rng(23);
  const LimitSampler sample(spec);
  double e = 0.0;
  for (int it = 0; it < 20; ++it) {
    const Vector2 y = sample(rng), yd = test::randomVector(2, rng);
    a->closure(y, yd, sa);
    b->closure(y, yd, sb);
    e = std::max({e, maxAbs(sa.q - sb.q), maxAbs(sa.G - sb.G), maxAbs(sa.g - sb.g)});
  }
  EXPECT_LT(e, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Rh5TorsoWristsAndRh5v2Torso, Spu,
                         ::testing::Values("Body", "ALWrist", "ARWrist", "rh5v2_Body"));

// ---------------------------------------------------------------------------------------------
// The book's torso (Table 4.4, mm): base points s_i, platform points f_i, R = Rot(X, θ) Rot(Y, φ).

std::string triple(const Vector3& v) {
  std::ostringstream o;
  o.precision(17);
  o << v.x() << " " << v.y() << " " << v.z();
  return o.str();
}

Vector3 rpyOf(const Matrix3& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

// `s_offset` moves B_i2 off B_i1's origin (no spherical joint any more: a misfit of the closed form).
std::string table44Urdf(double s_offset = 0.0) {
  const double mm = 1e-3;
  const Vector3 s[2] = {Vector3(-80.49, 20, -210) * mm, Vector3(-80.49, -20, -210) * mm};
  const Vector3 f[2] = {Vector3(-91.22, 76.81, 23) * mm, Vector3(-91.22, -76.81, 23) * mm};
  const std::string inertial =
      R"(<inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
  const std::string lim = R"(<limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>)";
  std::ostringstream x;
  x.precision(17);
  x << "<robot name=\"table_4_4_torso\">\n";
  for (const char* l : {"Base", "Cross", "Torso", "B11", "B12", "Rod1", "B21", "B22", "Rod2"})
    x << "<link name=\"" << l << "\">" << inertial << "</link>\n";
  const auto joint = [&](const std::string& name, const char* type, const std::string& parent, const std::string& child,
                         const Vector3& xyz, const Vector3& rpy, const char* axis) {
    x << "<joint name=\"" << name << "\" type=\"" << type << "\"><origin xyz=\"" << triple(xyz) << "\" rpy=\""
      << triple(rpy) << "\"/><parent link=\"" << parent << "\"/><child link=\"" << child << "\"/><axis xyz=\"" << axis
      << "\"/>" << lim << "</joint>\n";
  };
  const Vector3 zero = Vector3::Zero();
  joint("Roll", "revolute", "Base", "Cross", zero, zero, "1 0 0");
  joint("Pitch", "revolute", "Cross", "Torso", zero, zero, "0 1 0");
  for (int i = 0; i < 2; ++i) {
    const std::string L = std::to_string(i + 1);
    const Vector3 z = (f[i] - s[i]).normalized(), xb = Vector3::UnitY().cross(z).normalized();
    Matrix3 R;
    R << xb, z.cross(xb), z;
    joint("B" + L + "1", "revolute", "Base", "B" + L + "1", s[i], rpyOf(R), "1 0 0");
    joint("B" + L + "2", "revolute", "B" + L + "1", "B" + L + "2", Vector3(s_offset, 0, 0), zero, "0 1 0");
    joint("Act" + L, "prismatic", "B" + L + "2", "Rod" + L, Vector3(-s_offset, 0, (f[i] - s[i]).norm()), zero, "0 0 1");
  }
  x << "</robot>\n";
  return x.str();
}

ModuleSpec table44Spec(const std::string& file) {
  ModuleSpec spec;
  spec.name = "table_4_4_torso";
  spec.type = "2SPU+1U";
  spec.file_path = file;
  spec.spanning_tree = {"Roll", "Pitch", "B11", "B12", "Act1", "B21", "B22", "Act2"};
  spec.independent = {"Roll", "Pitch"};
  spec.active = {"Act1", "Act2"};
  return spec;
}

std::string writeTemp(const std::string& name, const std::string& text) { return test::writeTempFile(name, text); }

TEST(Spu2u1Book, Table44TorsoActuatorLengths) {
  const auto spu = makeSpu(table44Spec(writeTemp("spindle_table44_torso.urdf", table44Urdf())));
  // (θ, φ) [deg] → (d1, d2) [mm] (notes ch3-5 §2.3, derived from Table 4.4).
  const double rows[][4] = {{0, 0, 240.0656, 240.0656},   {10, 0, 251.5812, 227.5297},  {0, 20, 268.8949, 268.8949},
                            {0, -20, 208.7213, 208.7213}, {20, 30, 299.6127, 256.7246}, {-30, -40, 138.6007, 223.2257},
                            {0, -25, 200.8631, 200.8631}, {0, 29, 280.4117, 280.4117},  {36, 0, 275.4564, 192.0171}};
  for (const auto& r : rows) {
    const Vector2 d = spu->rodLengths(Vector2(r[0] * kDeg, r[1] * kDeg)) * 1e3;
    EXPECT_NEAR(d[0], r[2], 1e-4) << r[0] << ", " << r[1];
    EXPECT_NEAR(d[1], r[3], 1e-4) << r[0] << ", " << r[1];
    // u is the stroke from the q = 0 length.
    const Vector2 u = spu->actuated(Vector2(r[0] * kDeg, r[1] * kDeg)) * 1e3;
    EXPECT_NEAR(u[0], r[2] - 240.0656, 1e-4);
  }
  // A(0, 0) = ∂d/∂(θ, φ) [mm/rad].
  Matrix2 A_book;
  A_book << 69.10652, 87.50719, -69.10652, 87.50719;
  EXPECT_LT(maxAbs(spu->actuatorJacobian(Vector2::Zero()) * 1e3 - A_book), 1e-5);
}

TEST(Spu2u1Book, MisfitFallsBackToNumerical) {
  // B_i2 2 mm off B_i1: no spherical joint, the closed form does not apply; the registry closes
  // the module numerically with spherical cuts at the rod ends, with a note.
  const ModuleSpec spec = table44Spec(writeTemp("spindle_table44_offset.urdf", table44Urdf(0.002)));
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  EXPECT_EQ(m->typeName(), "NUMERICAL");
  ASSERT_EQ(m->notes().size(), 1u);
  EXPECT_NE(m->notes()[0].find("do not share their origin"), std::string::npos) << m->notes()[0];
  EXPECT_NE(m->notes()[0].find("spherical cut joints"), std::string::npos) << m->notes()[0];
  EXPECT_EQ(m->n(), 8);
  EXPECT_EQ(m->m(), 2);
  EXPECT_EQ(m->p(), 2);
  ModuleState s = m->createState();
  m->closure(Vector2(0.1, -0.2), Vector2::Zero(), s);
  EXPECT_GT(std::abs(s.q[4]), 1e-3);
}

TEST(Spu2u1Module, RejectsTreesThatAreNotA2Spu1U) {
  const ModuleSpec good = spuSpec("Body");
  const auto expectModelError = [&](ModuleSpec spec, const std::string& reason) {
    try {
      makeSpu(spec);
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  ModuleSpec s = good;
  s.active = {"Body_B11", "Body_B21"};
  expectModelError(s, "is not the rod of a leg");
  s = good;
  s.independent = {"Body_B11", "Body_B12"};
  expectModelError(s, "hangs from the platform");
  s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "8 spanning-tree joints");
  s = good;
  s.file_path.clear();
  expectModelError(s, "needs a file_path");
  s = good;
  s.file_path = test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLAnkle.urdf");
  EXPECT_THROW(makeSpu(s), ModelError);
}

}  // namespace
