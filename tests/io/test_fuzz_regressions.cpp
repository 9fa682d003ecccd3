// Inputs found by the libFuzzer targets (fuzz/, docs/fuzzing.md) that the loaders used to mishandle.
// The same inputs are kept in fuzz/regressions/<target>/ and replayed by scripts/fuzz.sh; here they
// run in the normal suite and check the clean, named error. Suites carry the prefix "io".

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/io/urdf.hpp"

namespace {

using namespace spindle;

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

/// The ParseError of loading `xml` as "fuzz.urdf"; fails the test if it loads or throws otherwise.
ParseError urdfError(const std::string& xml) {
  try {
    const Model m = loadUrdfString(xml, "fuzz.urdf");
    ADD_FAILURE() << "accepted (" << m.nbodies << " bodies)";
  } catch (const ParseError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a spindle::ParseError: " << e.what();
  }
  return ParseError("", "", "");
}

const char* kInertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";

// fuzz/regressions/urdf/overflowing_inertia.urdf: finite numbers whose product (mass times centre
// of mass) is infinite loaded as a model with an infinite first moment.
TEST(ioFuzzRegressions, OverflowingInertiaIsRejected) {
  const std::string xml = std::string(R"(<robot name="r"><link name="a"/><link name="b"><inertial>)") +
                          R"(<origin xyz="1e200 0 0"/><mass value="1e300"/>)" + kInertia +
                          R"(</inertial></link><joint name="j" type="continuous"><parent link="a"/>)"
                          R"(<child link="b"/><axis xyz="0 0 1"/></joint></robot>)";
  const ParseError e = urdfError(xml);
  EXPECT_EQ(e.file(), "fuzz.urdf");
  EXPECT_EQ(e.element(), "link 'b'");
  EXPECT_NE(std::string(e.reason()).find("not a finite spatial inertia"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.reason()).find("1e+300"), std::string::npos) << e.what();
}

// fuzz/regressions/urdf/overflowing_fixed_chain.urdf: two finite fixed-joint origins summing to
// infinity gave a body with an infinite placement.
TEST(ioFuzzRegressions, OverflowingFixedJointChainIsRejected) {
  const std::string xml =
      std::string(R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/><link name="d">)") +
      "<inertial><mass value=\"1\"/>" + kInertia + "</inertial></link>" +
      R"(<joint name="f1" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/></joint>)"
      R"(<joint name="f2" type="fixed"><parent link="b"/><child link="c"/><origin xyz="1e308 0 0"/></joint>)"
      R"(<joint name="j" type="continuous"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/></joint></robot>)";
  const ParseError e = urdfError(xml);
  EXPECT_EQ(e.file(), "fuzz.urdf");
  EXPECT_EQ(e.element(), "joint 'f2'");
  EXPECT_NE(std::string(e.reason()).find("not finite"), std::string::npos) << e.what();
}

// fuzz/regressions/urdf/deep_nesting_*.urdf: 20000 nested elements overflowed the stack in the
// number check (ASan stack-overflow) and took TinyXML tens of seconds (quadratic in the depth).
TEST(ioFuzzRegressions, DeepNestingIsRejectedQuickly) {
  const std::string head = R"(<robot name="r"><link name="a">)";
  for (const bool closed : {true, false}) {
    SCOPED_TRACE(closed ? "closed" : "unclosed");
    const std::string xml =
        head + "\n" + repeat("<x>", 20000) + (closed ? repeat("</x>", 20000) + "</link></robot>" : std::string());
    const auto start = std::chrono::steady_clock::now();
    const ParseError e = urdfError(xml);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 1.0);
    EXPECT_EQ(e.file(), "fuzz.urdf");
    EXPECT_EQ(e.element(), "line 2");
    EXPECT_NE(std::string(e.reason()).find("nested more than 64 levels"), std::string::npos) << e.what();
  }
}

