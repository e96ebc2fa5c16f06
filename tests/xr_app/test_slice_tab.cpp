// @brief The Slice tab's clip plane placement (pure logic) and its widgets through PanelUi.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "panel/panel_slice_tab.hpp"
#include "panel/panel_ui.hpp"
#include "ptf/analytic_layers.hpp"

using namespace wifixr;

namespace {

// Kept (≥ 0) or hidden (< 0) by a PtfParams::clip_plane_enu.
float side(glm::vec4 plane, glm::vec3 p) {
  return glm::dot(glm::vec3(plane), p) - plane.w;
}

ptf::WifiLayers two_networks() {
  return ptf::make_analytic_layers(
      {{"west", 1, {1, 0, 0}, {{{-20, 0}, -25, 2.5f}}}, {"east", 6, {0, 0, 1}, {{{20, 0}, -25, 2.5f}}}},
      {-50, -50}, {50, 50}, 5.0f);
}

}  // namespace

TEST(SliceTab, ClipPlaneFacesTheViewerAndHidesTheNearSide) {
  // Looking north-east and a little down from (10, 20): the normal is the horizontal direction.
  const glm::vec4 pl = app::clip_plane_facing({10.0f, 20.0f, 0.0f}, {1.0f, 1.0f, -0.5f}, false);
  EXPECT_NEAR(glm::length(glm::vec3(pl)), 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(pl.z, 0.0f);
  EXPECT_GT(side(pl, {15.0f, 25.0f, 3.0f}), 0.0f);            // beyond the plane: kept
  EXPECT_LT(side(pl, {5.0f, 15.0f, 3.0f}), 0.0f);             // between the viewer and the plane: hidden
  EXPECT_NEAR(side(pl, {10.0f, 20.0f, 40.0f}), 0.0f, 1e-4f);  // vertical: height does not matter
  const glm::vec4 flipped = app::clip_plane_facing({10.0f, 20.0f, 0.0f}, {1.0f, 1.0f, -0.5f}, true);
  EXPECT_LT(side(flipped, {15.0f, 25.0f, 3.0f}), 0.0f);
  EXPECT_GT(side(flipped, {5.0f, 15.0f, 3.0f}), 0.0f);
  EXPECT_EQ(app::clip_plane_facing({1, 2, 3}, {0, 0, -1}, false), glm::vec4(0.0f));  // straight down
}

TEST(SliceTab, InFrontOfTheHeadScalesWithTheTabletopModel) {
  app::SliceTab tab;
  EXPECT_EQ(tab.clip_plane(), glm::vec4(0.0f));                      // nothing placed, clip off
  tab.set_head({100.0f, 50.0f, 30.0f}, {0.0f, 2.0f, -1.0f}, 10.0f);  // tabletop: 1 m is 10 m
  tab.place_clip_in_front();
  ASSERT_TRUE(tab.clip_on());
  const glm::vec4 pl = tab.clip_plane();
  EXPECT_NEAR(pl.y, 1.0f, 1e-6f);
  EXPECT_NEAR(pl.w, 50.0f + 10.0f * 10.0f, 1e-3f);  // 10 m (the default) of the user's, ×10
  tab.flip_clip();
  EXPECT_NEAR(tab.clip_plane().y, -1.0f, 1e-6f);
}

TEST(SliceTab, AtThePointerNeedsAProbePoint) {
  app::SliceTab tab;
  tab.set_head({0.0f, 0.0f, 1.6f}, {1.0f, 0.0f, 0.0f}, 1.0f);
  tab.place_clip_at_pointer();
  EXPECT_FALSE(tab.clip_on());
  EXPECT_EQ(tab.clip_plane(), glm::vec4(0.0f));
  tab.set_probe_point(glm::vec3(12.0f, -3.0f, 0.0f));
  tab.set_probe_point(std::nullopt);  // the laser went onto the panel: the point stays
  tab.place_clip_at_pointer();
  ASSERT_TRUE(tab.clip_on());
  const glm::vec4 pl = tab.clip_plane();
  EXPECT_NEAR(side(pl, {12.0f, 40.0f, 5.0f}), 0.0f, 1e-4f);  // through the probe point
  EXPECT_GT(side(pl, {13.0f, 0.0f, 0.0f}), 0.0f);
}

// Through PanelUi with synthetic ImGui input: the tab opens, the boxes tick, the height slider
// sets the height from where it is clicked.
TEST(SliceTab, WidgetsDriveTheSettings) {
  const ptf::WifiLayers layers = two_networks();
  ptf::PtfParams params = ptf::default_params(layers);
  app::PanelUi ui;
  app::SliceTab tab;
  ui.set_slice_tab(&tab);
  auto frame = [&](std::optional<glm::vec2> at, bool down) {
    app::PointerState p{at.has_value(), at.value_or(glm::vec2(0.0f)), down};
    ui.frame(1.0f / 90.0f, p, true, params, layers, nullptr);
  };
  auto click = [&](const char* id) {
    const auto r = ui.widget_rect(id);
    ASSERT_TRUE(r) << id;
    for (bool down : {false, true, false}) frame(r->centre(), down);
  };
  for (int i = 0; i < 2; ++i) frame(std::nullopt, false);
  click("tab_slice");
  frame(std::nullopt, false);
  for (const char* id :
       {"slice_on", "slice_height", "slice_network", "slice_opacity", "slice_clip_on", "slice_clip_pointer",
        "slice_clip_head", "slice_clip_flip", "slice_clip_distance", "slice_message"})
    EXPECT_TRUE(ui.widget_rect(id)) << id;
  EXPECT_FALSE(tab.slice().on);
  click("slice_on");
  EXPECT_TRUE(tab.slice().on);
  const auto h = ui.widget_rect("slice_height");
  ASSERT_TRUE(h);
  auto height_at = [&](float f) {  // the rectangle holds the slider's frame, then its label
    for (bool down : {false, true, false})
      frame(glm::vec2(h->min.x + f * (h->max.x - h->min.x), h->centre().y), down);
    return tab.slice().height_m;
  };
  EXPECT_FLOAT_EQ(height_at(0.002f), 0.0f) << "the slider's left end is the ground";
  const float low = height_at(0.2f), high = height_at(0.5f);
  EXPECT_GT(low, 1.0f);
  EXPECT_GT(high, low + 5.0f) << "further right, higher";
  EXPECT_FALSE(tab.clip_on());
  click("slice_clip_on");  // no plane yet: placed in front of the head
  EXPECT_TRUE(tab.clip_on());
  EXPECT_NE(tab.clip_plane(), glm::vec4(0.0f));
}
