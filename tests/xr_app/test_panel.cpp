// @brief Panel logic without a GPU: pointer geometry, PanelUi driven by synthetic ImGui mouse
// events (the PtfParams change), and the probe's values against known layer data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

#include "assets/scene/height_field.hpp"
#include "panel/panel_ui.hpp"
#include "panel/pointer.hpp"
#include "panel/probe.hpp"
#include "panel_ui_driver.hpp"
#include "ptf/analytic_layers.hpp"
#include "test_scenes.hpp"

using namespace wifixr;
using namespace wifixr::app;

namespace {
const glm::vec2 kPixels(kPanelPx);

PanelPlacement front_panel() {
  return place_in_front({0.0f, 1.65f, 0.0f}, {0.0f, 0.0f, -1.0f});
}
}  // namespace

TEST(PanelPlacement, StandsAheadOfTheHeadUprightAndFacingIt) {
  const PanelPlacement p =
      place_in_front({1.0f, 1.6f, 2.0f}, glm::normalize(glm::vec3(1.0f, -0.5f, 0.0f)), 0.8f, 0.15f);
  EXPECT_NEAR(p.centre_m.x, 1.8f, 1e-5f);  // forward flattened: +x
  EXPECT_NEAR(p.centre_m.y, 1.45f, 1e-5f);
  EXPECT_NEAR(p.centre_m.z, 2.0f, 1e-5f);
  EXPECT_NEAR(p.up.y, 1.0f, 1e-6f);
  // Facing the head: the normal (right × up) points back at it.
  EXPECT_LT(glm::dot(glm::cross(p.right, p.up), glm::vec3(1, 0, 0)), -0.99f);
  // Right is the viewer's right: looking along +x in a y-up right-handed frame, right is +z.
  EXPECT_NEAR(p.right.z, 1.0f, 1e-5f);
}

TEST(PanelPointer, RayThroughTheCentreHitsTheCentrePixel) {
  const PanelPlacement p = front_panel();
  const glm::vec3 origin(0.2f, 1.3f, -0.3f);
  const auto hit = hit_panel(p, kPixels, origin, glm::normalize(p.centre_m - origin));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->pixel.x, 256.0f, 0.01f);
  EXPECT_NEAR(hit->pixel.y, 256.0f, 0.01f);
  EXPECT_NEAR(hit->distance_m, glm::length(p.centre_m - origin), 1e-4f);
}

TEST(PanelPointer, CornersMapToPixelCornersAndBackAgain) {
  const PanelPlacement p = front_panel();
  const glm::vec3 origin(0.0f, 1.65f, 0.0f);
  for (glm::vec2 px : {glm::vec2(1, 1), glm::vec2(511, 1), glm::vec2(1, 511), glm::vec2(100.5f, 300.25f)}) {
    const glm::vec3 target = p.point_at_pixel(px, kPixels);
    const auto hit = hit_panel(p, kPixels, origin, glm::normalize(target - origin));
    ASSERT_TRUE(hit) << px.x << "," << px.y;
    EXPECT_NEAR(hit->pixel.x, px.x, 0.01f);
    EXPECT_NEAR(hit->pixel.y, px.y, 0.01f);
  }
  // Top-left pixel is up and to the viewer's left (−x when facing −z).
  const glm::vec3 tl = p.point_at_pixel({0, 0}, kPixels);
  EXPECT_LT(tl.x, p.centre_m.x);
  EXPECT_GT(tl.y, p.centre_m.y);
}

TEST(PanelPointer, MissesOutsideBehindAndParallel) {
  const PanelPlacement p = front_panel();
  const glm::vec3 origin(0.0f, 1.65f, 0.0f);
  EXPECT_FALSE(hit_panel(p, kPixels, origin, glm::normalize(p.point_at_pixel({-10, 256}, kPixels) - origin)));
  EXPECT_FALSE(hit_panel(p, kPixels, origin, glm::normalize(p.point_at_pixel({256, 530}, kPixels) - origin)));
  EXPECT_FALSE(hit_panel(p, kPixels, origin, {0.0f, 0.0f, 1.0f})) << "panel behind the ray";
  EXPECT_FALSE(hit_panel(p, kPixels, origin, {1.0f, 0.0f, 0.0f})) << "parallel";
}

TEST(PanelPointer, TriggerIsTheButtonOnlyWhenPulledOnThePanel) {
  const PanelHit on{1.0f, {10.0f, 20.0f}};
  PointerMemory m;
  EXPECT_FALSE(pointer_state(on, false, m).button_down);
  auto s = pointer_state(on, true, m);
  EXPECT_TRUE(s.on_panel);
  EXPECT_TRUE(s.button_down);
  EXPECT_EQ(s.pixel, glm::vec2(10.0f, 20.0f));
  EXPECT_TRUE(pointer_state(std::nullopt, true, m).button_down)
      << "a drag that leaves the panel keeps the button";
  EXPECT_FALSE(pointer_state(on, false, m).button_down);
  PointerMemory off;
  EXPECT_FALSE(pointer_state(std::nullopt, true, off).button_down);
  EXPECT_FALSE(pointer_state(on, true, off).button_down) << "a pull begun off the panel never clicks";
  EXPECT_FALSE(pointer_state(on, false, off).button_down);
  EXPECT_TRUE(pointer_state(on, true, off).button_down);
}

