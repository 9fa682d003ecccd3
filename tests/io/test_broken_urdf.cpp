// The URDF loader on broken input: every file must be rejected with the documented exception
// type, and the message must name the file and the offending element. Nothing may crash.
// Test suites carry the prefix "io" so that `ctest -R io` selects them.

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "test_models.hpp"

namespace {

using namespace spindle;

enum class Kind { Parse, Model };

struct BrokenCase {
  const char* file;                  ///< under tests/data/urdf/
  Kind kind;                         ///< exact class of the exception
  std::vector<std::string> element;  ///< substrings of Error::element()
  std::vector<std::string> message;  ///< further substrings of what()
};

std::ostream& operator<<(std::ostream& os, const BrokenCase& c) { return os << c.file; }

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

/// Loads `path` (or `xml` as `path` when given) and checks the exception.
void expectRejected(const std::string& path, const BrokenCase& c, const std::string* xml = nullptr) {
  try {
    const Model m = xml ? loadUrdfString(*xml, path) : loadUrdf(path);
    ADD_FAILURE() << path << " was accepted (" << m.nbodies << " bodies, nv = " << m.nv << ")";
  } catch (const Error& e) {
    const std::string what = e.what();
    SCOPED_TRACE(what);
    if (c.kind == Kind::Parse) {
      EXPECT_NE(dynamic_cast<const ParseError*>(&e), nullptr) << "expected a ParseError";
    } else {
      EXPECT_NE(dynamic_cast<const ModelError*>(&e), nullptr) << "expected a ModelError";
    }
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << "the message must start with the file";
    for (const std::string& s : c.element) EXPECT_NE(e.element().find(s), std::string::npos) << "element lacks " << s;
    for (const std::string& s : c.message) EXPECT_NE(lower(what).find(lower(s)), std::string::npos) << "lacks " << s;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": not a spindle::Error: " << e.what();
  }
}

const std::vector<BrokenCase>& brokenFiles() {
  static const std::vector<BrokenCase> cases = {
      {"broken_malformed_xml.urdf", Kind::Parse, {"line "}, {"malformed XML"}},
      {"broken_no_robot.urdf", Kind::Parse, {"<robot>"}, {"no <robot>"}},
      {"broken_unknown_parent.urdf", Kind::Parse, {"joint 'shoulder'"}, {"parent link 'torso'", "not defined"}},
      {"broken_unknown_child.urdf", Kind::Parse, {"joint 'shoulder'"}, {"child link 'forearm'", "not defined"}},
      {"broken_cycle.urdf", Kind::Parse, {"link '"}, {"cycle"}},
      {"broken_two_roots.urdf", Kind::Parse, {"<robot>"}, {"2 root links", "'base'", "'stray'"}},
      {"broken_two_parents.urdf", Kind::Parse, {"joint 'right_bar'"}, {"'bar'", "'left_bar'"}},
      {"broken_zero_axis.urdf", Kind::Parse, {"joint 'shoulder'"}, {"zero <axis>"}},
      {"broken_negative_mass.urdf", Kind::Parse, {"link 'arm'"}, {"negative mass", "-2.5"}},
      {"broken_nan_origin.urdf", Kind::Parse, {"joint 'shoulder'", "origin", "xyz"}, {"'nan'", "not a finite number"}},
      {"broken_nan_inertia.urdf", Kind::Parse, {"link 'arm'", "inertia", "iyy"}, {"'NaN'", "not a finite number"}},
      {"broken_inf_limit.urdf", Kind::Parse, {"joint 'shoulder'", "limit", "upper"}, {"'inf'", "not a finite number"}},
      {"broken_not_a_number.urdf", Kind::Parse, {"link 'arm'", "mass"}, {"'1.5kg'", "not a number"}},
      {"broken_unknown_joint_type.urdf", Kind::Parse, {"joint 'shoulder'"}, {"unknown joint type 'spherical'"}},
      {"broken_duplicate_link.urdf", Kind::Parse, {"link 'arm'"}, {"defined twice"}},
      {"broken_duplicate_joint.urdf", Kind::Parse, {"joint 'shoulder'"}, {"defined twice"}},
      {"broken_planar.urdf", Kind::Model, {"joint 'table_slide'"}, {"planar"}},
      {"broken_lower_above_upper.urdf", Kind::Parse, {"joint 'elbow'"}, {"lower limit", "upper limit"}},
      {"broken_mimic_unknown.urdf", Kind::Parse, {"joint 'finger_joint'"}, {"'thumb_joint'", "not defined"}},
      {"broken_empty.urdf", Kind::Parse, {}, {"empty"}},
  };
  return cases;
}

class BrokenUrdfFile : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenUrdfFile, RejectedNamingFileAndElement) {
  expectRejected(test::dataPath(std::string("urdf/") + GetParam().file), GetParam());
}

