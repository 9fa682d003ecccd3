// The TRANSMISSION module: q = G y + offset read from the module URDF (<transmission> elements,
// mimic tags), G against finite differences of γ, the forward map, and errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "../algorithms/fd.hpp"
#include "spindle/error.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/transmission.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

ModuleSpec headSpec(const std::string& robot) {
  ModuleSpec spec;
  spec.name = "three_revolute_joints";
  spec.contextual_name = "head_joints";
  spec.type = "TRANSMISSION";
  spec.file_path = test::modelPath("arc-opt-wbc/models/" + robot + "/hyrodyn/Head.urdf");
  spec.independent = {"HeadPitch", "HeadRoll", "HeadYaw"};
  if (robot == "rh5") {
    spec.spanning_tree = {"Head_Act1", "Head_Act2", "Head_Act3", "HeadPitch", "HeadRoll", "HeadYaw"};
    spec.active = {"Head_Act1", "Head_Act2", "Head_Act3"};
  } else {
    spec.spanning_tree = {"HeadActC", "HeadActL", "HeadActR", "HeadPitch", "HeadRoll", "HeadYaw"};
    spec.active = {"HeadActL", "HeadActR", "HeadActC"};
  }
  return spec;
}

std::shared_ptr<const TransmissionModule> makeTransmission(const ModuleSpec& spec) {
  auto m = std::dynamic_pointer_cast<const TransmissionModule>(createSubmechanism(spec, "test.yml"));
  if (!m) throw std::runtime_error("the registry did not build a TransmissionModule");
  return m;
}

void checkConsistency(const TransmissionModule& t) {
  ModuleState s = t.createState();
  std::mt19937 rng(5);
  const int m = t.m();
  for (int it = 0; it < 20; ++it) {
    const VectorX y = test::randomVector(m, rng), yd = test::randomVector(m, rng);
    t.closure(y, yd, s);
    EXPECT_LT(maxAbs(s.g), 1e-300);
    EXPECT_LT(maxAbs(s.q - (t.jacobian() * y + t.offset())), 1e-15);
    ModuleState probe = t.createState();
    for (int j = 0; j < m; ++j) {
      const VectorX fd = test::centralDifference([&](double h) {
        VectorX yh = y;
        yh[j] += h;
        t.closure(yh, VectorX::Zero(m), probe);
        return VectorX(probe.q);
      });
      EXPECT_LT(maxAbs(fd - s.G.col(j)), 1e-10);
    }
    // u → y → u
    const VectorX u = s.q(t.activeIndex());
    ModuleState f = t.createState();
    t.independentFromActuated(u, f);
    EXPECT_LT(maxAbs(f.y - y), 1e-12);
    EXPECT_LT(maxAbs(f.q(t.activeIndex()) - u), 1e-12);
    EXPECT_LT(maxAbs(f.Gu - s.Gu), 0.5e-300);
  }
}

}  // namespace

TEST(Transmission, Rh5HeadGAndOffsetAreTheFile) {
  const auto t = makeTransmission(headSpec("rh5"));
  EXPECT_EQ(t->typeName(), "TRANSMISSION");
  EXPECT_EQ(t->n(), 6);
  EXPECT_EQ(t->m(), 3);
  EXPECT_EQ(t->p(), 3);
  EXPECT_EQ(t->loops(), 0);
  // Rows in spanning-tree order (Act1, Act2, Act3, Pitch, Roll, Yaw), columns (Pitch, Roll, Yaw):
  // Act1 = Roll + Pitch, Act2 = −Roll + Pitch, Act3 = Yaw (Head.urdf, <transmission name="Head">).
  MatrixX G(6, 3);
  G << 1, 1, 0,  //
      1, -1, 0,  //
      0, 0, 1,   //
      1, 0, 0,   //
      0, 1, 0,   //
      0, 0, 1;
  EXPECT_EQ(t->jacobian(), G);
  EXPECT_EQ(t->offset(), VectorX::Zero(6));
  checkConsistency(*t);
}