TEST(ioFuzzRegressions, NestingCheckIgnoresCommentsCdataAndQuotedBrackets) {
  // Depth as TinyXML sees it: '<' inside comments, CDATA and attribute values opens nothing.
  const std::string noise = "<!-- <a><a><a> --><![CDATA[<b><b>]]><?pi <c>?>";
  const std::string xml = R"(<robot name="r">)" + repeat(noise, 100) +
                          R"(<link name="a&lt;b>"><visual><geometry><box size="1 1 1"/></geometry></visual></link>)" +
                          R"(<link name="q" note="<<<>"/><joint name="j" type="fixed"><parent link="a&lt;b>"/>)" +
                          R"(<child link="q"/></joint></robot>)";
  EXPECT_NO_THROW(loadUrdfString(xml, "fuzz.urdf"));
}

// fuzz/regressions/urdf/tinyxml_readname_truncated_utf8.urdf: a UTF-8 lead byte (0xF4) two bytes
// before the end of the text, inside a closing tag. TinyXML skips a whole sequence per lead byte and
// read past the end of the buffer (ASan heap-buffer-overflow in TiXmlBase::ReadName).
TEST(ioFuzzRegressions, TruncatedUtf8IsRejectedBeforeTinyXml) {
  const std::string xml = std::string(R"(<robot name="r"><link name="a"/>)") + "\n</robo\xF4>\n";
  const ParseError e = urdfError(xml);
  EXPECT_EQ(e.file(), "fuzz.urdf");
  EXPECT_EQ(e.element(), "line 2, byte " + std::to_string(xml.find('\xF4')));
  EXPECT_NE(std::string(e.reason()).find("not valid UTF-8 (byte 0xF4)"), std::string::npos) << e.what();
}

TEST(ioFuzzRegressions, IllFormedUtf8SequencesAreRejected) {
  // Each is ill-formed by RFC 3629: truncated, stray continuation, overlong, surrogate, > U+10FFFF.
  for (const std::string bad : {"\xC3", "\x80", "\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80",
                                "\xF5\x80\x80\x80", "\xE2\x82"}) {
    SCOPED_TRACE(::testing::PrintToString(bad));
    const std::string xml = R"(<robot name="r"><!-- )" + bad + R"( --><link name="a"/></robot>)";
    EXPECT_NE(std::string(urdfError(xml).reason()).find("not valid UTF-8"), std::string::npos);
  }
}

TEST(ioFuzzRegressions, WellFormedUtf8Loads) {
  // Two-, three- and four-byte characters in a comment and a link name (ü, €, U+1F916, U+10FFFF).
  const std::string xml =
      "<robot name=\"r\"><!-- Kniegelenk \xC3\xBC \xE2\x82\xAC \xF0\x9F\xA4\x96 \xF4\x8F\xBF\xBF -->"
      "<link name=\"h\xC3\xBC\x66te\"/></robot>";
  const Model m = loadUrdfString(xml, "fuzz.urdf");
  EXPECT_EQ(m.nbodies, 1);  // the root link only
}

// parseSmurfYaml is the from-text entry the SMURF fuzzer uses; it must agree with loadSmurf.
TEST(ioFuzzRegressions, SmurfFromTextMatchesTheFile) {
  const std::string dir = SPINDLE_MODELS_DIR "/dfki-hyrodyn/robot/leg/smurf/";
  const SmurfFile from_file = loadSmurf(dir + "leg.smurf");
  const SmurfFile from_text =
      parseSmurfYaml("modelname: RH5v2\nfiles:\n- ../urdf/leg.urdf\n- ../urdf/submechanisms.yml\n", dir + "x.smurf");
  EXPECT_EQ(from_text.model_name, from_file.model_name);
  EXPECT_EQ(from_text.urdf, from_file.urdf);
  EXPECT_EQ(from_text.submechanisms, from_file.submechanisms);
  EXPECT_EQ(from_text.path, dir + "x.smurf");
  try {
    parseSmurfYaml("files: [", dir + "x.smurf");
    ADD_FAILURE() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), dir + "x.smurf");
    EXPECT_NE(std::string(e.reason()).find("malformed YAML"), std::string::npos) << e.what();
  }
}

}  // namespace
