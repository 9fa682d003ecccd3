// The analytical lambda module 1-RRPR: the book's Examples 7.1–7.3, agreement with a NUMERICAL
// module on the published RH5 / RH5v2 module URDFs, finite differences, the forward map u → y and
// its workspace errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/rrpr.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

std::string writeTemp(const std::string& name, const std::string& text) {
  return test::writeTempFile("rrpr_" + name + ".urdf", text);
}

ModuleSpec lambdaSpec(const std::string& file, const std::string& crank, const std::string& passive,
                      const std::string& actuator) {
  ModuleSpec spec;
  spec.name = "lambda_mechanism";
  spec.type = "rrPr";
  spec.contextual_name = crank;
  spec.file_path = file;
  spec.jointnames = spec.spanning_tree = {crank, passive, actuator};
  spec.independent = {crank};
  spec.active = {actuator};
  return spec;
}

std::shared_ptr<const RrprModule> makeRrpr(const ModuleSpec& spec) {
  auto m = std::dynamic_pointer_cast<const RrprModule>(createSubmechanism(spec, "test.yml"));
  if (!m) throw std::runtime_error("the registry did not build an RrprModule for " + spec.type);
  return m;
}

VectorX vec1(double x) { return VectorX::Constant(1, x); }

// ---------------------------------------------------------------------------------------------
// Book Example 7.1: crank pivot at the origin, crank length L2, cylinder pivot at (L1, 0), actuator
// length q3 along the rod; absolute angles q1, q2. The URDF is assembled at q1 = θ0, so the module's
// coordinates are offsets from there: q1 = θ0 + y, q2 = φ0 + q_passive, q3 = d0 + u.

struct BookLambda {
  double L1, L2, theta0, phi0, d0;
  std::string file;
};

std::string inertial() {
  return R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
}

BookLambda bookLambda(double L1, double L2, double theta0, const std::string& name) {
  BookLambda b{L1,
               L2,
               theta0,
               std::atan2(L2 * std::sin(theta0), L2 * std::cos(theta0) - L1),
               std::sqrt(L1 * L1 + L2 * L2 - 2.0 * L1 * L2 * std::cos(theta0)),
               ""};
  std::ostringstream x;
  x.precision(17);
  const std::string lim = R"(<limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>)";
  x << "<robot name=\"book_lambda\">\n<link name=\"ground\"/>\n";
  for (const char* l : {"B1", "B2", "B3"}) x << "<link name=\"" << l << "\">" << inertial() << "</link>\n";
  x << "<joint name=\"J1\" type=\"revolute\"><origin xyz=\"0 0 0\" rpy=\"0 0 " << theta0
    << "\"/><parent link=\"ground\"/><child link=\"B1\"/><axis xyz=\"0 0 1\"/>" << lim << "</joint>\n";
  x << "<joint name=\"J2\" type=\"revolute\"><origin xyz=\"" << L1 << " 0 0\" rpy=\"0 0 " << b.phi0
    << "\"/><parent link=\"ground\"/><child link=\"B2\"/><axis xyz=\"0 0 1\"/>" << lim << "</joint>\n";
  x << "<joint name=\"J3\" type=\"prismatic\"><origin xyz=\"" << b.d0
    << " 0 0\" rpy=\"0 0 0\"/><parent link=\"B2\"/><child link=\"B3\"/><axis xyz=\"1 0 0\"/>" << lim
    << "</joint>\n</robot>\n";
  b.file = writeTemp(name, x.str());
  return b;
}

