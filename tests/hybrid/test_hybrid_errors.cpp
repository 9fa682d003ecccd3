// Broken hybrid inputs and out-of-workspace configurations. Every inconsistency between the URDF and
// the submechanism file is a spindle::Error naming the file, the module or joint and the reason;
// every configuration without an assembly is a NumericalError naming the module, and leaves the
// HybridData usable: the next valid call gives what it gives on fresh data.
//
// The test model (tests/data/hybrid/lambda_on_yaw.urdf): a serial yaw joint carrying a planar lambda
// mechanism (crank, cylinder, piston) in a vertical plane; lambda_on_yaw.yml closes it numerically,
// lambda_on_yaw_rrpr.yml analytically. Each broken_*.yml next to them changes one thing.
//
// Some of these were written against defects found then (RRPR read as a serial label, G_u's
// singularity missed at the lambda's dead centre, wrong cut bodies loading silently) and enabled
// with the fixes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

std::string data(const std::string& name) { return dataPath("hybrid/" + name); }
const std::string kUrdf = "lambda_on_yaw.urdf";

// Loads URDF + YAML from tests/data/hybrid and returns the error, failing the test if there is none
// or if it is not of type E.
template <typename E>
E loadError(const std::string& yml, const HybridOptions& options = {}) {
  try {
    loadHybridModel(data(kUrdf), data(yml), options);
  } catch (const E& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << yml << ": wrong exception type: " << e.what();
    throw;
  }
  ADD_FAILURE() << yml << ": loaded without an error";
  throw std::runtime_error("no error");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

::testing::AssertionResult names(const Error& e, const std::string& file, const std::string& element,
                                 const std::string& reason) {
  const std::string what = e.what();
  if (!contains(e.file(), file))
    return ::testing::AssertionFailure() << "file '" << e.file() << "' lacks '" << file << "': " << what;
  if (!contains(e.element(), element))
    return ::testing::AssertionFailure() << "element '" << e.element() << "' lacks '" << element << "': " << what;
  if (!contains(e.reason(), reason))
    return ::testing::AssertionFailure() << "reason '" << e.reason() << "' lacks '" << reason << "': " << what;
  return ::testing::AssertionSuccess();
}

const HybridModel& numericalModel() {
  static const HybridModel hm = loadHybridModel(data(kUrdf), data("lambda_on_yaw.yml"));
  return hm;
}
const HybridModel& analyticalModel() {
  static const HybridModel hm = loadHybridModel(data(kUrdf), data("lambda_on_yaw_rrpr.yml"));
  return hm;
}
const HybridModel& cylinderIndependentModel() {
  static const HybridModel hm = loadHybridModel(data(kUrdf), data("lambda_cylinder_independent.yml"));
  return hm;
}

VectorX yWith(const HybridModel& hm, double yaw, double lambda) {
  VectorX y = hm.neutralY();
  y[0] = yaw;
  y[1] = lambda;
  return y;
}

// Inverse dynamics at (y, ẏ, ÿ) on the given data and on fresh data: the same spanning-tree state
// and actuator forces.
void expectSameAsFresh(const HybridModel& hm, HybridData& used, const VectorX& y) {
  const VectorX yd = VectorX::Constant(hm.m, 0.3), ydd = VectorX::Constant(hm.m, -0.2);
  HybridData fresh(hm);
  inverseDynamics(hm, used, y, yd, ydd);
  inverseDynamics(hm, fresh, y, yd, ydd);
  EXPECT_LT((used.q - fresh.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((used.qd - fresh.qd).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((used.tau_u - fresh.tau_u).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_TRUE(used.tau_u.allFinite());
}

constexpr double kDeadCentre = -std::numbers::pi / 3.0;  // crank angle with O, P, B collinear

}  // namespace

// ---------------------------------------------------------------------------------------------
// The valid reference

TEST(HybridErrors, ReferenceModelsLoadAndAgree) {
  const HybridModel& nu = numericalModel();
  const HybridModel& an = analyticalModel();
  EXPECT_EQ(nu.n(), 4);
  EXPECT_EQ(nu.m, 2);
  EXPECT_EQ(nu.p, 2);
  EXPECT_EQ(nu.loops, 1);
  EXPECT_EQ(nu.modules[1]->typeName(), "NUMERICAL");
  EXPECT_EQ(an.modules[1]->typeName(), "1-RRPR");
  HybridData dn(nu), da(an);
  const VectorX y = yWith(nu, 0.3, 0.4), yd = VectorX::Constant(2, 0.5), zero = VectorX::Zero(2);
  inverseDynamics(nu, dn, y, yd, zero);
  inverseDynamics(an, da, y, yd, zero);
  EXPECT_LT((dn.q - da.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((dn.tau_u - da.tau_u).cwiseAbs().maxCoeff(), 1e-9);
  const HybridModel smurf = loadSmurfModel(data("lambda_on_yaw.smurf"));
  EXPECT_EQ(smurf.n(), 4);
}

// ---------------------------------------------------------------------------------------------
// URDF against submechanism file

TEST(HybridErrors, UrdfJointInNoModule) {
  const ModelError e = loadError<ModelError>("broken_joint_in_no_module.yml");
  EXPECT_TRUE(names(e, "broken_joint_in_no_module.yml", "joint 'yaw' of lambda_on_yaw.urdf", "is in no module"));
}

TEST(HybridErrors, ModuleJointNotInUrdf) {
  const ModelError e = loadError<ModelError>("broken_joint_not_in_urdf.yml");
  EXPECT_TRUE(names(e, "broken_joint_not_in_urdf.yml", "module 'wrist'",
                    "joint 'wrist_roll' is not a movable joint of lambda_on_yaw.urdf"));
}

TEST(HybridErrors, JointInTwoModules) {
  const ParseError e = loadError<ParseError>("broken_joint_in_two_modules.yml");
  EXPECT_TRUE(names(e, "broken_joint_in_two_modules.yml", "module 'yaw_again'",
                    "joint 'yaw' is also in the spanning tree of module 'yaw_joint'"));
}

TEST(HybridErrors, ModuleOrderListsAChildBeforeItsParent) {
  const ModelError e = loadError<ModelError>("broken_child_before_parent.yml");
  EXPECT_TRUE(names(e, "broken_child_before_parent.yml", "module order", "joint 'crank'"));
  EXPECT_TRUE(contains(e.reason(), "parents first")) << e.what();
}

TEST(HybridErrors, UnknownTypeIsAnErrorNotASerialChain) {
  const ModelError e = loadError<ModelError>("broken_unknown_type.yml");
  EXPECT_TRUE(names(e, "broken_unknown_type.yml", "module 'lambda'", "unknown type 'lambda_mechanism'"));
  // Without a file_path the file check fires first; it names the type (but not as unknown).
  const ParseError f = loadError<ParseError>("broken_unknown_type_without_file.yml");
  EXPECT_TRUE(names(f, "broken_unknown_type_without_file.yml", "module 'lambda'", "lambda_mechanism"));
}

// Once a defect: spindle classifies "RRPR" as a serial label before it looks at the analytical aliases
// (src/submechanisms/registry.cpp, classifyModuleType; src/io/submechanism_file.cpp,
// isSerialModuleType), so the 1-RRPR alias is unreachable, and the error that follows
// (SerialModule's "serial module lists 1 independent joints for 3 spanning-tree joints") names no
// file. Either the alias loads as the lambda, or the message names the file and says why.
TEST(HybridErrors, RrprInCapitalsIsTheLambda) {
  const HybridModel hm = loadHybridModel(data(kUrdf), data("rrpr_alias_in_capitals.yml"));
  EXPECT_EQ(hm.modules[1]->typeName(), "1-RRPR");
}

// With PARALLELOGRAMCHAIN implemented, no row of the registry is "not implemented" any more, so the
// registry's not-implemented branch has no file to test it with; the check is gone. The file now
// names a known type whose mechanism is not the module's (a lambda is not a chain of four-bars):
// the type's own loader rejects it, naming the file, the module and the joint.
TEST(HybridErrors, KnownTypeOnAMechanismItDoesNotDescribe) {
  const ModelError e = loadError<ModelError>("broken_not_implemented.yml");
  EXPECT_TRUE(names(e, "broken_not_implemented.yml", "module 'lambda'", "'piston'")) << e.what();
  EXPECT_TRUE(contains(e.reason(), "crank")) << e.what();
}

TEST(HybridErrors, CutBodiesThatAreNotLinks) {
  const ModelError p = loadError<ModelError>("broken_predecessor_not_a_link.yml");
  EXPECT_TRUE(names(p, kUrdf, "module 'lambda': cut joint 'piston_end'", "predecessor body 'rod_lnk' is not a link"));
  const ModelError s = loadError<ModelError>("broken_successor_not_a_link.yml");
  EXPECT_TRUE(names(s, kUrdf, "module 'lambda': cut joint 'piston_end'", "successor body 'crank' is not a link"));
}

// Wrong cut bodies. With the cut frame at the predecessor body and its place on the successor taken
// from the URDF at q = 0 (HyRoDyn's convention), every pair of links is "assembled at q = 0": the
// module's q = 0 residual check cannot fail, and a wrong pair is a different mechanism. spindle
// finds it when the constraints leave a dependent joint undetermined (a warning; an error in strict
// mode), and otherwise only at the first actuator-space call, as a singular actuator Jacobian.
TEST(HybridErrors, CutToTheRodsOwnParentIsALoadError) {
  // The crank is in no loop: its column of K is zero at the reference, which the loader rejects.
  const ModelError e = loadError<ModelError>("broken_cut_to_own_parent.yml");
  EXPECT_TRUE(names(e, "broken_cut_to_own_parent.yml", "module 'lambda'", "'crank' is in none of the module's loops"));
}

// A loop that does not contain its module's independent joint (here the crank) would otherwise
// load and fail only at the first actuator-space call (G_u = 0).
TEST(HybridErrors, CutToThePlatformIsALoadError) {
  const ModelError e = loadError<ModelError>("broken_cut_to_platform.yml");
  EXPECT_TRUE(names(e, "broken_cut_to_platform.yml", "module 'lambda'", "crank"));
}

TEST(HybridErrors, MoreActuatorsThanIndependentJointsWithoutAReason) {
  const ParseError e = loadError<ParseError>("broken_p_not_m.yml");
  EXPECT_TRUE(names(e, "broken_p_not_m.yml", "module 'lambda'", "2 active joints for 1 independent joint"));
  EXPECT_TRUE(contains(e.reason(), "redundant_actuation")) << e.what();
}

TEST(HybridErrors, FreeFlyerNotFirst) {
  const ParseError e = loadError<ParseError>("broken_free_flyer_not_first.yml");
  EXPECT_TRUE(names(e, "broken_free_flyer_not_first.yml", "module 'floating_base'", "must be the first module"));
}

TEST(HybridErrors, SmurfNamingAMissingFile) {
  for (const char* smurf : {"broken_missing_urdf.smurf", "broken_missing_submechanisms.smurf"}) {
    try {
      loadSmurfModel(data(smurf));
      ADD_FAILURE() << smurf << ": loaded";
    } catch (const ParseError& e) {
      EXPECT_TRUE(names(e, smurf, "files", "was not found")) << smurf;
      EXPECT_TRUE(contains(e.reason(), "no_such_")) << e.what();  // names the missing file
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Out of the workspace

TEST(HybridErrors, IndependentCoordinateWithoutAssembly) {
  // The cylinder angle reaches ±19.5° around the direction to the crank pivot; 1 rad has no
  // assembly. The error names the module; the data then gives the fresh-data result.
  const HybridModel& hm = cylinderIndependentModel();
  HybridData hd(hm);
  const VectorX zero = VectorX::Zero(hm.m);
  inverseDynamics(hm, hd, yWith(hm, 0.2, 0.1), zero, zero);  // a valid state first
  for (double bad : {1.0, -2.0, 30.0}) {
    try {
      inverseDynamics(hm, hd, yWith(hm, 0.2, bad), zero, zero);
      ADD_FAILURE() << "y = " << bad << ": no error";
    } catch (const NumericalError& e) {
      EXPECT_TRUE(names(e, "lambda_cylinder_independent.yml", "module 'lambda'", "did not converge")) << bad;
    }
    expectSameAsFresh(hm, hd, yWith(hm, -0.4, 0.15));
  }
}

TEST(HybridErrors, CrankDrivenLambdaHasAnAssemblyForEveryAngle) {
  // The crank of a lambda (l1 ≠ l2) can turn all the way round: every angle has an assembly, also
  // far beyond the joint limits, which no closure enforces. Both closures agree there.
  const HybridModel& nu = numericalModel();
  const HybridModel& an = analyticalModel();
  HybridData dn(nu), da(an);
  const VectorX zero = VectorX::Zero(2);
  const auto& mod = static_cast<const NumericalModule&>(*nu.modules[1]);
  for (double crank : {3.0, -3.5, 7.0}) {
    systemState(nu, dn, yWith(nu, 0.0, crank), zero, zero);
    systemState(an, da, yWith(an, 0.0, crank), zero, zero);
    EXPECT_LT(mod.residual(dn.modules[1].q).cwiseAbs().maxCoeff(), 1e-12) << crank;
    EXPECT_LT((dn.q - da.q).cwiseAbs().maxCoeff(), 1e-9) << crank;
  }
}

TEST(HybridErrors, ActuatorLengthWithoutAssembly) {
  // The piston is d0 = 0.2646 m at u = 0 and can only span |l1 - l2| = 0.2 ... l1 + l2 = 0.4 m.
  for (const HybridModel* hm : {&numericalModel(), &analyticalModel()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->p);
    VectorX u = VectorX::Zero(hm->p);
    u[1] = 0.05;
    forwardSystemState(*hm, hd, u, zero, zero);
    for (double bad : {0.3, -0.1}) {
      u[1] = bad;
      try {
        forwardSystemState(*hm, hd, u, zero, zero);
        ADD_FAILURE() << hm->submechanism_file << ": u = " << bad << ": no error";
      } catch (const NumericalError& e) {
        EXPECT_TRUE(names(e, hm->submechanism_file, "module 'lambda'", "")) << e.what();
        EXPECT_TRUE(contains(e.reason(), "did not converge") || contains(e.reason(), "outside the workspace"))
            << e.what();
      }
      // Still usable: the forward map from a valid u gives what it gives on fresh data.
      u[1] = -0.03;
      u[0] = 0.7;
      HybridData fresh(*hm);
      forwardSystemState(*hm, hd, u, zero, zero);
      forwardSystemState(*hm, fresh, u, zero, zero);
      EXPECT_LT((hd.y - fresh.y).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((hd.q - fresh.q).cwiseAbs().maxCoeff(), 1e-12);
      const VectorX y_valid = hd.y;
      expectSameAsFresh(*hm, hd, y_valid);
    }
  }
}

TEST(HybridErrors, NonFiniteIndependentCoordinate) {
  for (const HybridModel* hm : {&numericalModel(), &analyticalModel()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->m);
    EXPECT_THROW(systemState(*hm, hd, yWith(*hm, 0.0, std::numeric_limits<double>::quiet_NaN()), zero, zero),
                 NumericalError);
    expectSameAsFresh(*hm, hd, yWith(*hm, 0.1, 0.2));
  }
}

TEST(HybridErrors, LambdaDeadCentreIsWhereGuVanishes) {
  // At crank = -π/3 the crank point lies between the crank and cylinder pivots (O, P, B collinear):
  // the piston's rate vanishes, G_u = 0 up to round-off; 0.01 rad away it is 1e-3 m/rad.
  for (const HybridModel* hm : {&numericalModel(), &analyticalModel()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->m);
    systemState(*hm, hd, yWith(*hm, 0.0, kDeadCentre), zero, zero);
    EXPECT_LT(std::abs(hd.modules[1].Gu(0, 0)), 1e-15);
    EXPECT_NEAR(hd.u[1], 0.2 - 0.264575131106459, 1e-12);  // the shortest piston, |l1 - l2|
    systemState(*hm, hd, yWith(*hm, 0.0, kDeadCentre + 0.01), zero, zero);
    EXPECT_GT(std::abs(hd.modules[1].Gu(0, 0)), 5e-4);
  }
}

// Once a defect: G_u's singularity test is the reciprocal condition number of G_u alone
// (src/hybrid/algorithms.cpp, factorActuatorJacobians, via detail::invertSmall), which is scale
// free: a 1×1 G_u has reciprocal condition 1 unless it is exactly 0. At a lambda's dead centre
// (G_u = 4e-17 here) inverse dynamics returns actuator forces of -1.8e16 N without an error, and
// 1e-10 rad away -4e9 N. The test should measure G_u against the module's scale (e.g. against
// ‖G‖ or a length scale of the mechanism).
TEST(HybridErrors, InverseDynamicsAtTheLambdaDeadCentre) {
  for (const HybridModel* hm : {&numericalModel(), &analyticalModel()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->m);
    try {
      inverseDynamics(*hm, hd, yWith(*hm, 0.0, kDeadCentre), zero, zero);
      ADD_FAILURE() << hm->submechanism_file << ": no error, tau_u = " << hd.tau_u.transpose();
    } catch (const NumericalError& e) {
      EXPECT_TRUE(names(e, hm->submechanism_file, "module 'lambda'", "actuator Jacobian"));
    }
    expectSameAsFresh(*hm, hd, yWith(*hm, 0.1, 0.2));
  }
}

// Once a defect, same cause: the forward map at the dead-centre piston length (u = |l1 - l2| - d0)
// returns a crank angle 1e-6 rad from the dead centre (Newton on a fold) and ẏ = G_u⁻¹ u̇ without
// an error for the numerical module (the analytical one reports the fold).
TEST(HybridErrors, ForwardSystemStateAtTheDeadCentreLength) {
  const HybridModel& hm = numericalModel();
  HybridData hd(hm);
  VectorX u = VectorX::Zero(hm.p);
  u[1] = 0.2 - 0.264575131106459;
  EXPECT_THROW(forwardSystemState(hm, hd, u, VectorX::Zero(hm.p), VectorX::Zero(hm.p)), NumericalError);
}