// The same text through loadUrdfString: the source name takes the place of the file.
TEST_P(BrokenUrdfFile, RejectedFromAString) {
  std::ifstream in(test::dataPath(std::string("urdf/") + GetParam().file));
  ASSERT_TRUE(in.good());
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expectRejected("inline_" + std::string(GetParam().file), GetParam(), &xml);
}

std::string caseName(const ::testing::TestParamInfo<BrokenCase>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(io, BrokenUrdfFile, ::testing::ValuesIn(brokenFiles()), caseName);

TEST(ioBrokenUrdf, NonexistentFile) {
  const std::string path = test::dataPath("urdf/does_not_exist.urdf");
  expectRejected(path, {"", Kind::Parse, {}, {"cannot open"}});
}

TEST(ioBrokenUrdf, DirectoryInsteadOfFile) {
  const std::string path = test::dataPath("urdf");
  try {
    loadUrdf(path);
    ADD_FAILURE() << "a directory was accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
  }
}

// ---------------------------------------------------------------------------------------------
// Further mistakes, inline. urdfdom rejects several of these itself (printing to its console);
// the loader must still name the element.

const char* kHeader = "<?xml version=\"1.0\"?>\n<robot name=\"inline\">\n  <link name=\"base\"/>\n";
const char* kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
    "izz=\"0.01\"/></inertial>";

std::string robotWith(const std::string& arm_link, const std::string& joint) {
  return std::string(kHeader) + "  " + arm_link + "\n  " + joint + "\n</robot>\n";
}
std::string armLink() { return std::string("<link name=\"arm\">") + kInertial + "</link>"; }
std::string revolute(const std::string& inner) {
  return "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>" + inner + "</joint>";
}
const char* kLimit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>";

struct InlineCase {
  const char* name;
  std::string xml;
  Kind kind;
  std::vector<std::string> element;
  std::vector<std::string> message;
};

std::ostream& operator<<(std::ostream& os, const InlineCase& c) { return os << c.name; }

const std::vector<InlineCase>& inlineCases() {
  static const std::vector<InlineCase> cases = {
      {"revolute_without_limit",
       robotWith(armLink(), revolute("<axis xyz=\"0 0 1\"/>")),
       Kind::Parse,
       {"joint 'shoulder'"},
       {"limit"}},
      {"limit_without_effort",
       robotWith(armLink(), revolute("<limit lower=\"0\" upper=\"1\" velocity=\"1\"/>")),
       Kind::Parse,
       {"joint 'shoulder'"},
       {"effort"}},
      {"axis_with_two_numbers",
       robotWith(armLink(), revolute(std::string("<axis xyz=\"0 1\"/>") + kLimit)),
       Kind::Parse,
       {"joint 'shoulder'", "axis"},
       {"3 numbers"}},
      {"origin_with_four_numbers",
       robotWith(armLink(), revolute(std::string("<origin xyz=\"0 0 1\" rpy=\"0 0 0 1\"/>") + kLimit)),
       Kind::Parse,
       {"joint 'shoulder'", "origin", "rpy"},
       {"3 numbers"}},
      {"mass_without_value",
       robotWith("<link name=\"arm\"><inertial><mass/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
                 "izz=\"1\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'"},
       {"mass"}},
      {"inertia_without_izz",
       robotWith("<link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                 "iyz=\"0\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'"},
       {"izz"}},
      // urdfdom drops such an inertial silently (mass and inertia zero) unless the loader objects.
      {"inertial_without_mass",
       robotWith("<link name=\"arm\"><inertial><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
                 "izz=\"1\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'"},
       {"<mass"}},
      {"inertial_without_inertia",
       robotWith("<link name=\"arm\"><inertial><mass value=\"2\"/></inertial></link>", revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'"},
       {"<inertia>"}},
      {"mass_value_empty",
       robotWith("<link name=\"arm\"><inertial><mass value=\"\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                 "iyz=\"0\" izz=\"1\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'", "mass"},
       {"1 number, found 0"}},
      {"inertial_origin_with_two_numbers",
       robotWith("<link name=\"arm\"><inertial><origin xyz=\"0 0.1\"/><mass value=\"2\"/><inertia ixx=\"1\" "
                 "ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'", "origin", "xyz"},
       {"3 numbers, found 2"}},
      {"damping_with_two_numbers",
       robotWith(armLink(), revolute(std::string(kLimit) + "<dynamics damping=\"1 2\"/>")),
       Kind::Parse,
       {"joint 'shoulder'", "dynamics", "damping"},
       {"1 number, found 2"}},
      {"continuous_limit_without_velocity",
       robotWith(armLink(),
                 "<joint name=\"wheel\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/>"
                 "<limit effort=\"1\"/></joint>"),
       Kind::Parse,
       {"joint 'wheel'"},
       {"velocity"}},
      {"mimic_without_joint",
       robotWith(armLink(), revolute(std::string(kLimit) + "<mimic multiplier=\"2\"/>")),
       Kind::Parse,
       {"joint 'shoulder'"},
       {"<mimic>"}},
      {"mimic_of_itself",
       robotWith(armLink(), revolute(std::string(kLimit) + "<mimic joint=\"shoulder\"/>")),
       Kind::Parse,
       {"joint 'shoulder'"},
       {"itself"}},
      {"joint_without_name",
       robotWith(armLink(), "<joint type=\"fixed\"><parent link=\"base\"/><child link=\"arm\"/></joint>"),
       Kind::Parse,
       {"<joint>", "line"},
       {"no name"}},
      {"link_without_name", robotWith("<link/>", ""), Kind::Parse, {"<link>", "line"}, {"no name"}},
      {"joint_without_child",
       robotWith(armLink(), "<joint name=\"shoulder\" type=\"fixed\"><parent link=\"base\"/></joint>"),
       Kind::Parse,
       {"joint 'shoulder'"},
       {"<child"}},
      {"joint_onto_itself",
       robotWith(armLink(), "<joint name=\"loop\" type=\"fixed\"><parent link=\"arm\"/><child link=\"arm\"/></joint>"),
       Kind::Parse,
       {"joint 'loop'"},
       {"itself"}},
      {"no_links", "<robot name=\"empty\"></robot>", Kind::Parse, {"<robot>"}, {"no <link>"}},
      {"not_xml", "this is not a URDF", Kind::Parse, {}, {"XML"}},
      {"inf_in_mass",
       robotWith("<link name=\"arm\"><inertial><mass value=\"-inf\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                 "iyz=\"0\" izz=\"1\"/></inertial></link>",
                 revolute(kLimit)),
       Kind::Parse,
       {"link 'arm'"},
       {"'-inf'"}},
      {"nan_in_axis",
       robotWith(armLink(), revolute(std::string("<axis xyz=\"0 nan 1\"/>") + kLimit)),
       Kind::Parse,
       {"joint 'shoulder'", "axis"},
       {"'nan'"}},
      {"nan_in_mimic_multiplier",
       std::string(kHeader) + armLink() + "<link name=\"hand\">" + kInertial + "</link>" + revolute(kLimit) +
           "<joint name=\"wrist\" type=\"revolute\"><parent link=\"arm\"/><child link=\"hand\"/>" + kLimit +
           "<mimic joint=\"shoulder\" multiplier=\"nan\"/></joint></robot>",
       Kind::Parse,
       {"joint 'wrist'", "mimic"},
       {"'nan'"}},
      {"planar_below_fixed",
       std::string(kHeader) + armLink() + "<link name=\"hand\">" + kInertial + "</link>" +
           "<joint name=\"weld\" type=\"fixed\"><parent link=\"base\"/><child link=\"arm\"/></joint>" +
           "<joint name=\"slide\" type=\"planar\"><parent link=\"arm\"/><child link=\"hand\"/></joint></robot>",
       Kind::Model,
       {"joint 'slide'"},
       {"planar"}},
  };
  return cases;
}

class InlineMistake : public ::testing::TestWithParam<InlineCase> {};

TEST_P(InlineMistake, RejectedNamingTheElement) {
  const InlineCase& c = GetParam();
  expectRejected(std::string(c.name) + ".urdf", {c.name, c.kind, c.element, c.message}, &c.xml);
}

INSTANTIATE_TEST_SUITE_P(io, InlineMistake, ::testing::ValuesIn(inlineCases()),
                         [](const ::testing::TestParamInfo<InlineCase>& info) { return std::string(info.param.name); });

// Degenerate but valid input must load, not be mistaken for an error.
TEST(ioBrokenUrdf, SingleLinkRobotLoads) {
  const Model m = loadUrdfString("<robot name=\"one\"><link name=\"only\"/></robot>", "one.urdf");
  EXPECT_EQ(m.nbodies, 1);
  EXPECT_EQ(m.nv, 0);
  ASSERT_EQ(m.frames.size(), 1u);
  EXPECT_EQ(m.frames[0].name, "only");
}

}  // namespace
