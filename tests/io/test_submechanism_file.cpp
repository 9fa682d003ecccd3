// The submechanism description file and SMURF loaders: every public model file parses into the
// modules it states, and every broken file is rejected with a ParseError that names the file, the
// module and the reason. Nothing may crash and no yaml-cpp exception may escape.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "test_models.hpp"

namespace {

using namespace spindle;
namespace fs = std::filesystem;
using test::dataPath;
using test::modelPath;
using Names = std::vector<std::string>;

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t totalSpanningTree(const SubmechanismFile& f) {
  return std::accumulate(f.modules.begin(), f.modules.end(), std::size_t{0},
                         [](std::size_t n, const ModuleSpec& m) { return n + m.spanning_tree.size(); });
}

const std::string kRh5 = "arc-opt-wbc/models/rh5/hyrodyn/";
const std::string kHyper2 = "arc-opt-wbc/models/hyper-2/submechanisms/";
const std::string kRh5v2 = "dfki-hyrodyn/robot/rh5v2/submechanisms/";

// ---------------------------------------------------------------------------------------------
// Public model files

/// Every submechanism file shipped with the public models, with its module count.
struct PublicFile {
  std::string path;  ///< under models/
  std::size_t modules;
};
std::ostream& operator<<(std::ostream& os, const PublicFile& f) { return os << f.path; }

class PublicSubmechanismFile : public ::testing::TestWithParam<PublicFile> {};

TEST_P(PublicSubmechanismFile, ParsesConsistently) {
  const std::string path = modelPath(GetParam().path);
  SubmechanismFile f;
  ASSERT_NO_THROW(f = loadSubmechanismFile(path)) << path;
  EXPECT_EQ(f.path, path);
  ASSERT_EQ(f.modules.size(), GetParam().modules);
  for (const ModuleSpec& m : f.modules) {
    SCOPED_TRACE(m.label());
    EXPECT_FALSE(m.type.empty());
    EXPECT_GT(m.line, 0);
    EXPECT_FALSE(m.spanning_tree.empty());
    EXPECT_FALSE(m.independent.empty());
    if (isFreeFlyerModuleType(m.type)) {
      EXPECT_TRUE(m.active.empty());
    } else {
      EXPECT_EQ(m.active.size(), m.independent.size());
    }
    if (m.type == "NUMERICAL") {
      EXPECT_FALSE(m.loop_constraints.empty());
    }
    if (!m.file_path.empty()) {
      EXPECT_TRUE(fs::path(m.file_path).is_absolute()) << m.file_path;
      EXPECT_EQ(fs::path(m.file_path).parent_path(), fs::path(path).parent_path());
    }
    for (const std::string& s : {m.name, m.contextual_name, m.type, m.file_path})
      EXPECT_EQ(s.find('\r'), std::string::npos) << "carriage return left in '" << s << "'";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, PublicSubmechanismFile,
    ::testing::Values(
        PublicFile{"arc-opt-wbc/models/kuka/hyrodyn/kuka_iiwa.yml", 1},
        PublicFile{"arc-opt-wbc/models/kuka/hyrodyn/kuka_iiwa_blacklist.yml", 1},
        PublicFile{"arc-opt-wbc/models/kuka/hyrodyn/kuka_iiwa_floating_base.yml", 3}, PublicFile{kRh5 + "rh5.yml", 18},
        PublicFile{kRh5 + "rh5_hybrid.yml", 18}, PublicFile{kRh5 + "rh5_legs.yml", 3},
        PublicFile{kRh5 + "rh5_legs_hybrid.yml", 9}, PublicFile{kRh5 + "rh5_single_leg.yml", 1},
        PublicFile{kRh5 + "rh5_single_leg_floating_base.yml", 2}, PublicFile{kRh5 + "rh5_single_leg_hybrid.yml", 4},
        PublicFile{"arc-opt-wbc/models/rh5v2/hyrodyn/rh5v2.yml", 1},
        PublicFile{"arc-opt-wbc/models/rh5v2/hyrodyn/rh5v2_hybrid.yml", 11},
        PublicFile{kHyper2 + "submechanisms.yml", 8}, PublicFile{kHyper2 + "submechanisms_ankle.yml", 1},
        PublicFile{kHyper2 + "submechanisms_floating_base.yml", 9}, PublicFile{kHyper2 + "submechanisms_knee.yml", 1},
        PublicFile{"dfki-hyrodyn/robot/leg/urdf/submechanisms.yml", 4}, PublicFile{kRh5v2 + "body_submechanism.yml", 1},
        PublicFile{kRh5v2 + "submechanisms.yml", 11}, PublicFile{kRh5v2 + "submechanisms_floatingbase.yml", 12},
        PublicFile{kRh5v2 + "submechanisms_reduced_numerical.yml", 8}));

TEST(SubmechanismFile, Rh5SingleLegHybrid) {
  const std::string path = modelPath(kRh5 + "rh5_single_leg_hybrid.yml");
  const SubmechanismFile f = loadSubmechanismFile(path);
  ASSERT_EQ(f.modules.size(), 4u);
  EXPECT_EQ(f.modules[0].type, "RR");
  EXPECT_EQ(f.modules[1].type, "rrPr");
  EXPECT_EQ(f.modules[2].type, "rrPr");
  EXPECT_EQ(f.modules[3].type, "2SPRR+1U");
  EXPECT_EQ(totalSpanningTree(f), 18u);  // book Table 18.1: n = 18 for the RH5 leg

  const ModuleSpec& hip = f.modules[0];
  EXPECT_EQ(hip.name, "two_revolute_joints");
  EXPECT_EQ(hip.contextual_name, "left_hip01_joint");
  EXPECT_EQ(hip.label(), "left_hip01_joint (two_revolute_joints)");
  EXPECT_EQ(hip.file_path, "");
  EXPECT_EQ(hip.spanning_tree, (Names{"LLHip1", "LLHip2"}));
  EXPECT_EQ(hip.line, 3);

  const ModuleSpec& knee = f.modules[2];
  EXPECT_EQ(knee.contextual_name, "left_knee_joint");
  EXPECT_EQ(knee.spanning_tree, (Names{"LLKnee", "LLKnee_B11", "LLKnee_Act1"}));
  EXPECT_EQ(knee.independent, (Names{"LLKnee"}));
  EXPECT_EQ(knee.active, (Names{"LLKnee_Act1"}));
  EXPECT_TRUE(knee.loop_constraints.empty());
  EXPECT_FALSE(knee.redundant_actuation);
  // The commented-out second file_path must not override the first.
  EXPECT_TRUE(fs::equivalent(knee.file_path, modelPath(kRh5 + "LLKnee.urdf"))) << knee.file_path;

  const ModuleSpec& ankle = f.modules[3];
  EXPECT_EQ(ankle.spanning_tree.size(), 10u);
  EXPECT_EQ(ankle.independent, (Names{"LLAnkleRoll", "LLAnklePitch"}));
  EXPECT_EQ(ankle.active, (Names{"LLAnkle_Act1", "LLAnkle_Act2"}));
  for (const ModuleSpec& m : f.modules) {
    if (m.file_path.empty()) continue;
    EXPECT_TRUE(fs::exists(m.file_path)) << m.file_path;
    EXPECT_EQ(fs::path(m.file_path), fs::path(m.file_path).lexically_normal());
  }
}

TEST(SubmechanismFile, FreeFlyerAndSerialLabels) {
  const SubmechanismFile f =
      loadSubmechanismFile(modelPath("arc-opt-wbc/models/kuka/hyrodyn/kuka_iiwa_floating_base.yml"));
  ASSERT_EQ(f.modules.size(), 3u);
  EXPECT_EQ(f.modules[0].type, "3T+3R");
  EXPECT_TRUE(isFreeFlyerModuleType(f.modules[0].type));
  EXPECT_TRUE(f.modules[0].active.empty());
  EXPECT_EQ(f.modules[0].independent.size(), 6u);
  EXPECT_EQ(f.modules[1].type, "6R");
  EXPECT_EQ(f.modules[2].spanning_tree, (Names{"kuka_lbr_l_joint_7"}));

  const SubmechanismFile kuka = loadSubmechanismFile(modelPath("arc-opt-wbc/models/kuka/hyrodyn/kuka_iiwa.yml"));
  EXPECT_EQ(kuka.modules[0].type, "serial");
  EXPECT_EQ(kuka.modules[0].jointnames.size(), 7u);
  EXPECT_EQ(kuka.modules[0].label(), "RH5v2 (kuka_iiwa)");
}

TEST(SubmechanismFile, TypeLabels) {
  for (const char* t : {"R", "RR", "3R", "6R", "RRR", "4R", "P", "RRP", "serial", "SERIAL", "5R_overconstrained"})
    EXPECT_TRUE(isSerialModuleType(t)) << t;
  for (const char* t : {"rrPr", "2SPRR+1U", "2SPU+1U", "NUMERICAL", "TRANSMISSION", "6UPS", "3T+3R", "", "3", "R3"})
    EXPECT_FALSE(isSerialModuleType(t)) << t;
  EXPECT_TRUE(isFreeFlyerModuleType("3T+3R"));
  EXPECT_FALSE(isFreeFlyerModuleType("6R"));
}

TEST(SubmechanismFile, Labels) {
  ModuleSpec m;
  m.name = "lambda_mechanism";
  EXPECT_EQ(m.label(), "lambda_mechanism");
  m.contextual_name = "left_knee_joint";
  EXPECT_EQ(m.label(), "left_knee_joint (lambda_mechanism)");
  m.name.clear();
  EXPECT_EQ(m.label(), "left_knee_joint");
}

TEST(SubmechanismFile, Hyper2LoopConstraints) {
  const SubmechanismFile f = loadSubmechanismFile(modelPath(kHyper2 + "submechanisms.yml"));
  ASSERT_EQ(f.modules.size(), 8u);
  const ModuleSpec& knee = f.modules[1];
  EXPECT_EQ(knee.contextual_name, "left_knee_joint");
  EXPECT_EQ(knee.type, "NUMERICAL");
  EXPECT_TRUE(fs::equivalent(knee.file_path, modelPath(kHyper2 + "LL_Knee.urdf")));
  EXPECT_EQ(knee.spanning_tree.size(), 6u);
  ASSERT_EQ(knee.loop_constraints.size(), 2u);
  const LoopConstraintSpec& loop = knee.loop_constraints[0];
  EXPECT_EQ(loop.cut_joint, "LLKnee_cut1");
  EXPECT_EQ(loop.predecessor_body, "link_ll_knee_cut_1");
  EXPECT_EQ(loop.successor_body, "link_ll_knee_c");
  ASSERT_EQ(loop.axes.size(), 2u);
  EXPECT_EQ(loop.axes[0].name, "loopTX");
  EXPECT_EQ(loop.axes[0].axis, (Vector6() << 0, 0, 0, 1, 0, 0).finished());
  EXPECT_EQ(loop.axes[1].name, "loopTY");
  EXPECT_EQ(loop.axes[1].axis, (Vector6() << 0, 0, 0, 0, 1, 0).finished());
  EXPECT_DOUBLE_EQ(loop.axes[1].baumgarte, 0.01);
  EXPECT_EQ(knee.loop_constraints[1].successor_body, "link_ll_knee_d");

  const ModuleSpec& ankle = f.modules[2];
  EXPECT_EQ(ankle.name, "hyper2_ankle");
  // Commented-out list entries are not joints.
  EXPECT_EQ(ankle.spanning_tree.size(), 10u);
  ASSERT_EQ(ankle.loop_constraints.size(), 2u);
  EXPECT_EQ(ankle.loop_constraints[1].cut_joint, "LLAnkle_cut2");
  ASSERT_EQ(ankle.loop_constraints[1].axes.size(), 3u);
  EXPECT_EQ(ankle.loop_constraints[1].axes[2].axis, (Vector6() << 0, 0, 0, 0, 0, 1).finished());
}

TEST(SubmechanismFile, BaumgarteDefault) {
  const SubmechanismFile f = loadSubmechanismFile(modelPath(kRh5v2 + "submechanisms_reduced_numerical.yml"));
  const ModuleSpec& elbow = f.modules[3];
  EXPECT_EQ(elbow.contextual_name, "left_elbow_joint");
  ASSERT_EQ(elbow.loop_constraints.size(), 1u);
  EXPECT_EQ(elbow.loop_constraints[0].cut_joint, "ALElbowAct");
  ASSERT_EQ(elbow.loop_constraints[0].axes.size(), 2u);
  for (const ConstraintAxis& a : elbow.loop_constraints[0].axes) EXPECT_DOUBLE_EQ(a.baumgarte, 1e-5);
}

TEST(SubmechanismFile, CrlfLineEndings) {
  const std::string path = modelPath("dfki-hyrodyn/robot/leg/urdf/submechanisms.yml");
  ASSERT_NE(readText(path).find("\r\n"), std::string::npos) << "the test file is expected to use CRLF";
  const SubmechanismFile leg = loadSubmechanismFile(path);
  const SubmechanismFile reference = loadSubmechanismFile(modelPath(kRh5 + "rh5_single_leg_hybrid.yml"));
  ASSERT_EQ(leg.modules.size(), reference.modules.size());
  for (std::size_t i = 0; i < leg.modules.size(); ++i) {
    EXPECT_EQ(leg.modules[i].type, reference.modules[i].type);
    EXPECT_EQ(leg.modules[i].contextual_name, reference.modules[i].contextual_name);
    EXPECT_EQ(leg.modules[i].spanning_tree, reference.modules[i].spanning_tree);
    EXPECT_EQ(leg.modules[i].independent, reference.modules[i].independent);
    EXPECT_EQ(leg.modules[i].active, reference.modules[i].active);
    EXPECT_EQ(leg.modules[i].jointnames, leg.modules[i].spanning_tree);
  }
  EXPECT_EQ(totalSpanningTree(leg), 18u);
}

TEST(SubmechanismFile, JointLimitsFileIsNotASubmechanismFile) {
  const std::string path = modelPath(kRh5v2 + "joint_limits_active.yml");
  try {
    loadSubmechanismFile(path);
    ADD_FAILURE() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("'submechanisms'"), std::string::npos) << e.what();
  }
}

TEST(SubmechanismFile, InlineForms) {
  // Quoted and unquoted strings, flow and block lists; file_path relative to the named file.
  const std::string yaml = R"(submechanisms:
- name: "lambda_mechanism"
  type: NUMERICAL
  contextual_name:
  file_path: sub/../ALElbow.urdf
  jointnames_spanningtree:
    - ALElbow
    - "ALElbowB11"
    - 'ALElbowAct'
  jointnames_independent: [ALElbow]
  jointnames_active: ["ALElbowAct"]
  some_future_key: {a: 1}
  loop_constraints:
    - cut_joint: ALElbowAct
      predecessor_body: ALElbow_Link
      successor_body: ALElbowAct_Link
      constraint_axes:
        - axis: [0, 0, 0, 0, 1.0, 0]
        - {name: loopTZ, axis: [0., 0., 0., 0., 0., 1e0], baumgarte_stabilization_parameter: 0.5}
)";
  const SubmechanismFile f = parseSubmechanismYaml(yaml, "/robots/arm/submechanisms.yml");
  ASSERT_EQ(f.modules.size(), 1u);
  const ModuleSpec& m = f.modules[0];
  EXPECT_EQ(m.label(), "lambda_mechanism");
  EXPECT_EQ(m.contextual_name, "");
  EXPECT_EQ(m.file_path, "/robots/arm/ALElbow.urdf");
  EXPECT_EQ(m.spanning_tree, (Names{"ALElbow", "ALElbowB11", "ALElbowAct"}));
  EXPECT_EQ(m.line, 2);
  ASSERT_EQ(m.loop_constraints.size(), 1u);
  ASSERT_EQ(m.loop_constraints[0].axes.size(), 2u);
  EXPECT_EQ(m.loop_constraints[0].axes[0].name, "");
  EXPECT_DOUBLE_EQ(m.loop_constraints[0].axes[0].baumgarte, 1e-5);
  EXPECT_EQ(m.loop_constraints[0].axes[1].name, "loopTZ");
  EXPECT_DOUBLE_EQ(m.loop_constraints[0].axes[1].axis[5], 1.0);
  EXPECT_DOUBLE_EQ(m.loop_constraints[0].axes[1].baumgarte, 0.5);
}

