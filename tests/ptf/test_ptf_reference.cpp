// @brief CPU-reference PTF maths at known inputs: silhouette, specular, intersection, analytic PTFs.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "ptf/ptf_reference.hpp"

using namespace wifixr;
using ptf::PtfParams;
using ptf::PtfSample;

namespace {

// Three networks on channels 1, 6, 6; lit head-on so diffuse = 1 and colours come out exactly.
PtfParams three_networks() {
  PtfParams p;
  p.network_count = 3;
  const int ch[3] = {1, 6, 6};
  const glm::vec4 col[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  for (int i = 0; i < 3; ++i) p.networks[i] = {col[i], 1, ch[i], 0, 0};
  p.iso_dbm = -70.0f;
  p.iso_width_db = 2.0f;
  p.base_opacity = 0.5f;
  p.light_dir_enu = {0, 0, 1, 0.25f};
  return p;
}

// A sample looking straight down at flat surfaces (gradient (0, 0, −k)): normal faces up, to the light.
PtfSample flat_sample(const PtfParams& p, std::initializer_list<float> values) {
  PtfSample s;
  s.view_dir = {0, 0, -1};
  s.light_dir = {0, 0, 1};
  int i = 0;
  for (float v : values) {
    s.value_dbm[i] = v;
    s.ground_dbm[i] = v;
    s.gradient[i] = {0, 0, -p.falloff_db_per_m};
    s.confidence[i] = 1.0f;
    ++i;
  }
  return s;
}

glm::vec3 dir_at_angle_from_up(float deg) {
  const float r = glm::radians(deg);
  return {std::sin(r), 0.0f, std::cos(r)};
}

}  // namespace

TEST(PtfSilhouette, FaceOnGrazingAndBandEdges) {
  PtfParams p;
  p.silhouette_band_bottom = 0.3f;
  p.silhouette_band_top = 0.9f;
  p.silhouette_alpha_min = 0.1f;
  p.silhouette_alpha_max = 0.7f;
  p.silhouette_term = 0.5f;
  const glm::vec3 n(0, 0, 1);
  float mu = -1.0f;
  // Face-on: mu = 0, below the band → alpha_min, no colour.
  glm::vec2 t = ptf::silhouette_terms(p, {0, 0, -1}, n, &mu);
  EXPECT_FLOAT_EQ(mu, 0.0f);
  EXPECT_NEAR(t.x, 0.1f, 1e-6f);
  EXPECT_NEAR(t.y, 0.0f, 1e-6f);
  // Grazing: mu = 1, above the band → alpha_max, full colour term.
  t = ptf::silhouette_terms(p, {1, 0, 0}, n, &mu);
  EXPECT_NEAR(mu, 1.0f, 1e-6f);
  EXPECT_NEAR(t.x, 0.7f, 1e-6f);
  EXPECT_NEAR(t.y, 0.5f, 1e-6f);
  // Band bottom (|v.n| = 0.7): still alpha_min; band top (|v.n| = 0.1): alpha_max.
  const auto view_with_dot = [](float d) { return glm::vec3(std::sqrt(1 - d * d), 0.0f, -d); };
  t = ptf::silhouette_terms(p, view_with_dot(0.7f), n, &mu);
  EXPECT_NEAR(mu, 0.3f, 1e-5f);
  EXPECT_NEAR(t.x, 0.1f, 1e-4f);
  t = ptf::silhouette_terms(p, view_with_dot(0.1f), n, &mu);
  EXPECT_NEAR(t.x, 0.7f, 1e-4f);
  EXPECT_NEAR(t.y, 0.5f, 1e-4f);
  // Middle of the band maps linearly: mu = 0.6 → halfway.
  t = ptf::silhouette_terms(p, view_with_dot(0.4f), n, &mu);
  EXPECT_NEAR(t.x, 0.4f, 1e-4f);
  EXPECT_NEAR(t.y, 0.25f, 1e-4f);
  // Two-sided: viewing from below gives the same term.
  EXPECT_NEAR(ptf::silhouette_terms(p, -view_with_dot(0.4f), n).x, 0.4f, 1e-4f);
}

TEST(PtfSilhouette, AddsOpacityToTheSurfaceSample) {
  PtfParams p = three_networks();
  p.network_count = 1;
  p.silhouette_on = 1;
  p.silhouette_alpha_min = 0.0f;
  p.silhouette_alpha_max = 0.4f;
  PtfSample s = flat_sample(p, {-70.0f});
  s.view_dir = {1, 0, 0};  // grazing
  const auto o = ptf::evaluate(p, s);
  EXPECT_NEAR(o.opacity, 0.5f + 0.4f, 1e-5f);
  s.view_dir = {0, 0, -1};  // face-on
  EXPECT_NEAR(ptf::evaluate(p, s).opacity, 0.5f, 1e-5f);
}

TEST(PtfSpecular, KnownLightNormalPairs) {
  PtfParams p;
  p.specular_shininess = 8.0f;
  const glm::vec3 n(0, 0, 1);
  EXPECT_NEAR(ptf::specular_term(p, n, n), 1.0f, 1e-6f);  // light along the normal
  EXPECT_NEAR(ptf::specular_term(p, dir_at_angle_from_up(60), n), std::pow(0.5f, 8.0f),
              1e-6f);                                                            // 60°: cos = 0.5
  EXPECT_NEAR(ptf::specular_term(p, dir_at_angle_from_up(90), n), 0.0f, 1e-6f);  // grazing light
  EXPECT_EQ(ptf::specular_term(p, -n, n), 0.0f);                                 // light from behind
  // In the PTF: opacity += spec · mu_spec at the band centre.
  PtfParams q = three_networks();
  q.network_count = 1;
  q.specular_on = 1;
  q.specular_term = 0.3f;
  q.specular_shininess = 8.0f;
  const auto o = ptf::evaluate(q, flat_sample(q, {-70.0f}));
  EXPECT_NEAR(o.opacity, 0.5f + 0.3f, 1e-5f);
}

TEST(PtfIntersection, OneTwoThreeNetworksInBand) {
  PtfParams p = three_networks();
  p.intersection_on = 1;
  p.intersection_opacity = 0.8f;
  float w = 0.0f;
  // One in band (others far outside): no intersection, network colour.
  auto s = flat_sample(p, {-70.0f, -50.0f, -90.0f});
  EXPECT_FALSE(ptf::intersection_hit(p, s, &w));
  auto o = ptf::evaluate(p, s);
  EXPECT_NEAR(o.color.r, 1.0f, 1e-5f);
  EXPECT_NEAR(o.opacity, 0.5f, 1e-5f);
  // Two in band: intersection colour, opacity scaled by the weaker band weight (−71 → 0.5).
  s = flat_sample(p, {-70.0f, -71.0f, -90.0f});
  EXPECT_TRUE(ptf::intersection_hit(p, s, &w));
  EXPECT_NEAR(w, 0.5f, 1e-5f);
  o = ptf::evaluate(p, s);
  EXPECT_EQ(o.color, glm::vec3(p.intersection_color));
  EXPECT_NEAR(o.opacity, 0.4f, 1e-5f);
  // Three in band: still an intersection; the best pair sets the weight.
  s = flat_sample(p, {-70.0f, -70.5f, -69.0f});
  EXPECT_TRUE(ptf::intersection_hit(p, s, &w));
  EXPECT_NEAR(w, 0.75f, 1e-5f);
  // Disabling one of two networks removes the intersection.
  p.networks[1].enabled = 0;
  EXPECT_FALSE(ptf::intersection_hit(p, flat_sample(p, {-70.0f, -71.0f, -90.0f})));
}

TEST(PtfIntersection, SameChannelOnlyCountsCoChannelNetworks) {
  PtfParams p = three_networks();  // channels 1, 6, 6
  p.intersection_on = 1;
  p.intersection_same_channel = 1;
  EXPECT_FALSE(ptf::intersection_hit(p, flat_sample(p, {-70.0f, -70.0f, -90.0f})));  // ch 1 + ch 6
  EXPECT_TRUE(ptf::intersection_hit(p, flat_sample(p, {-90.0f, -70.0f, -70.0f})));   // ch 6 + ch 6
  EXPECT_TRUE(ptf::intersection_hit(p, flat_sample(p, {-70.0f, -70.0f, -70.0f})));
}

TEST(PtfAnalytic, ThresholdHighlight) {
  PtfParams p = three_networks();
  p.network_count = 2;
  p.analytic_mode = int(ptf::AnalyticMode::kThreshold);
  p.threshold_dbm = -60.0f;
  auto s = flat_sample(p, {-70.0f, -90.0f});
  s.ground_dbm[0] = -55.0f;  // strong beneath the surface
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(p.color_above));
  s.ground_dbm[0] = -65.0f;
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(p.color_below));
}

