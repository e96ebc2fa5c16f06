// @brief Bad layers and bad PTF settings give clear messages (never a hang or a crash).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "image_metrics.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/wifi_layers.hpp"

using namespace wifixr;

namespace {
ptf::WifiLayers small_layers(int networks) {
  std::vector<ptf::AnalyticNetwork> nets;
  for (int i = 0; i < networks; ++i)
    nets.push_back({"net" + std::to_string(i), 1 + i, {1, 1, 1}, {{{float(i) * 5.0f, 0.0f}, -25.0f, 2.5f}}});
  return ptf::make_analytic_layers(nets, {-50, -50}, {50, 50}, 5.0f);
}
bool mentions(const Status& s, const std::string& what) {
  return !s.ok() && s.error().message().find(what) != std::string::npos;
}
}  // namespace

TEST(PtfValidation, GoodSettingsPass) {
  const auto l = small_layers(2);
  EXPECT_TRUE(ptf::validate_layers(l).ok());
  const auto p = ptf::default_params(l);
  const auto s = ptf::validate_params(p, l);
  EXPECT_TRUE(s.ok()) << s.error().message();
}

TEST(PtfValidation, IsoOutsideTheDataRange) {
  const auto l = small_layers(2);
  auto p = ptf::default_params(l);
  p.iso_dbm = -10.0f;  // stronger than any network anywhere in the box
  const auto s = ptf::validate_params(p, l);
  EXPECT_TRUE(mentions(s, "outside the data range")) << (s.ok() ? "ok" : s.error().message());
  EXPECT_TRUE(mentions(s, "iso_dbm"));
  p.iso_dbm = -500.0f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "outside the data range"));
}

TEST(PtfValidation, ZeroOrTinyStep) {
  const auto l = small_layers(1);
  auto p = ptf::default_params(l);
  p.step_m = 0.0f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "step must be > 0"));
  p.step_m = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "step"));
  p.step_m = 1e-6f;
  p.refine_step_m = 1e-6f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "too small"));
  p.step_m = 1.0f;
  p.refine_step_m = 2.0f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "refinement step"));
}

TEST(PtfValidation, MoreNetworksThanSupported) {
  const auto l = small_layers(9);
  EXPECT_TRUE(mentions(ptf::validate_layers(l), "at most 8"));
  auto ok = small_layers(2);
  auto p = ptf::default_params(ok);
  p.network_count = 3;
  EXPECT_TRUE(mentions(ptf::validate_params(p, ok), "networks requested"));
}

TEST(PtfValidation, GridThatDoesNotCoverTheScene) {
  const auto l = small_layers(1);  // [-50, 50]²
  EXPECT_TRUE(ptf::check_covers(l, {-50, -50}, {50, 50}).ok());
  const auto s = ptf::check_covers(l, {-500, -500}, {500, 500});
  EXPECT_TRUE(mentions(s, "does not cover the scene"));
}

TEST(PtfValidation, NonFiniteValuesAndBadGrids) {
  auto l = small_layers(1);
  l.networks[0].values_dbm[7] = std::nanf("");
  EXPECT_TRUE(mentions(ptf::validate_layers(l), "not finite"));
  l = small_layers(1);
  l.networks[0].values_dbm.pop_back();
  EXPECT_TRUE(mentions(ptf::validate_layers(l), "values, grid needs"));
  l = small_layers(1);
  l.cell_m = 0.0f;
  EXPECT_TRUE(mentions(ptf::validate_layers(l), "cell size"));
  l = small_layers(1);
  l.networks[0].confidence.assign(l.networks[0].values_dbm.size(), 1.5f);
  EXPECT_TRUE(mentions(ptf::validate_layers(l), "confidence"));
}

TEST(PtfValidation, BoxFalloffWidth) {
  const auto l = small_layers(1);
  auto p = ptf::default_params(l);
  p.box_top_m = p.box_bottom_m;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "box top"));
  p = ptf::default_params(l);
  p.falloff_db_per_m = 0.0f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "fall-off"));
  p = ptf::default_params(l);
  p.iso_width_db = -1.0f;
  EXPECT_TRUE(mentions(ptf::validate_params(p, l), "half-width"));
}