TEST(SubmechanismFile, RedundantActuationIsAccepted) {
  const std::string path = dataPath("submechanisms/redundant_actuation.yml");
  const SubmechanismFile f = loadSubmechanismFile(path);
  ASSERT_EQ(f.modules.size(), 1u);
  EXPECT_TRUE(f.modules[0].redundant_actuation);
  EXPECT_EQ(f.modules[0].active.size(), 2u);
  EXPECT_EQ(fs::path(f.modules[0].file_path), (fs::path(path).parent_path().parent_path() / "urdf/LLKnee.urdf"));
}

// ---------------------------------------------------------------------------------------------
// SMURF

TEST(Smurf, LegResolvesUrdfAndSubmechanisms) {
  const std::string path = modelPath("dfki-hyrodyn/robot/leg/smurf/leg.smurf");
  const SmurfFile s = loadSmurf(path);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.model_name, "RH5v2");
  EXPECT_TRUE(fs::equivalent(s.urdf, modelPath("dfki-hyrodyn/robot/leg/urdf/leg.urdf"))) << s.urdf;
  EXPECT_TRUE(fs::equivalent(s.submechanisms, modelPath("dfki-hyrodyn/robot/leg/urdf/submechanisms.yml")))
      << s.submechanisms;
  EXPECT_EQ(fs::path(s.urdf), fs::path(s.urdf).lexically_normal());
  EXPECT_EQ(loadSubmechanismFile(s.submechanisms).modules.size(), 4u);
}

