// @brief PTF settings from the manifest's JSON object and command-line lists: applied, or refused by name.
#include <gtest/gtest.h>

#include "ptf/ptf_settings.hpp"

using namespace wifixr;

TEST(PtfSettings, JsonSettingsApply) {
  ptf::PtfParams p;
  const auto s = ptf::apply_settings_json(
      p,
      R"({"iso_dbm": -65, "iso_width_db": 2.5, "silhouette": true, "same_channel": true, "analytic": "strongest",
             "network_b": 3, "box_top_m": 90})",
      "scene.json: ptf");
  ASSERT_TRUE(s.ok()) << s.error().message();
  EXPECT_EQ(p.iso_dbm, -65.0f);
  EXPECT_EQ(p.iso_width_db, 2.5f);
  EXPECT_EQ(p.silhouette_on, 1);
  EXPECT_EQ(p.intersection_same_channel, 1);
  EXPECT_EQ(p.analytic_mode, int(ptf::AnalyticMode::kStrongest));
  EXPECT_EQ(p.network_b, 3);
  EXPECT_EQ(p.box_top_m, 90.0f);
  EXPECT_TRUE(ptf::apply_settings_json(p, "{}", "x").ok());
}

TEST(PtfSettings, JsonErrorsNameTheKey) {
  ptf::PtfParams p;
  auto s = ptf::apply_settings_json(p, R"({"iso_dmb": -65})", "scene.json: ptf");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().where, "scene.json: ptf.iso_dmb");
  EXPECT_NE(s.error().reason.find("unknown"), std::string::npos);
  s = ptf::apply_settings_json(p, R"({"iso_dbm": "loud"})", "scene.json: ptf");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().reason.find("expected a number"), std::string::npos);
  s = ptf::apply_settings_json(p, R"({"specular": 1})", "p");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().reason.find("true or false"), std::string::npos);
  EXPECT_FALSE(ptf::apply_settings_json(p, R"({"analytic": "rainbow"})", "p").ok());
  EXPECT_FALSE(ptf::apply_settings_json(p, "[1, 2]", "p").ok());
  EXPECT_FALSE(ptf::apply_settings_json(p, "{not json", "p").ok());
  EXPECT_EQ(p.iso_dbm, -70.0f) << "a refused setting must not be half-applied";
}

TEST(PtfSettings, PtfList) {
  ptf::PtfParams p;
  ASSERT_TRUE(ptf::apply_ptf_list(p, "specular,silhouette").ok());
  EXPECT_EQ(p.specular_on, 1);
  EXPECT_EQ(p.silhouette_on, 1);
  EXPECT_EQ(p.intersection_on, 0);
  ASSERT_TRUE(ptf::apply_ptf_list(p, "base").ok());
  EXPECT_EQ(p.specular_on + p.silhouette_on + p.intersection_on, 0);
  ASSERT_TRUE(ptf::apply_ptf_list(p, "all").ok());
  EXPECT_EQ(p.specular_on + p.silhouette_on + p.intersection_on, 3);
  EXPECT_FALSE(ptf::apply_ptf_list(p, "base,glow").ok());
}