TEST(PtfAnalytic, StrongestNetworkColoursTheRegion) {
  PtfParams p = three_networks();
  p.network_count = 2;
  p.analytic_mode = int(ptf::AnalyticMode::kStrongest);
  auto s = flat_sample(p, {-90.0f, -70.0f});  // only network 1's band here ...
  s.ground_dbm[0] = -50.0f;                   // ... but network 0 is stronger on the ground
  s.ground_dbm[1] = -60.0f;
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(1, 0, 0));
  s.ground_dbm[0] = -65.0f;
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(0, 1, 0));
}

TEST(PtfAnalytic, NotTheStrongestIsShadedRed) {
  PtfParams p = three_networks();
  p.network_count = 2;
  p.analytic_mode = int(ptf::AnalyticMode::kNotStrongest);
  p.color_above = {1, 0, 0, 1};
  auto s = flat_sample(p, {-90.0f, -70.0f});
  s.ground_dbm[0] = -50.0f;
  s.ground_dbm[1] = -60.0f;
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(1, 0, 0));  // network 1 is not the strongest
  s.ground_dbm[0] = -65.0f;
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(0, 1, 0));  // it is: its own colour
}

TEST(PtfAnalytic, MaskByPolygonAndByConfidence) {
  PtfParams p = three_networks();
  p.network_count = 2;
  p.mask_mode = int(ptf::MaskMode::kPolygon);
  p.mask_vertex_count = 4;
  p.mask_polygon_enu_m[0] = {0, 0, 10, 0};
  p.mask_polygon_enu_m[1] = {10, 10, 0, 10};
  EXPECT_TRUE(ptf::inside_mask_polygon(p, 5, 5));
  EXPECT_FALSE(ptf::inside_mask_polygon(p, 15, 5));
  auto s = flat_sample(p, {-70.0f, -90.0f});
  s.mask = 1.0f;
  EXPECT_NEAR(ptf::evaluate(p, s).opacity, 0.5f, 1e-5f);
  s.mask = 0.0f;
  EXPECT_EQ(ptf::evaluate(p, s).opacity, 0.0f);  // hidden outside
  p.mask_action = int(ptf::MaskAction::kGrey);
  const auto grey = ptf::evaluate(p, s);
  EXPECT_NEAR(grey.opacity, 0.25f, 1e-5f);
  EXPECT_NEAR(grey.color.r, grey.color.g, 1e-6f);
  EXPECT_NEAR(grey.color.g, grey.color.b, 1e-6f);
  // Confidence: network 0 at 0.2 is below the 0.5 threshold → hidden; network 1 at 0.9 shows.
  p.mask_mode = int(ptf::MaskMode::kConfidence);
  p.mask_action = int(ptf::MaskAction::kHide);
  s = flat_sample(p, {-70.0f, -70.0f});
  s.confidence[0] = 0.2f;
  s.confidence[1] = 0.9f;
  const auto o = ptf::evaluate(p, s);
  EXPECT_NEAR(o.opacity, 0.5f, 1e-5f);
  EXPECT_EQ(o.color, glm::vec3(0, 1, 0));
}

