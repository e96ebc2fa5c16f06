// @brief The walkthrough's planner frame loop on lavapipe, with the session in the background: the
// PanelUi's Planner tab, the frame boundary (apply_planner_frame) and the scene + volume passes,
// as xr_program runs them. Each job is held at a gate the test controls (no timing): while it is
// held, frames keep coming, show the last layers and markers, and the tab says "computing" with
// its what-if buttons disabled; once the job has ended, the very next frame draws its result.
#include <gtest/gtest.h>

#include "job_gate.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_ui.hpp"
#include "panel/planner_session.hpp"
#include "panel/planner_volume.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/view.hpp"
#include "render/volume_renderer.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

using namespace wifixr;

namespace {

constexpr std::uint32_t kPx = 96;

class PlannerBackgroundGpu : public test::VulkanTest {};

std::size_t pixels_differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                             int tolerance) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a[i + c]) - int(b[i + c])) > tolerance) {
        ++n;
        break;
      }
  return n;
}

}  // namespace

TEST_F(PlannerBackgroundGpu, FramesKeepTheLastLayersWhileAJobComputesAndTheNextFrameAfterItShowsTheResult) {
  const assets::Scene scene = test::make_test_scene({}, 200.0f);
  ptf::WifiLayers shown = ptf::make_analytic_layers(
      {{"alpha/ch6", 6, {1, 0, 0}, {{{-60.0f, 0.0f}}}}, {"beta/ch1", 1, {0, 0, 1}, {{{70.0f, 40.0f}}}}},
      {-200.0f, -200.0f}, {200.0f, 200.0f}, 5.0f);
  ptf::PtfParams params = ptf::default_params(shown);
  test::JobGate gate;
  gate.open = false;
  app::PlannerSessionOptions options;
  options.background = true;
  options.before_job = [&gate](std::stop_token stop) { gate.pass(stop); };
  app::PlannerSession session(scene, shown, options);
  app::PanelUi ui;
  app::PlannerTab tab(&session);
  ui.set_planner_tab(&tab);
  const glm::vec3 probe{10.0f, -90.0f, 0.0f};
  tab.set_probe_point(probe);

  render::SceneRenderer scene_pass(ctx(), scene);
  auto volume = render::VolumeRenderer::create(ctx(), shown);
  ASSERT_TRUE(volume.ok()) << volume.error().message();
  render::OffscreenTarget target(ctx(), {kPx, kPx});
  render::FrameRing frames(ctx());
  const render::View view =
      render::look_at_view({0.0f, -420.0f, 260.0f}, {0.0f, 0.0f, 20.0f}, render::symmetric_fov(60, 1.0f));
  app::PlannerFrame last;
  // One walkthrough frame: the ImGui frame (the tab), the frame boundary, the passes.
  auto frame = [&](app::PointerState pointer = {}) {
    ui.frame(1.0f / 90.0f, pointer, true, params, shown, nullptr);
    frames.begin();
    last = app::apply_planner_frame(session, frames, **volume, shown, params);
    scene_pass.record(frames, view, target.ref());
    (*volume)->record(frames, view, target.ref(), params);
    frames.submit();
    frames.wait_all();
    return target.read_color().pixels;
  };
  auto click = [&](const char* id) {
    const auto r = ui.widget_rect(id);
    EXPECT_TRUE(r) << id;
    std::vector<std::uint8_t> px;
    for (int down : {0, 1, 1, 0}) px = frame({r.has_value(), r ? r->centre() : glm::vec2(0.0f), down != 0});
    return px;
  };
  auto drawn = [&](const char* id) { return ui.widget_rect(id).has_value(); };

  frame();
  const std::vector<std::uint8_t> base = frame();  // tab bars settle a frame late

  // Opening the tab starts the AP fit; it is held, and frames go on.
  EXPECT_EQ(pixels_differing(click("tab_planner"), base, 0), 0u);
  gate.wait_entered(1);
  ASSERT_FALSE(gate.ran_inline) << "the fit ran on the frame thread";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pixels_differing(frame(), base, 0), 0u) << "frame " << i << " while the fit is held";
    EXPECT_TRUE(drawn("planner_computing"));
    EXPECT_FALSE(drawn("planner_add_ap")) << "no what-if before the planner exists";
    EXPECT_FALSE(session.ready());
  }
  gate.set_open(true);
  session.wait_for_job();
  frame();
  EXPECT_TRUE(last.outcome) << "the frame after the job ended applied it";
  EXPECT_TRUE(session.ready()) << session.message();
  frame();
  EXPECT_TRUE(drawn("planner_add_ap"));
  EXPECT_FALSE(drawn("planner_computing"));

  // A virtual AP at the probe point, held: old layers and markers stay, the buttons are disabled.
  gate.set_open(false);
  const auto outcomes = session.outcomes();
  EXPECT_EQ(pixels_differing(click("planner_add_ap"), base, 0), 0u);
  gate.wait_entered(2);
  ASSERT_FALSE(gate.ran_inline);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(pixels_differing(frame(), base, 0), 0u) << "frame " << i << " while the what-if is held";
    EXPECT_TRUE(drawn("planner_computing"));
    EXPECT_TRUE(session.markers().empty());
    EXPECT_EQ(shown.networks.size(), 2u);
  }
  EXPECT_EQ(pixels_differing(click("planner_disable"), base, 0), 0u) << "a disabled button changes nothing";
  gate.set_open(true);
  session.wait_for_job();
  const std::vector<std::uint8_t> after = frame();
  EXPECT_TRUE(last.swapped) << session.message();
  EXPECT_EQ(shown.networks.size(), 3u);
  EXPECT_GT(pixels_differing(after, base, 2), std::size_t(kPx) * kPx / 50)
      << "the frame still shows the old layers";
  ASSERT_EQ(session.markers().size(), 1u);
  EXPECT_NEAR(session.markers()[0].position_enu_m.x, probe.x, 1e-3);
  EXPECT_EQ(session.changes().size(), 1u) << "the click on the disabled button queued nothing";
  EXPECT_EQ(session.outcomes(), outcomes + 1);
  EXPECT_EQ(gate.entered_now(), 2);
  frame();
  EXPECT_FALSE(drawn("planner_computing"));

  // The swapped-in frame is what a renderer made with the planner's layers draws.
  auto fresh = render::VolumeRenderer::create(ctx(), shown);
  ASSERT_TRUE(fresh.ok());
  frames.begin();
  scene_pass.record(frames, view, target.ref());
  (*fresh)->record(frames, view, target.ref(), params);
  frames.submit();
  frames.wait_all();
  EXPECT_LE(pixels_differing(after, target.read_color().pixels, 2), std::size_t(kPx) * kPx / 500);
}
