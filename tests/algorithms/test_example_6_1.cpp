// The book's Example 6.1 (planar 3R chain, Fig. 6.2) and the topology arrays of Table 6.1.
#include <gtest/gtest.h>

#include <sstream>

#include "spindle/algorithms/jacobian.hpp"
#include "spindle/io/urdf.hpp"

using namespace spindle;

namespace {

std::string link(const std::string& name, double mass = 1.0) {
  std::ostringstream s;
  s << "<link name='" << name << "'><inertial><mass value='" << mass
    << "'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link>";
  return s.str();
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  double x) {
  std::ostringstream s;
  s << "<joint name='" << name << "' type='" << type << "'><parent link='" << parent << "'/><child link='" << child
    << "'/><origin xyz='" << x << " 0 0'/><axis xyz='0 0 1'/>"
    << (type == "revolute" ? "<limit lower='-3' upper='3' effort='1' velocity='1'/>" : "") << "</joint>";
  return s.str();
}

constexpr double L1 = 0.7, L2 = 0.5, L3 = 0.3;

Model planar3R() {
  std::string xml = "<robot name='planar3R'>" + link("base") + link("l1") + link("l2") + link("l3") + link("tool", 0.0);
  xml += joint("j1", "revolute", "base", "l1", 0.0) + joint("j2", "revolute", "l1", "l2", L1) +
         joint("j3", "revolute", "l2", "l3", L2) + joint("tool_fixed", "fixed", "l3", "tool", L3) + "</robot>";
  return loadUrdfString(xml, "example_6_1.urdf");
}

}  // namespace

TEST(Example6_1, ForwardKinematicsOfTheRightConfiguration) {
  const Model m = planar3R();
  Data d(m);
  const VectorX q = (VectorX(3) << M_PI / 4, M_PI / 4, -M_PI / 2).finished();
  forwardKinematics(m, d, q);
  const SE3 T = framePlacement(m, d, m.frameIndex("tool"));
  // X = [L1/√2 + L3, L1/√2 + L2, 0] (book, after eq. 6.8).
  EXPECT_NEAR(T.p.x(), L1 / std::sqrt(2.0) + L3, 1e-15);
  EXPECT_NEAR(T.p.y(), L1 / std::sqrt(2.0) + L2, 1e-15);
  EXPECT_NEAR(std::atan2(T.R(1, 0), T.R(0, 0)), 0.0, 1e-15);
  // Product of exponentials (eq. 6.8) with the space screws of eq. 6.7 gives the same pose.
  const Motion S1(Vector3::UnitZ(), Vector3::Zero()), S2(Vector3::UnitZ(), Vector3(0, -L1, 0)),
      S3(Vector3::UnitZ(), Vector3(0, -(L1 + L2), 0));
  const SE3 T0(Matrix3::Identity(), Vector3(L1 + L2 + L3, 0, 0));
  const SE3 poe = expSE3(S1 * q[0]) * expSE3(S2 * q[1]) * expSE3(S3 * q[2]) * T0;
  EXPECT_TRUE(poe.isApprox(T, 1e-14));
}

TEST(Example6_1, SpaceJacobianAtZeroIsTheJointScrews) {
  const Model m = planar3R();
  Data d(m);
  forwardKinematics(m, d, VectorX::Zero(3));
  Matrix6X J(6, 3);
  frameJacobian(m, d, m.frameIndex("tool"), ReferenceFrame::Space, J);
  Matrix6X expected = Matrix6X::Zero(6, 3);  // eq. 6.14
  expected.row(2).setOnes();
  expected(4, 1) = -L1;
  expected(4, 2) = -(L1 + L2);
  EXPECT_LT((J - expected).norm(), 1e-15);
}

TEST(Table6_1, TopologyArraysOfTheTreeOfFigure6_1b) {
  // p = {0,1,2,3,1,5,6}: a branch 1-2-3-4 and a branch 1-5-6-7.
  const int p[] = {0, 1, 2, 3, 1, 5, 6};
  std::string xml = "<robot name='tree'>" + link("b0");
  for (int i = 1; i <= 7; ++i) xml += link("b" + std::to_string(i));
  for (int i = 1; i <= 7; ++i)
    xml += joint("j" + std::to_string(i), "revolute", "b" + std::to_string(p[i - 1]), "b" + std::to_string(i), 0.1);
  xml += "</robot>";
  const Model m = loadUrdfString(xml, "fig_6_1b.urdf");
  ASSERT_EQ(m.nbodies, 8);
  for (int i = 1; i <= 7; ++i) EXPECT_EQ(m.parent[i], p[i - 1]) << i;  // λ = p here
  EXPECT_EQ(m.children[1], (std::vector<int>{2, 5}));
  EXPECT_EQ(m.children[4], std::vector<int>{});
  EXPECT_EQ(m.support[4], (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.support[7], (std::vector<int>{1, 5, 6, 7}));
}