TEST(Transmission, Rh5v2HeadGAndOffsetAreTheFile) {
  const auto t = makeTransmission(headSpec("rh5v2"));
  // (ActC, ActL, ActR, Pitch, Roll, Yaw): ActC = Yaw, ActL = Roll − Pitch, ActR = −Roll − Pitch.
  MatrixX G(6, 3);
  G << 0, 0, 1,   //
      -1, 1, 0,   //
      -1, -1, 0,  //
      1, 0, 0,    //
      0, 1, 0,    //
      0, 0, 1;
  EXPECT_EQ(t->jacobian(), G);
  EXPECT_EQ(t->offset(), VectorX::Zero(6));
  // Active order (ActL, ActR, ActC) differs from the tree order.
  EXPECT_EQ(t->activeIndex(), (std::vector<int>{1, 2, 0}));
  checkConsistency(*t);
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) { return test::writeTempFile(name, text); }

const char* kCoupled = R"(<robot name="coupled">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="A" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="B" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="M1" type="revolute"><parent link="base"/><child link="c"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="M2" type="prismatic"><parent link="base"/><child link="d"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="B" multiplier="-0.25" offset="0.125"/></joint>
  <transmission name="gear">
    <type>MultiJointLinearTransmission</type>
    <joint name="M1">
      <depends_on joint="A" multiplier="2.5" offset="0.1"/>
      <depends_on joint="B" multiplier="-0.5" offset="0.2"/>
    </joint>
  </transmission>
</robot>
)";

ModuleSpec coupledSpec(const std::string& file) {
  ModuleSpec spec;
  spec.name = "coupled";
  spec.type = "TRANSMISSION";
  spec.file_path = file;
  spec.spanning_tree = {"A", "B", "M1", "M2"};
  spec.independent = {"A", "B"};
  spec.active = {"M1", "M2"};
  return spec;
}
}  // namespace

TEST(Transmission, OffsetsMultipliersAndMimicTags) {
  const auto t = makeTransmission(coupledSpec(writeTemp("spindle_coupled.urdf", kCoupled)));
  MatrixX G(4, 2);
  G << 1, 0, 0, 1, 2.5, -0.5, 0, -0.25;
  VectorX off(4);
  off << 0, 0, 0.3, 0.125;
  EXPECT_LT(maxAbs(t->jacobian() - G), 1e-15);
  EXPECT_LT(maxAbs(t->offset() - off), 1e-15);
  const ModuleState s = t->createState();
  EXPECT_LT(maxAbs(s.q - off), 1e-15);
  checkConsistency(*t);
}

TEST(Transmission, RedundantActuatorsUseLeastSquares) {
  ModuleSpec spec = coupledSpec(writeTemp("spindle_coupled.urdf", kCoupled));
  spec.active = {"A", "M1", "M2"};
  spec.redundant_actuation = true;
  const auto t = makeTransmission(spec);
  EXPECT_EQ(t->p(), 3);
  checkConsistency(*t);
}

TEST(Transmission, Errors) {
  const std::string file = writeTemp("spindle_coupled.urdf", kCoupled);
  ModuleSpec spec = coupledSpec(file);
  spec.independent = {"A"};
  spec.active = {"M1"};
  try {
    makeTransmission(spec);
    ADD_FAILURE() << "B is neither independent nor coupled";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'B' is neither independent nor coupled"), std::string::npos) << e.what();
  }
  spec = coupledSpec(file);
  spec.active = {"M2"};
  EXPECT_THROW(makeTransmission(spec), ModelError);  // one actuator for two joints
  spec = coupledSpec(file);
  spec.file_path.clear();
  EXPECT_THROW(makeTransmission(spec), ModelError);
  // The spanning tree of RH5 has no <transmission>: the head cannot be built on it.
  spec = headSpec("rh5");
  spec.file_path = test::modelPath("arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf");
  EXPECT_THROW(makeTransmission(spec), ModelError);
  // Forward map with a wrong size or a non-finite value.
  const auto t = makeTransmission(headSpec("rh5"));
  ModuleState s = t->createState();
  EXPECT_THROW(t->independentFromActuated(VectorX::Constant(3, std::nan("")), s), NumericalError);
}
