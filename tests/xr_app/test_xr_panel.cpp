// @brief The panel end to end: on the simulator, a scripted left-menu press shows the panel, the
// right controller points at one network's checkbox and pulls the trigger, and the next captures
// show that network gone (they match an offline render without it, and differ from one with it).
// Runs with the OpenXR core validation layer and the Vulkan validation layer on.
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "assets/scene/scene.hpp"
#include "panel/panel_ui.hpp"
#include "panel/pointer.hpp"
#include "scene_volume.hpp"
#include "vulkan_fixture.hpp"
#include "walkthrough_panel.hpp"
#include "walkthrough_views.hpp"
#include "xr/stage_frame.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace wifixr;

namespace {

using test::load_rgb;
using test::RgbImage;

constexpr int kEye = 128;
constexpr int kFrames = 20;
// The script (one sample per frame): menu at 4 shows the panel (the ray already on the
// checkbox), trigger held 8–10 (released at 11: ImGui's checkbox toggles on release), menu at
// 15 hides it again.
constexpr int kShowFrame = 4, kPullFrame = 8, kReleaseFrame = 11, kHideFrame = 15;
constexpr int kBefore = 2, kPanelBefore = 6, kPanelAfter = 13, kAfter = 17;
const glm::vec3 kHead{0.0f, 1.65f, 0.0f};
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};

std::size_t differing(const std::vector<std::uint8_t>& a_rgb, const std::vector<std::uint8_t>& b_rgba,
                      int tolerance) {
  return test::pixels_differing(a_rgb, 3, b_rgba, 4, std::size_t(kEye) * kEye, tolerance);
}

std::vector<std::uint8_t> rgba_to_rgb(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < rgba.size(); i += 4) out.insert(out.end(), {rgba[i], rgba[i + 1], rgba[i + 2]});
  return out;
}

render::Fov deg_fov(float l, float r, float u, float d) {
  return {glm::radians(l), glm::radians(r), glm::radians(u), glm::radians(d)};
}