namespace {
class PanelUiTest : public ::testing::Test, protected test::PanelUiDriver {};
}  // namespace

TEST_F(PanelUiTest, ClickingANetworksCheckboxDisablesItAndOnlyIt) {
  ASSERT_GE(params_.network_count, 3);
  for (int i = 0; i < params_.network_count; ++i) ASSERT_EQ(params_.networks[i].enabled, 1);
  const WidgetRect r = rect("net_enable_2");
  EXPECT_GE(r.min.x, 0.0f);
  EXPECT_LE(r.max.y, float(kPanelPx.y)) << "inside the panel";
  click(r.centre());
  EXPECT_EQ(params_.networks[2].enabled, 0);
  for (int i = 0; i < params_.network_count; ++i)
    if (i != 2) {
      EXPECT_EQ(params_.networks[i].enabled, 1) << i;
    }
  EXPECT_FALSE(params_.network_shown(2));
  click(rect("net_enable_2").centre());
  EXPECT_EQ(params_.networks[2].enabled, 1) << "a second click enables it again";
}

TEST_F(PanelUiTest, HoveringWithoutTheTriggerChangesNothing) {
  const ptf::PtfParams before = params_;
  const glm::vec2 px = rect("net_enable_0").centre();
  for (int i = 0; i < 5; ++i) frame({true, px, false});
  EXPECT_EQ(std::memcmp(&before, &params_, sizeof before), 0);
  EXPECT_TRUE(ui_.wants_pointer());
}

TEST_F(PanelUiTest, SurfaceSliderSetsTheIsoValueFromWhereItIsClicked) {
  click(rect("tab_surface").centre());
  const WidgetRect r = rect("iso_dbm");
  const float w = r.max.x - r.min.x, y = r.centre().y;
  click({r.min.x + 1.0f, y});
  EXPECT_FLOAT_EQ(params_.iso_dbm, -100.0f) << "the slider's left end is its minimum";
  click({r.min.x + 0.15f * w, y});
  const float low = params_.iso_dbm;
  click({r.min.x + 0.45f * w, y});
  const float high = params_.iso_dbm;
  EXPECT_GT(low, -100.0f);
  EXPECT_GT(high, low + 10.0f) << "further right, stronger";
  EXPECT_LT(high, -20.0f);
}

TEST_F(PanelUiTest, ShadingTabTogglesTheSilhouetteAndSpecularTerms) {
  click(rect("tab_shading").centre());
  ASSERT_EQ(params_.silhouette_on, 0);
  click(rect("silhouette_on").centre());
  EXPECT_EQ(params_.silhouette_on, 1);
  const int specular = params_.specular_on;
  click(rect("specular_on").centre());
  EXPECT_EQ(params_.specular_on, 1 - specular);
  click(rect("intersection_on").centre());
  EXPECT_EQ(params_.intersection_on, 1);
}

TEST_F(PanelUiTest, BoxTopStaysAboveTheBottom) {
  click(rect("tab_surface").centre());
  const WidgetRect r = rect("box_bottom_m");
  click({r.min.x + 0.6f * (r.max.x - r.min.x), r.centre().y});  // far up the 0..100 m range
  frame({});
  EXPECT_GT(params_.box_top_m, params_.box_bottom_m);
}

TEST_F(PanelUiTest, EveryParameterHasAWidget) {
  for (const char* tab : {"tab_surface", "tab_shading", "tab_analytic"}) {
    click(rect(tab).centre());
    frame({});
  }
  click(rect("tab_surface").centre());
  for (const char* id : {"iso_dbm", "iso_width_db", "base_opacity", "step_m", "refine_step_m", "box_bottom_m",
                         "box_top_m", "front_clip_m"})
    EXPECT_TRUE(rect(id).max.x > 0.0f && rect(id).max.y <= float(kPanelPx.y))
        << id << " is drawn inside the panel";
  click(rect("tab_shading").centre());
  for (const char* id : {"silhouette_on", "silhouette_band", "silhouette_alpha", "silhouette_term",
                         "specular_on", "specular_term", "specular_shininess", "intersection_on",
                         "intersection_same_channel", "intersection_opacity", "intersection_color"})
    EXPECT_TRUE(rect(id).max.y <= float(kPanelPx.y)) << id << " fits the panel";
  click(rect("tab_analytic").centre());
  for (const char* id : {"analytic_mode", "threshold_dbm", "network_a", "network_b"})
    EXPECT_TRUE(rect(id).max.x > 0.0f) << id;
}

// --- Probe ------------------------------------------------------------------------------------