TEST(Rrpr, BookExample7_1to7_3) {
  const BookLambda book = bookLambda(1.0, 0.6, 1.1, "book");
  const auto rr = makeRrpr(lambdaSpec(book.file, "J1", "J2", "J3"));
  EXPECT_EQ(rr->typeName(), "1-RRPR");
  EXPECT_EQ(rr->loops(), 1);
  EXPECT_EQ(rr->n(), 3);
  EXPECT_EQ(rr->m(), 1);
  ASSERT_EQ(rr->activeIndex(), std::vector<int>{2});

  const double L1 = book.L1, L2 = book.L2;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3.0, 3.0);
  ModuleState s = rr->createState();
  double err_q = 0, err_G = 0, err_g = 0, err_KG = 0, err_phi = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double q1 = angle(rng), q1d = rate(rng);
    rr->closure(vec1(q1 - book.theta0), vec1(q1d), s);
    // Eqs. 7.17, 7.18 (γ), 7.20 (G), 7.22 (g) in the book's absolute coordinates.
    const double q2 = std::atan2(L2 * std::sin(q1), L2 * std::cos(q1) - L1);
    const double q3 = std::sqrt(L1 * L1 + L2 * L2 - 2.0 * L1 * L2 * std::cos(q1));
    err_q = std::max({err_q, std::abs(wrap(s.q[1] + book.phi0 - q2)), std::abs(s.q[2] + book.d0 - q3)});
    Eigen::Vector3d G(1.0, (L2 * L2 - L1 * L2 * std::cos(q1)) / (q3 * q3), L1 * L2 * std::sin(q1) / q3);
    err_G = std::max(err_G, (s.G.col(0) - G).cwiseAbs().maxCoeff());
    const double q3d = G[2] * q1d;
    Eigen::Vector3d g(
        0.0, L2 * q1d * (2 * L1 * q3d * std::cos(q1) - 2 * L2 * q3d + L1 * q1d * q3 * std::sin(q1)) / (q3 * q3 * q3),
        -L1 * L2 * q1d * (q3d * std::sin(q1) - q1d * q3 * std::cos(q1)) / (q3 * q3));
    err_g = std::max(err_g, (s.g - g).cwiseAbs().maxCoeff());
    // Eq. 7.15 (K) and 7.10 (φ) at the module's own q.
    const double Q2 = s.q[1] + book.phi0, Q3 = s.q[2] + book.d0;
    Eigen::Matrix<double, 2, 3> K;
    K << -L2 * std::sin(q1), Q3 * std::sin(Q2), -std::cos(Q2), L2 * std::cos(q1), -Q3 * std::cos(Q2), -std::sin(Q2);
    err_KG = std::max(err_KG, (K * s.G).cwiseAbs().maxCoeff());
    err_phi = std::max({err_phi, std::abs(L1 - L2 * std::cos(q1) + Q3 * std::cos(Q2)),
                        std::abs(Q3 * std::sin(Q2) - L2 * std::sin(q1))});
  }
  std::printf("book lambda: max |q - eq7.19| %.2e, |G - eq7.20| %.2e, |g - eq7.22| %.2e, |KG| %.2e, |phi| %.2e\n",
              err_q, err_G, err_g, err_KG, err_phi);
  EXPECT_LT(err_q, 1e-13);
  EXPECT_LT(err_G, 1e-13);
  EXPECT_LT(err_g, 1e-12);
  EXPECT_LT(err_KG, 1e-13);
  EXPECT_LT(err_phi, 1e-13);
}

TEST(Rrpr, BookForwardMapIsEq3_23) {
  const BookLambda book = bookLambda(1.0, 0.6, 1.1, "book_fk");
  const auto rr = makeRrpr(lambdaSpec(book.file, "J1", "J2", "J3"));
  ModuleState s = rr->createState();
  for (double q3 : {0.45, 0.8, 1.2, 1.55}) {
    const double c1 = (book.L1 * book.L1 + book.L2 * book.L2 - q3 * q3) / (2 * book.L1 * book.L2);
    const double q1 = std::acos(c1);  // and −q1
    const std::vector<VectorX> sol = rr->solutions(vec1(q3 - book.d0));
    ASSERT_EQ(sol.size(), 2u);
    // The reference (θ0 > 0) branch comes first.
    EXPECT_NEAR(wrap(sol[0][0] + book.theta0 - q1), 0.0, 1e-12) << q3;
    EXPECT_NEAR(wrap(sol[1][0] + book.theta0 + q1), 0.0, 1e-12) << q3;
    rr->independentFromActuated(vec1(q3 - book.d0), s);
    EXPECT_NEAR(wrap(s.y[0] + book.theta0 - q1), 0.0, 1e-12) << q3;
  }
}

// ---------------------------------------------------------------------------------------------
// The published module URDFs against a NUMERICAL model of the same module.

struct PublishedModule {
  std::string file, crank, passive, actuator;
  std::string plane;  // coordinate axes of the actuator's child frame spanning the loop plane
};

