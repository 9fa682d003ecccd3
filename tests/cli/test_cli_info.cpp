// `spindle info`.

#include <gtest/gtest.h>

#include "cli_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"

namespace spindle::test {
namespace {

TEST(CliInfo, KukaTextShowsDofJointsAndNoWarnings) {
  const CliResult r = runCli({"info", kukaUrdf()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("kuka_iiwa"), std::string::npos);
  EXPECT_NE(r.out.find("nq = 7, nv = 7"), std::string::npos) << r.out;
  for (int k = 1; k <= 7; ++k) EXPECT_NE(r.out.find("kuka_lbr_l_joint_" + std::to_string(k)), std::string::npos) << k;
  EXPECT_NE(r.out.find("warnings: none"), std::string::npos);
}

TEST(CliInfo, Rh5LegTextListsEveryJointOfTheModel) {
  const Model m = loadUrdf(rh5LegUrdf());
  const CliResult r = runCli({"info", rh5LegUrdf()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("nq = 18, nv = 18"), std::string::npos) << r.out;
  for (int i = 1; i < m.nbodies; ++i) EXPECT_NE(r.out.find(m.joint_name[i]), std::string::npos) << m.joint_name[i];
}

TEST(CliInfo, JsonMatchesTheLoadedModel) {
  const Model m = loadUrdf(kukaUrdf());
  const CliResult r = runCli({"info", kukaUrdf(), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const JsonValue v = parseJson(r.out);
  EXPECT_EQ(v["name"].str(), m.name);
  EXPECT_EQ(v["nq"].num(), m.nq);
  EXPECT_EQ(v["nv"].num(), m.nv);
  EXPECT_EQ(v["bodies"].num(), m.nbodies);
  EXPECT_EQ(v["movable_joints"].num(), m.nbodies - 1);
  EXPECT_EQ(v["mass"].num(), m.mass());
  EXPECT_EQ(v["frames"].num(), static_cast<double>(m.frames.size()));
  EXPECT_TRUE(v["mimics"].array.empty());
  EXPECT_TRUE(v["warnings"].array.empty());
  ASSERT_EQ(v["joints"].array.size(), static_cast<std::size_t>(m.nbodies - 1));
  for (int i = 1; i < m.nbodies; ++i) {
    const JsonValue& j = v["joints"][static_cast<std::size_t>(i - 1)];
    EXPECT_EQ(j["name"].str(), m.joint_name[i]);
    EXPECT_EQ(j["type"].str(), "revolute");
    EXPECT_EQ(j["parent"].str(), m.body_name[m.parent[i]]);
    EXPECT_EQ(j["child"].str(), m.body_name[i]);
    EXPECT_EQ(j["axis"].numbers(), (std::vector<double>{m.axis[i].x(), m.axis[i].y(), m.axis[i].z()}));
    EXPECT_EQ(j["limits"]["lower"].num(), m.limits[i].lower);
    EXPECT_EQ(j["limits"]["upper"].num(), m.limits[i].upper);
    EXPECT_EQ(j["limits"]["velocity"].num(), m.limits[i].velocity);
    EXPECT_EQ(j["limits"]["effort"].num(), m.limits[i].effort);
  }
}

TEST(CliInfo, FloatingBaseAddsAFreeFlyerWithoutAxisOrLimits) {
  const CliResult r = runCli({"info", kukaUrdf(), "--floating-base", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const JsonValue v = parseJson(r.out);
  EXPECT_TRUE(v["floating_base"].boolean);
  EXPECT_EQ(v["nq"].num(), 14);
  EXPECT_EQ(v["nv"].num(), 13);
  const JsonValue& ff = v["joints"][0];
  EXPECT_EQ(ff["type"].str(), "floating");
  EXPECT_TRUE(ff["axis"].isNull());
  EXPECT_TRUE(ff["limits"].isNull());
}

TEST(CliInfo, ReportsLoaderWarnings) {
  const CliResult text = runCli({"info", hyrodynLegUrdf()});
  ASSERT_EQ(text.status, 0) << text.err;  // info describes; only check fails on warnings
  EXPECT_NE(text.out.find("LLAnkle_E11_Link"), std::string::npos) << text.out;

  const JsonValue v = parseJson(runCli({"info", hyrodynLegUrdf(), "--json"}).out);
  const Model m = loadUrdf(hyrodynLegUrdf());
  ASSERT_EQ(v["warnings"].array.size(), m.warnings.size());
  for (std::size_t k = 0; k < m.warnings.size(); ++k) EXPECT_EQ(v["warnings"][k].str(), m.warnings[k]);
}

}  // namespace
}  // namespace spindle::test