namespace {
// Two networks on a 3 × 3 grid, 10 m cells from (−10, −10): values chosen by hand.
ptf::WifiLayers hand_layers() {
  ptf::WifiLayers l;
  l.origin_enu_m = {-10.0f, -10.0f};
  l.cell_m = 10.0f;
  l.nx = l.ny = 3;
  ptf::NetworkLayer a;
  a.name = "alpha";
  a.channel = 1;
  a.values_dbm = {-80, -70, -60,  //
                  -75, -65, -55,  //
                  -70, -60, -50};
  ptf::NetworkLayer b = a;
  b.name = "bravo";
  b.channel = 6;
  b.values_dbm = {-50, -60, -70,  //
                  -55, -65, -75,  //
                  -60, -70, -80};
  l.networks = {a, b};
  return l;
}
}  // namespace

TEST(Probe, ReadsBilinearLayerValuesAndTheStrongestNetwork) {
  const auto layers = hand_layers();
  auto params = ptf::default_params(layers);
  const assets::EnuFrame frame(assets::GeoPoint{52.0, 13.0, 40.0});
  // (−5, −5): halfway between the four lower-left nodes.
  const ProbeReading r = probe_at({-5.0f, -5.0f, 0.0f}, layers, params, frame);
  ASSERT_EQ(r.count, 2);
  EXPECT_EQ(r.networks[0].index, 0);
  EXPECT_NEAR(r.networks[0].dbm, (-80 - 70 - 75 - 65) / 4.0f, 1e-4f);
  EXPECT_EQ(r.networks[0].channel, 1);
  EXPECT_NEAR(r.networks[1].dbm, (-50 - 60 - 55 - 65) / 4.0f, 1e-4f);
  EXPECT_EQ(r.networks[1].channel, 6);
  EXPECT_EQ(r.strongest, 1);
  EXPECT_TRUE(r.inside_grid);
  // (7.5, 2.5): grid (1.75, 1.25), by hand: alpha 0.75·(0.25·−65 + 0.75·−55) + 0.25·(0.25·−60 + 0.75·−50).
  const ProbeReading q = probe_at({7.5f, 2.5f, 0.0f}, layers, params, frame);
  EXPECT_NEAR(q.networks[0].dbm, -56.25f, 1e-3f);
  EXPECT_NEAR(q.networks[1].dbm, -73.75f, 1e-3f);
  EXPECT_EQ(q.strongest, 0);
  // Location: the frame's own inverse.
  const auto geo = frame.to_geo({-5.0, -5.0, 0.0});
  EXPECT_DOUBLE_EQ(r.lat_deg, geo.lat_deg);
  EXPECT_DOUBLE_EQ(r.lon_deg, geo.lon_deg);
  EXPECT_LT(r.lat_deg, 52.0);
  EXPECT_LT(r.lon_deg, 13.0);
}

TEST(Probe, SkipsNetworksThePtfDoesNotShow) {
  const auto layers = hand_layers();
  auto params = ptf::default_params(layers);
  params.networks[1].enabled = 0;
  const assets::EnuFrame frame(assets::GeoPoint{52.0, 13.0, 40.0});
  const ProbeReading r = probe_at({-5.0f, -5.0f, 0.0f}, layers, params, frame);
  ASSERT_EQ(r.count, 1);
  EXPECT_EQ(r.networks[0].index, 0);
  EXPECT_EQ(r.strongest, 0);
  params.networks[0].enabled = 0;
  EXPECT_EQ(probe_at({0, 0, 0}, layers, params, frame).strongest, -1);
  EXPECT_FALSE(probe_at({50, 0, 0}, layers, ptf::default_params(layers), frame).inside_grid);
}

TEST(Probe, RayMeetsTheGroundOrARoof) {
  assets::Mesh mesh;
  test::append_box(mesh, {10.0f, -5.0f, 0.0f}, {20.0f, 5.0f, 12.0f}, glm::vec3(0.5f));
  const assets::HeightField buildings(mesh, 0.5f);
  // From 1.5 m, 45° down towards +y: ground 1.5 m ahead.
  const glm::vec3 o(0.0f, 0.0f, 1.5f);
  auto g = ray_hit_ground(o, glm::normalize(glm::vec3(0, 1, -1)), buildings);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x, 0.0f, 1e-4f);
  EXPECT_NEAR(g->y, 1.5f, 1e-4f);
  EXPECT_NEAR(g->z, 0.0f, 1e-4f);
  // From above the building, straight down: its roof.
  auto roof = ray_hit_ground({15.0f, 0.0f, 30.0f}, {0, 0, -1}, buildings);
  ASSERT_TRUE(roof);
  EXPECT_NEAR(roof->z, 12.0f, 0.02f);
  // Level towards the building: its wall at x = 10.
  auto wall = ray_hit_ground({0.0f, 0.0f, 5.0f}, {1, 0, 0}, buildings);
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->x, 10.0f, 0.6f);
  EXPECT_FALSE(ray_hit_ground({0.0f, 0.0f, 1.5f}, {0, 0, 1}, buildings)) << "upwards: the sky";
  EXPECT_FALSE(ray_hit_ground({0.0f, 0.0f, 5.0f}, {0, 1, 0}, buildings)) << "level over open ground";
}