const std::vector<PublishedModule>& publishedModules() {
  static const std::vector<PublishedModule> list = {
      {"arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf", "LLKnee", "LLKnee_B11", "LLKnee_Act1", "xy"},
      {"arc-opt-wbc/models/rh5/hyrodyn/LRKnee.urdf", "LRKnee", "LRKnee_B11", "LRKnee_Act1", "xy"},
      {"arc-opt-wbc/models/rh5/hyrodyn/LRHip3.urdf", "LRHip3", "LRHip3_B11", "LRHip3_Act1", "xy"},
      {"arc-opt-wbc/models/rh5v2/hyrodyn/ALElbow.urdf", "ALElbow", "ALElbowB11", "ALElbowAct", "yz"},
      {"arc-opt-wbc/models/rh5v2/hyrodyn/ARElbow.urdf", "ARElbow", "ARElbowB11", "ARElbowAct", "yz"},
  };
  return list;
}

// The cut joint is revolute about the passive axis: constrain the two translations of the
// actuator's child frame normal to it. Returns the names of the coordinate axes used.
std::string addCutJoint(const Model& model, const PublishedModule& pm, ModuleSpec& spec) {
  const int bp = model.jointIndex(pm.passive), ba = model.jointIndex(pm.actuator), bc = model.jointIndex(pm.crank);
  const Vector3 normal = model.joint_placement[ba].R.transpose() * model.axis[bp];
  LoopConstraintSpec lc;
  lc.cut_joint = pm.actuator;
  lc.predecessor_body = model.body_name[ba];
  lc.successor_body = model.body_name[bc];
  std::string plane;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(normal[k]) > 0.5) continue;
    Vector3 t = Vector3::Unit(k);
    t -= normal * normal.dot(t);  // exactly in the plane, also where the URDF rounds angles
    ConstraintAxis ax;
    ax.name = std::string(1, "xyz"[k]);
    ax.axis << Vector3::Zero(), t.normalized();
    lc.axes.push_back(ax);
    plane += ax.name;
  }
  spec.loop_constraints = {lc};
  return plane;
}

struct MaxErrors {
  double q = 0, G = 0, g = 0, fd_G = 0, fd_g = 0, residual = 0, roundtrip_u = 0, roundtrip_y = 0, modes_u = 0;
};

TEST(Rrpr, PublishedModulesMatchNumerical) {
  for (const PublishedModule& pm : publishedModules()) {
    SCOPED_TRACE(pm.file);
    const std::string path = test::modelPath(pm.file);
    const ModuleSpec spec = lambdaSpec(path, pm.crank, pm.passive, pm.actuator);
    const auto rr = makeRrpr(spec);
    UrdfOptions uo;
    uo.joint_order = spec.spanning_tree;
    const Model model = loadUrdf(path, uo);
    ModuleSpec nspec = spec;
    nspec.type = "NUMERICAL";
    EXPECT_EQ(addCutJoint(model, pm, nspec), pm.plane);
    const NumericalModule num(nspec, "test.yml");

    const JointLimits& lim = model.limits[model.jointIndex(pm.crank)];
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> yd_dist(-2.0, 2.0), pick(lim.lower, lim.upper);
    ModuleState sa = rr->createState(), sn = num.createState(), tmp = rr->createState(), fwd = rr->createState();
    MaxErrors e;
    constexpr double h = 1e-6;
    for (int trial = 0; trial < 200; ++trial) {
      const double y = pick(rng), yd = yd_dist(rng);
      rr->closure(vec1(y), vec1(yd), sa);
      sn = num.createState();
      num.closure(vec1(y), vec1(yd), sn);
      e.q = std::max(e.q, (sa.q - sn.q).cwiseAbs().maxCoeff());
      e.G = std::max(e.G, (sa.G - sn.G).cwiseAbs().maxCoeff());
      e.g = std::max(e.g, (sa.g - sn.g).cwiseAbs().maxCoeff());
      e.residual = std::max(e.residual, num.residual(sa.q).cwiseAbs().maxCoeff());

      rr->closure(vec1(y + h), vec1(0.0), tmp);
      const VectorX q_plus = tmp.q, G_plus = tmp.G.col(0);
      rr->closure(vec1(y - h), vec1(0.0), tmp);
      e.fd_G = std::max(e.fd_G, ((q_plus - tmp.q) / (2 * h) - sa.G.col(0)).cwiseAbs().maxCoeff());
      e.fd_g = std::max(e.fd_g, ((G_plus - tmp.G.col(0)) / (2 * h) * yd * yd - sa.g).cwiseAbs().maxCoeff());

      // u → y from a nearby previous solution, and back.
      const double u = sa.q[rr->actuatorIndex()];
      rr->closure(vec1(y + 0.03), vec1(0.0), fwd);
      rr->independentFromActuated(vec1(u), fwd);
      e.roundtrip_u = std::max(e.roundtrip_u, std::abs(fwd.q[rr->actuatorIndex()] - u));
      e.roundtrip_y = std::max(e.roundtrip_y, std::abs(fwd.y[0] - y));
      EXPECT_TRUE(fwd.G.allFinite());

      const std::vector<VectorX> modes = rr->solutions(vec1(u));
      ASSERT_EQ(modes.size(), 2u);
      bool found = false;
      for (const VectorX& m : modes) {
        rr->closure(m, vec1(0.0), tmp);
        e.modes_u = std::max(e.modes_u, std::abs(tmp.q[rr->actuatorIndex()] - u));
        found = found || std::abs(wrap(m[0] - y)) < 1e-9;
      }
      EXPECT_TRUE(found) << "y = " << y << " is not among the solutions for u = " << u;
    }
    std::printf(
        "%s: max |q-num| %.2e |G-num| %.2e |g-num| %.2e |G-fd| %.2e |g-fd| %.2e residual %.2e "
        "u->y->u %.2e (y %.2e) modes %.2e\n",
        pm.crank.c_str(), e.q, e.G, e.g, e.fd_G, e.fd_g, e.residual, e.roundtrip_u, e.roundtrip_y, e.modes_u);
    EXPECT_LT(e.q, 1e-10);
    EXPECT_LT(e.G, 1e-10);
    EXPECT_LT(e.g, 1e-10);
    EXPECT_LT(e.fd_G, 1e-7);
    EXPECT_LT(e.fd_g, 1e-6);
    EXPECT_LT(e.residual, 1e-12);
    EXPECT_LT(e.roundtrip_u, 1e-12);
    EXPECT_LT(e.roundtrip_y, 1e-10);
    EXPECT_LT(e.modes_u, 1e-12);
  }
}