// ---------------------------------------------------------------------------------------------
// Broken files

struct BrokenCase {
  const char* file;                  ///< under tests/data/submechanisms/ (or a name that does not exist)
  std::vector<std::string> element;  ///< substrings of Error::element() (the module label, the line)
  std::vector<std::string> message;  ///< further substrings of what(), case-insensitive
  bool smurf = false;                ///< load with loadSmurf instead of loadSubmechanismFile
};
std::ostream& operator<<(std::ostream& os, const BrokenCase& c) { return os << c.file; }

class BrokenSubmechanismFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenSubmechanismFile, IsRejected) {
  const BrokenCase& c = GetParam();
  const std::string path = dataPath(std::string("submechanisms/") + c.file);
  try {
    if (c.smurf) {
      const SmurfFile s = loadSmurf(path);
      ADD_FAILURE() << path << " was accepted (urdf " << s.urdf << ")";
    } else {
      const SubmechanismFile f = loadSubmechanismFile(path);
      ADD_FAILURE() << path << " was accepted (" << f.modules.size() << " modules)";
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    SCOPED_TRACE(what);
    EXPECT_NE(dynamic_cast<const ParseError*>(&e), nullptr) << "expected a ParseError";
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << "the message must start with the file";
    for (const std::string& s : c.element) EXPECT_NE(e.element().find(s), std::string::npos) << "element lacks " << s;
    for (const std::string& s : c.message) EXPECT_NE(lower(what).find(lower(s)), std::string::npos) << "lacks " << s;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not a spindle::Error: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Data, BrokenSubmechanismFile,
    ::testing::Values(
        BrokenCase{"broken_malformed.yml", {"line 5"}, {"malformed YAML"}},
        BrokenCase{"broken_no_submechanisms_key.yml", {"top level"}, {"missing key 'submechanisms'"}},
        BrokenCase{"broken_empty_list.yml", {"'submechanisms'", "line 1"}, {"empty"}},
        BrokenCase{"broken_missing_type.yml",
                   {"module 'left_hip01_joint (two_revolute_joints)'", "line 2"},
                   {"missing key 'type'"}},
        BrokenCase{"broken_missing_active.yml",
                   {"module 'left_hip01_joint (two_revolute_joints)'"},
                   {"missing key 'jointnames_active'", "'jointnames_actve'"}},
        BrokenCase{"broken_joint_in_two_modules.yml",
                   {"module 'left_knee_joint (knee)'", "line 8"},
                   {"joint 'Hip2'", "module 'left_hip01_joint (two_revolute_joints)' (line 2)"}},
        BrokenCase{"broken_independent_not_in_tree.yml",
                   {"module 'left_knee_joint (lambda_mechanism)'"},
                   {"independent joint 'LLKnee'", "not in jointnames_spanningtree"}},
        BrokenCase{"broken_active_not_in_tree.yml",
                   {"module 'left_knee_joint (lambda_mechanism)'"},
                   {"active joint 'LLKnee_Act2'", "not in jointnames_spanningtree"}},
        BrokenCase{"broken_duplicate_in_list.yml",
                   {"module 'left_knee_joint (lambda_mechanism)'"},
                   {"duplicate joint 'LLKnee_B11'", "line 9"}},
        BrokenCase{"broken_parallel_without_file_path.yml",
                   {"module 'left_ankle_joint (rh5_ankle)'"},
                   {"file_path is required for a parallel module of type 2SPRR+1U"}},
        BrokenCase{"broken_numerical_without_loops.yml",
                   {"module 'left_elbow_joint (lambda_mechanism)'"},
                   {"NUMERICAL module 'left_elbow_joint (lambda_mechanism)' has no loop_constraints"}},
        BrokenCase{"broken_axis_five_numbers.yml",
                   {"module 'left_elbow_joint (lambda_mechanism)'", "loop constraint 'ALElbowAct'",
                    "constraint axis 'loopTZ'"},
                   {"6 numbers", "found 5 numbers", "line 17"}},
        BrokenCase{"broken_axis_nan.yml",
                   {"module 'left_elbow_joint (lambda_mechanism)'", "constraint axis 'loopTY'"},
                   {"'.nan'", "not a finite number"}},
        BrokenCase{"broken_axis_zero.yml",
                   {"module 'left_elbow_joint (lambda_mechanism)'", "constraint axis 'loopTY'"},
                   {"'axis' is zero"}},
        BrokenCase{"broken_p_not_m.yml",
                   {"module 'left_knee_joint (lambda_mechanism)'"},
                   {"2 active joints for 1 independent joint (set redundant_actuation: true if intended)"}},
        BrokenCase{"broken_free_flyer_not_first.yml",
                   {"module 'floating_root_joint (free_flyer_joint)'"},
                   {"must be the first module"}},
        BrokenCase{"does_not_exist.yml", {}, {"file not found"}},
        BrokenCase{"broken_smurf_without_urdf.smurf", {"files"}, {"SMURF names no URDF"}, true},
        BrokenCase{"broken_smurf_without_submechanisms.smurf", {"files"}, {"SMURF names no submechanism file"}, true},
        BrokenCase{"does_not_exist.smurf", {}, {"file not found"}, true}));

/// Every prefix of a valid file, and the file with bytes overwritten, must either parse or raise
/// a ParseError: the loader must never crash or let another exception escape.
TEST(SubmechanismFile, DamagedInputNeverCrashes) {
  const std::string text = readText(modelPath(kHyper2 + "submechanisms.yml"));
  ASSERT_FALSE(text.empty());
  auto attempt = [](const std::string& yaml) {
    try {
      parseSubmechanismYaml(yaml, "damaged.yml");
    } catch (const ParseError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("damaged.yml: ", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ParseError: " << e.what();
    }
  };
  for (std::size_t n = 0; n < text.size(); n += 29) attempt(text.substr(0, n));
  std::mt19937 rng(7);
  const std::string alphabet = "-:[]{},'\"#&*!|> \n\t0.xR";
  std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1), pick(0, alphabet.size() - 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::string damaged = text;
    for (int k = 0; k < 3; ++k) damaged[pos(rng)] = alphabet[pick(rng)];
    attempt(damaged);
  }
}

}  // namespace