class XrPanel : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-panel");
    const fs::path campus = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus, "--seed 2 --trees 200 --map-px 512"));
    auto scene = assets::load_scene(campus / "scene.json");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    scene_ = std::make_unique<assets::Scene>(std::move(scene).value());
    auto volume = app::default_scene_volume(*scene_);
    ASSERT_TRUE(volume.ok()) << volume.error().message();
    volume_ = std::make_unique<app::SceneVolume>(std::move(volume).value());

    // The network whose surfaces fill most of the left eye's resting view.
    app::StageFrame start;
    start.origin_enu_m = {scene_->manifest.view.look_at_enu_m.x, scene_->manifest.view.look_at_enu_m.y, 0.0f};
    const glm::vec3 left_eye = kHead - glm::vec3(0.0315f, 0.0f, 0.0f);
    const auto fov = deg_fov(-49, 43, 45, -52);
    const glm::quat level(1.0f, 0.0f, 0.0f, 0.0f);
    offline_ = std::make_unique<test::OfflineEyes>(ctx(), *scene_, volume_->layers, kEye);
    const render::View resting = test::stage_eye_view(start, left_eye, level, fov);
    const auto all = offline_->render(resting, volume_->params);
    std::size_t best = 0;
    for (int k = 0; k < volume_->params.network_count; ++k) {
      ptf::PtfParams without = volume_->params;
      without.networks[k].enabled = 0;
      const std::size_t d = differing(rgba_to_rgb(all), offline_->render(resting, without), 2);
      if (d > best) best = d, network_ = k;
    }
    ASSERT_GT(best, std::size_t(kEye) * kEye / 50) << "no network is visible enough from the resting pose";

    // Where the app's panel will stand and where network_'s checkbox is on it (same layout code).
    app::PanelUi ui;
    test::WalkthroughTabs tabs;
    tabs.attach(ui);
    ptf::PtfParams params = volume_->params;
    for (int i = 0; i < 2; ++i) ui.frame(1.0f / 90.0f, {}, true, params, volume_->layers, nullptr);
    const auto rect = ui.widget_rect("net_enable_" + std::to_string(network_));
    ASSERT_TRUE(rect);
    const app::PanelPlacement panel = app::place_in_front(kHead, {0.0f, 0.0f, -1.0f});
    const glm::vec3 target = panel.point_at_pixel(rect->centre(), glm::vec2(app::kPanelPx));
    const glm::quat grip = test::grip_aiming_at(kGrip, target);
    const glm::quat aim_in_grip = glm::angleAxis(glm::radians(-30.0f), glm::vec3(1, 0, 0));
    {
      const glm::vec3 o = kGrip + grip * glm::vec3(0.0f, 0.0f, -0.05f);
      const auto hit =
          app::hit_panel(panel, glm::vec2(app::kPanelPx), o, grip * aim_in_grip * glm::vec3(0, 0, -1));
      ASSERT_TRUE(hit);
      ASSERT_LT(glm::length(hit->pixel - rect->centre()), 0.5f) << "the scripted ray meets the checkbox";
    }

    std::ofstream path(dir_ / "panel.txt");
    const std::string rot = test::quat_text(grip);
    for (int f = 0; f < kFrames; ++f)
      path << f / 90.0 << " head.pos=0,1.65,0 right.pos=0.2,1.3,-0.3 right.rot=" << rot
           << " left.menu=" << (f == kShowFrame || f == kHideFrame ? 1 : 0)
           << " right.trigger=" << (f >= kPullFrame && f < kReleaseFrame ? 1 : 0) << "\n";
    path.close();
    const auto run =
        test::run_scripted_walkthrough({.dir = dir_,
                                        .scene = campus / "scene.json",
                                        .path_file = dir_ / "panel.txt",
                                        .eye_px = kEye,
                                        .frames = kFrames,
                                        .capture_frames = {kBefore, kPanelBefore, kPanelAfter, kAfter}});
    exit_code_ = run.exit_code;
    log_ = run.log;
  }
  static void TearDownTestSuite() {
    test::remove_output_if_passed(dir_);
    offline_.reset();
    scene_.reset();
    volume_.reset();
  }

  static json frame_json(int f) { return test::capture_record(dir_ / "captures", f); }
  static RgbImage capture(int f, int eye) {
    return load_rgb(test::capture_png(dir_ / "captures", frame_json(f), eye));
  }
  // The offline render of frame f's eye with `params`.
  std::vector<std::uint8_t> offline(int f, int eye, const ptf::PtfParams& params) {
    const json v = frame_json(f)["layers"][0]["views"][eye];
    const test::CapturedEye e = test::captured_eye(v);
    const auto stage = test::traced_stage(dir_ / "trace.jsonl", f);
    EXPECT_TRUE(stage) << "no trace line for frame " << f;
    return offline_->render(
        test::stage_eye_view(stage.value_or(app::StageFrame{}), e.pos_stage, e.rot_stage, e.fov), params);
  }

  static fs::path dir_;
  static int exit_code_, network_;
  static std::string log_;
  static std::unique_ptr<assets::Scene> scene_;
  static std::unique_ptr<app::SceneVolume> volume_;
  static std::unique_ptr<test::OfflineEyes> offline_;
};
fs::path XrPanel::dir_;
int XrPanel::exit_code_ = -1, XrPanel::network_ = 0;
std::string XrPanel::log_;
std::unique_ptr<assets::Scene> XrPanel::scene_;
std::unique_ptr<app::SceneVolume> XrPanel::volume_;
std::unique_ptr<test::OfflineEyes> XrPanel::offline_;

}  // namespace

TEST_F(XrPanel, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
}

TEST_F(XrPanel, BeforeThePanelEveryNetworkIsDrawn) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye) {
    EXPECT_LT(differing(capture(kBefore, eye).px, offline(kBefore, eye, volume_->params), 2), pixels / 500)
        << eye;
  }
}

TEST_F(XrPanel, ThePanelAndBeamShowInTheWorldWhileToggledOn) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye) {
    const RgbImage shown = capture(kPanelBefore, eye);
    // Same pose and parameters as frame kBefore: only the overlay differs, and it covers a lot.
    EXPECT_GT(differing(shown.px, offline(kPanelBefore, eye, volume_->params), 8), pixels / 10) << eye;
  }
}

TEST_F(XrPanel, ClickingTheCheckboxRemovesThatNetworkFromTheNextCaptures) {
  ASSERT_EQ(exit_code_, 0) << log_;
  ptf::PtfParams without = volume_->params;
  without.networks[network_].enabled = 0;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye) {
    const RgbImage after = capture(kAfter, eye);
    const std::size_t vs_without = differing(after.px, offline(kAfter, eye, without), 2);
    const std::size_t vs_with = differing(after.px, offline(kAfter, eye, volume_->params), 2);
    EXPECT_LT(vs_without, pixels / 500) << "eye " << eye << ": network " << network_ << " should be gone";
    EXPECT_GT(vs_with, pixels / 50) << "eye " << eye << ": the capture still shows network " << network_;
  }
  // The panel's own capture after the click differs from before it (the checkbox and the volume behind).
  EXPECT_GT(differing(capture(kPanelAfter, 0).px, offline(kPanelAfter, 0, without), 2), pixels / 10)
      << "the panel is still shown at frame " << kPanelAfter;
}