TEST(Rrpr, ReferenceStateIsTheUrdfAtZero) {
  for (const PublishedModule& pm : publishedModules()) {
    SCOPED_TRACE(pm.file);
    const auto rr = makeRrpr(lambdaSpec(test::modelPath(pm.file), pm.crank, pm.passive, pm.actuator));
    const ModuleState s = rr->createState();
    EXPECT_LT(s.q.cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_EQ(s.G(rr->crankIndex(), 0), 1.0);
    EXPECT_DOUBLE_EQ(s.Gu(0, 0), s.G(rr->actuatorIndex(), 0));
    const std::vector<VectorX> modes = rr->solutions(vec1(0.0));
    ASSERT_EQ(modes.size(), 2u);
    EXPECT_LT(std::abs(modes[0][0]), 1e-12);  // the reference mode first
    // RH5's URDFs round their angles (axes ~2e-5 rad from parallel); the RH5v2 elbows are exact.
    EXPECT_EQ(rr->notes().empty(), pm.file.find("rh5v2") != std::string::npos);
  }
}

// HyRoDyn's values for the RH5 leg at Hip3 = 0.1, Knee = 0.2 (notes §1.4.7(a), printed to six
// digits). The Hip3 value is the left leg's; LRHip3.urdf has the same geometry as the left hip
// except for the crank axis that LLHip3.urdf gets wrong (see below), and reproduces it to every
// printed digit. The knee value is 1.6e-6 m off on every published knee URDF (the NUMERICAL model
// agrees with ours to 1e-13 there), so it must come from a slightly different knee geometry.
TEST(Rrpr, HyRoDynReferenceValues) {
  struct Case {
    PublishedModule pm;
    double y, passive, actuator, tol_passive, tol_actuator;
  };
  const std::vector<Case> cases = {{publishedModules()[0], 0.2, -0.0393719, 0.0129114, 3e-6, 3e-6},
                                   {publishedModules()[2], 0.1, 0.120279, -0.00973191, 1e-6, 1e-8}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pm.file);
    const auto rr = makeRrpr(lambdaSpec(test::modelPath(c.pm.file), c.pm.crank, c.pm.passive, c.pm.actuator));
    ModuleState s = rr->createState();
    rr->closure(vec1(c.y), vec1(0.0), s);
    EXPECT_NEAR(s.q[rr->passiveIndex()], c.passive, c.tol_passive);
    EXPECT_NEAR(s.q[rr->actuatorIndex()], c.actuator, c.tol_actuator);
  }
}

