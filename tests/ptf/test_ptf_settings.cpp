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

TEST(PtfSettings, WrittenSettingsApplyBackExactly) {
  ptf::PtfParams p;
  p.iso_dbm = -61.3f;
  p.base_opacity = 0.7f;
  p.silhouette_on = 1;
  p.network_b = 3;
  p.analytic_mode = std::int32_t(ptf::AnalyticMode::kNotStrongest);
  const std::string text = ptf::settings_json(p);
  EXPECT_NE(text.find("\"base_opacity\":0.7,"), std::string::npos) << "shortest exact decimals: " << text;
  EXPECT_NE(text.find("\"analytic\":\"not-strongest\""), std::string::npos) << text;
  ptf::PtfParams back;  // other values everywhere the text has a key
  back.iso_dbm = 0.0f;
  back.base_opacity = 0.1f;
  back.network_b = 0;
  ASSERT_TRUE(ptf::apply_settings_json(back, text, "test").ok());
  EXPECT_EQ(back.iso_dbm, -61.3f);
  EXPECT_EQ(back.base_opacity, 0.7f);
  EXPECT_EQ(back.silhouette_on, 1);
  EXPECT_EQ(back.network_b, 3);
  EXPECT_EQ(back.analytic_mode, std::int32_t(ptf::AnalyticMode::kNotStrongest));
  EXPECT_EQ(ptf::settings_json(back), text);
}