TEST(PtfAnalytic, DifferenceOfTwoNetworks) {
  PtfParams p = three_networks();
  p.network_count = 2;
  p.analytic_mode = int(ptf::AnalyticMode::kDifference);
  p.network_a = 0;
  p.network_b = 1;
  p.difference_range_db = 20.0f;
  auto s = flat_sample(p, {-70.0f, -70.0f});
  s.ground_dbm[0] = -50.0f;
  s.ground_dbm[1] = -70.0f;  // a stronger by the full range
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(p.color_above));
  s.ground_dbm[1] = -30.0f;  // b stronger
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(p.color_below));
  s.ground_dbm[1] = -50.0f;  // equal: white
  EXPECT_EQ(ptf::evaluate(p, s).color, glm::vec3(1.0f));
  // Only network a's surface is drawn.
  auto only_b = flat_sample(p, {-90.0f, -70.0f});
  EXPECT_EQ(ptf::evaluate(p, only_b).opacity, 0.0f);
}

TEST(PtfBase, ThinBandOpacityAndDiffuse) {
  PtfParams p = three_networks();
  p.network_count = 1;
  EXPECT_NEAR(ptf::evaluate(p, flat_sample(p, {-70.0f})).opacity, 0.5f, 1e-6f);   // band centre
  EXPECT_NEAR(ptf::evaluate(p, flat_sample(p, {-71.0f})).opacity, 0.25f, 1e-6f);  // halfway to the edge
  EXPECT_EQ(ptf::evaluate(p, flat_sample(p, {-72.5f})).opacity, 0.0f);            // outside
  // Light at 60° from the normal: diffuse = ambient + (1 − ambient) · 0.5.
  auto s = flat_sample(p, {-70.0f});
  s.light_dir = dir_at_angle_from_up(60);
  EXPECT_NEAR(ptf::evaluate(p, s).color.r, 0.25f + 0.75f * 0.5f, 1e-5f);
}

TEST(PtfSample, FieldFallsOffWithHeightAndGradientZIsMinusK) {
  ptf::WifiLayers l;
  l.nx = l.ny = 3;
  l.cell_m = 10.0f;
  l.origin_enu_m = {0, 0};
  l.networks.push_back({"ramp", 1, {1, 1, 1}, {}, {}});
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      l.networks[0].values_dbm.push_back(-80.0f + 2.0f * float(i));  // 0.2 dB/m east
  PtfParams p;
  p.network_count = 1;
  p.falloff_db_per_m = 1.5f;
  const auto s = ptf::make_sample(p, l, {5.0f, 5.0f, 4.0f}, {5.0f, -50.0f, 4.0f}, {0, 0, 1});
  EXPECT_NEAR(s.ground_dbm[0], -79.0f, 1e-5f);
  EXPECT_NEAR(s.value_dbm[0], -79.0f - 1.5f * 4.0f, 1e-5f);
  EXPECT_NEAR(s.gradient[0].x, 0.2f, 1e-5f);
  EXPECT_NEAR(s.gradient[0].y, 0.0f, 1e-5f);
  EXPECT_EQ(s.gradient[0].z, -1.5f);
  EXPECT_NEAR(glm::length(s.view_dir), 1.0f, 1e-6f);
}