// The published LLHip3 module URDF gives the crank LLHip3 the axis (−1, 0, 0) while the passive
// joint's axis is 15° away (the robot URDFs give LLHip3 the axis (−0.96593, 0, −0.25882)): not a
// planar lambda, so the analytical module must refuse it.
TEST(Rrpr, PublishedLLHip3HasNonParallelAxes) {
  const ModuleSpec spec =
      lambdaSpec(test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf"), "LLHip3", "LLHip3_B11", "LLHip3_Act1");
  // The analytical module refuses it, naming file, module and reason ...
  try {
    RrprModule module(spec, "test.yml");
    FAIL() << "LLHip3.urdf was accepted as a planar lambda";
  } catch (const NonPlanarLambdaError& err) {
    EXPECT_NE(std::string(err.what()).find("LLHip3.urdf"), std::string::npos) << err.what();
    EXPECT_NE(err.reason().find("not parallel"), std::string::npos) << err.what();
    EXPECT_NE(err.element().find("LLHip3"), std::string::npos) << err.what();
  }
  // ... and the registry closes that file numerically instead, saying so.
  const SubmechanismPtr mod = createSubmechanism(spec, "test.yml");
  ASSERT_EQ(mod->typeName(), "NUMERICAL");
  bool noted = false;
  for (const std::string& n : mod->notes())
    noted |= n.find("not parallel") != std::string::npos && n.find("numerically") != std::string::npos;
  EXPECT_TRUE(noted);
  ModuleState s = mod->createState();
  mod->closure(vec1(0.1), vec1(0.0), s);
  const auto* num = dynamic_cast<const NumericalModule*>(mod.get());
  ASSERT_NE(num, nullptr);
  EXPECT_LT(num->residual(s.q).cwiseAbs().maxCoeff(), 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Workspace errors.

TEST(Rrpr, OutOfWorkspaceActuatorThrowsAndLeavesStateUsable) {
  const PublishedModule& pm = publishedModules().front();
  const auto rr = makeRrpr(lambdaSpec(test::modelPath(pm.file), pm.crank, pm.passive, pm.actuator));
  ModuleState s = rr->createState();
  rr->closure(vec1(0.7), vec1(0.0), s);
  const VectorX y0 = s.y, q0 = s.q;
  const MatrixX G0 = s.G;
  const double sigma = rr->geometry().sigma, eps = rr->geometry().eps;
  for (double u : {1.0, -1.0, -sigma / eps - 0.01, -sigma / eps, std::nan("")}) {
    SCOPED_TRACE(u);
    EXPECT_TRUE(rr->solutions(vec1(u)).empty());
    try {
      rr->independentFromActuated(vec1(u), s);
      FAIL() << "u = " << u << " was accepted";
    } catch (const NumericalError& err) {
      EXPECT_NE(err.element().find("LLKnee"), std::string::npos) << err.what();
      EXPECT_NE(err.reason().find("u = "), std::string::npos) << err.what();
    }
    EXPECT_EQ(s.y, y0);
    EXPECT_EQ(s.q, q0);
    EXPECT_EQ(s.G, G0);
  }
  // A valid call afterwards.
  ModuleState ref = rr->createState();
  rr->closure(vec1(0.4), vec1(0.0), ref);
  rr->independentFromActuated(vec1(ref.q[rr->actuatorIndex()]), s);
  EXPECT_NEAR(s.y[0], 0.4, 1e-12);
  EXPECT_LT((s.q - ref.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((s.G - ref.G).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Rrpr, CollinearConfigurationThrows) {
  // L1 = L2 (book §3.4): at q1 = 0 the crank end meets the cylinder pivot, d = 0.
  const BookLambda book = bookLambda(1.0, 1.0, 1.0, "isosceles");
  const auto rr = makeRrpr(lambdaSpec(book.file, "J1", "J2", "J3"));
  ModuleState s = rr->createState();
  rr->closure(vec1(0.5), vec1(1.0), s);
  const VectorX q0 = s.q, g0 = s.g;
  EXPECT_THROW(rr->closure(vec1(-book.theta0), vec1(1.0), s), NumericalError);
  EXPECT_EQ(s.q, q0);
  EXPECT_EQ(s.g, g0);
  // The longest stroke d = L1 + L2 (q1 = π) is the fold of the forward map.
  EXPECT_THROW(rr->independentFromActuated(vec1(2.0 - book.d0), s), NumericalError);
  EXPECT_EQ(s.q, q0);
  EXPECT_THROW(rr->independentFromActuated(vec1(2.0 - book.d0 + 1e-6), s), NumericalError);
  rr->closure(vec1(1.0), vec1(0.0), s);  // still usable
  EXPECT_NEAR(s.q[2] + book.d0, 2.0 * std::sin((1.0 + book.theta0) / 2.0), 1e-13);
}

TEST(Rrpr, ContinuityOfTheForwardMapAlongAStroke) {
  const PublishedModule& pm = publishedModules()[3];  // ALElbow
  const auto rr = makeRrpr(lambdaSpec(test::modelPath(pm.file), pm.crank, pm.passive, pm.actuator));
  ModuleState path = rr->createState(), fwd = rr->createState();
  for (double y = 0.0; y >= -1.8; y -= 0.05) {
    rr->closure(vec1(y), vec1(0.0), path);
    rr->independentFromActuated(vec1(path.q[rr->actuatorIndex()]), fwd);
    EXPECT_NEAR(fwd.y[0], y, 1e-11);
  }
}

// ---------------------------------------------------------------------------------------------
// Model checks.

std::string lambdaVariant(const std::string& prismatic_parent, const std::string& prismatic_type,
                          const std::string& prismatic_axis) {
  const BookLambda b = bookLambda(1.0, 0.6, 1.1, "tmp");
  std::ostringstream x;
  x.precision(17);
  x << "<robot name=\"variant\"><link name=\"ground\"/>";
  for (const char* l : {"B1", "B2", "B3"}) x << "<link name=\"" << l << "\">" << inertial() << "</link>";
  const std::string lim = R"(<limit lower="-3" upper="3" effort="1" velocity="1"/>)";
  x << "<joint name=\"J1\" type=\"revolute\"><origin xyz=\"0 0 0\" rpy=\"0 0 " << b.theta0
    << "\"/><parent link=\"ground\"/><child link=\"B1\"/><axis xyz=\"0 0 1\"/>" << lim << "</joint>";
  x << "<joint name=\"J2\" type=\"revolute\"><origin xyz=\"1 0 0\" rpy=\"0 0 " << b.phi0
    << "\"/><parent link=\"ground\"/><child link=\"B2\"/><axis xyz=\"0 0 1\"/>" << lim << "</joint>";
  x << "<joint name=\"J3\" type=\"" << prismatic_type << "\"><origin xyz=\"" << b.d0 << " 0 0\"/><parent link=\""
    << prismatic_parent << "\"/><child link=\"B3\"/><axis xyz=\"" << prismatic_axis << "\"/>" << lim << "</joint>";
  x << "</robot>";
  return x.str();
}

void expectModelError(const std::string& urdf, const std::string& name, const std::string& fragment) {
  const std::string file = writeTemp(name, urdf);
  try {
    makeRrpr(lambdaSpec(file, "J1", "J2", "J3"));
    FAIL() << name << " was accepted";
  } catch (const ModelError& err) {
    EXPECT_NE(err.reason().find(fragment), std::string::npos) << err.what();
    EXPECT_EQ(err.file(), file) << err.what();
  }
}

TEST(Rrpr, RejectsWhatIsNotALambda) {
  expectModelError(lambdaVariant("B2", "prismatic", "1 0 0.2"), "tilted", "not normal");
  expectModelError(lambdaVariant("B2", "revolute", "0 0 1"), "revolute_actuator", "must be prismatic");
  expectModelError(lambdaVariant("B1", "prismatic", "1 0 0"), "wrong_parent", "must hang from the child link");
  ModuleSpec spec = lambdaSpec(bookLambda(1.0, 0.6, 1.1, "roles").file, "J1", "J2", "J3");
  spec.active = {"J1"};
  EXPECT_THROW(makeRrpr(spec), ModelError);
  spec.active = {"J3", "J1"};
  EXPECT_THROW(makeRrpr(spec), ModelError);
}

TEST(Rrpr, RegistryKnowsIt) {
  EXPECT_EQ(classifyModuleType("rrPr"), ModuleKind::Analytical);
  const std::vector<std::string> impl = implementedAnalyticalTypes();
  EXPECT_NE(std::find(impl.begin(), impl.end(), "1-RRPR"), impl.end());
}

}  // namespace
