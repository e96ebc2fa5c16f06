// @brief The panel's "PTF files" tab end to end: the walkthrough on the simulator (core validation
// and Vulkan validation on) with a scene whose user_ptf names a folder of PTFs. The scripted right
// controller opens the tab, clicks the threshold PTF's slider, switches to another PTF and then to
// a broken one; the captures between show each change (and nothing changes when nothing is
// changed), the clicked value is in the values file after the run, and the broken PTF's error is
// drawn in red where the tab puts it. The run uses --ptf-in-frame, so a switch is drawn at a known
// frame (in the background mode the frame it appears in depends on the machine's speed; the GPU
// test PtfGpu.BackgroundReloadKeepsDrawingTheOldPtfUntilTheNewOneIsReady covers that mode).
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

#include "../ptf/ptf_test_files.hpp"
#include "panel/panel_ui.hpp"
#include "panel/pointer.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_library.hpp"
#include "render/view.hpp"
#include "render/volume_renderer.hpp"
#include "walkthrough_panel.hpp"
#include "walkthrough_views.hpp"
#include "xr/stage_frame.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace wifixr;

namespace {

constexpr int kEye = 128;
// The script, one sample per frame. Captures with the panel hidden: kC0/kC1 (nothing changed in
// between: the control), kC2 (after the slider click), kC3 (after switching to `strongest`).
// Captures with the panel shown and the ray pointing away from it: kP0 (threshold current, no
// error) and kP1 (the broken PTF selected: its error in the tab).
constexpr int kC0 = 2, kC1 = 3;
constexpr int kShowTab = 4, kPullTab = 6, kReleaseTab = 8;
constexpr int kAimSlider = 9, kPullSlider = 10, kReleaseSlider = 12, kHide1 = 13;
constexpr int kC2 = 15;
constexpr int kShow2 = 16, kP0 = 17, kAimStrongest = 18, kPullStrongest = 19, kReleaseStrongest = 21,
              kHide2 = 22;
constexpr int kC3 = 24;
constexpr int kShow3 = 25, kPullBroken = 26, kReleaseBroken = 28, kAimAway = 29;
constexpr int kP1 = 31, kFrames = 32;
constexpr float kSliderShare = 0.2f;  ///< where on the threshold slider the click lands
const glm::vec3 kHead{0.0f, 1.65f, 0.0f};
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};

using test::load_rgb;
using test::RgbImage;

std::size_t differing(const RgbImage& a, const RgbImage& b, int tolerance) {
  return test::pixels_differing(a.px, 3, b.px, 3, a.px.size() / 3, tolerance);
}

class XrPtfPanel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-ptf-panel");
    fs::create_directories(dir_ / "ptfs");
    const fs::path campus = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus, "--seed 2 --trees 200 --map-px 512"));
    const fs::path ptfs = dir_ / "ptfs";
    test::write_text(ptfs / "threshold.ptf.glsl",
                     test::read_text(test::examples_dir() / "threshold.ptf.glsl"));
    test::write_text(ptfs / "strongest.ptf.glsl",
                     test::read_text(test::examples_dir() / "strongest.ptf.glsl"));
    std::string broken = test::read_text(test::examples_dir() / "strongest.ptf.glsl");
    broken.replace(broken.find("int best = ptf_strongest(s);"), 28, "int best = ptf_strongest(s)");  // line 5
    test::write_text(ptfs / "broken.ptf.glsl", broken);
    json m = json::parse(test::read_text(campus / "scene.json"));
    m["user_ptf"] = {{"file", (ptfs / "threshold.ptf.glsl").string()}, {"folder", ptfs.string()}};
    test::write_text(campus / "scene-ptf.json", m.dump(2));

    // The tab's layout from the same code over the same files: where the tab, the slider, the
    // two entries and the broken PTF's error text are, and the value the slider click gives.
    ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
    ptf::PtfLibrary lib(compiler, {});
    lib.add_file(ptfs / "threshold.ptf.glsl");
    lib.add_folder(ptfs);
    lib.poll();
    const ptf::WifiLayers layers = ptf::default_campus_networks();
    ptf::PtfParams params = ptf::default_params(layers);
    app::PanelUi ui;
    ui.set_ptf_library(&lib);
    test::WalkthroughTabs tabs;
    tabs.attach(ui);
    const auto frame = [&](app::PointerState p) { ui.frame(1.0f / 90.0f, p, true, params, layers, nullptr); };
    const auto rect = [&](const std::string& id) {
      frame({});
      frame({});
      auto r = ui.widget_rect(id);
      EXPECT_TRUE(r) << id;
      return r.value_or(app::WidgetRect{});
    };
    const auto click = [&](glm::vec2 px) {
      for (bool down : {false, true, true, false}) frame({true, px, down});
      frame({});
    };
    tab_px_ = rect("tab_ptf_files").centre();
    click(tab_px_);
    const app::WidgetRect slider = rect("ptf_param_threshold_dbm");
    slider_px_ = {slider.min.x + kSliderShare * (slider.max.x - slider.min.x), slider.centre().y};
    strongest_px_ = rect("ptf_file_strongest").centre();
    broken_px_ = rect("ptf_file_broken").centre();
    click(slider_px_);
    expected_threshold_dbm_ = lib.value("threshold_dbm")->v.x;
    click(broken_px_);
    error_rect_ = rect("ptf_error");
    EXPECT_NE(ui.widget_text("ptf_error").value_or("").find("broken.ptf.glsl:6:"), std::string::npos);

    panel_ = app::place_in_front(kHead, {0.0f, 0.0f, -1.0f});
    const auto aim_at = [&](glm::vec2 px) {
      return test::quat_text(
          test::grip_aiming_at(kGrip, panel_.point_at_pixel(px, glm::vec2(app::kPanelPx))));
    };
    const std::string at_tab = aim_at(tab_px_), at_slider = aim_at(slider_px_),
                      at_strongest = aim_at(strongest_px_), at_broken = aim_at(broken_px_);
    // Away: up and to the right, meeting neither the panel nor the ground (no beam over the panel).
    const std::string away =
        test::quat_text(test::grip_aiming_at(kGrip, kGrip + glm::vec3(5.0f, 5.0f, 0.0f)));
    std::ofstream path(dir_ / "path.txt");
    for (int f = 0; f < kFrames; ++f) {
      const std::string& rot = f < kAimSlider      ? at_tab
                               : f < kShow2        ? at_slider
                               : f < kAimStrongest ? away
                               : f < kShow3        ? at_strongest
                               : f < kAimAway      ? at_broken
                                                   : away;
      const bool menu = f == kShowTab || f == kHide1 || f == kShow2 || f == kHide2 || f == kShow3;
      const bool trigger = (f >= kPullTab && f < kReleaseTab) || (f >= kPullSlider && f < kReleaseSlider) ||
                           (f >= kPullStrongest && f < kReleaseStrongest) ||
                           (f >= kPullBroken && f < kReleaseBroken);
      path << f / 90.0 << " head.pos=0,1.65,0 right.pos=0.2,1.3,-0.3 right.rot=" << rot
           << " left.menu=" << menu << " right.trigger=" << trigger << "\n";
    }
    path.close();
    const auto run =
        test::run_scripted_walkthrough({.dir = dir_,
                                        .scene = campus / "scene-ptf.json",
                                        .path_file = dir_ / "path.txt",
                                        .eye_px = kEye,
                                        .frames = kFrames,
                                        .capture_frames = {kC0, kC1, kC2, kC3, kP0, kP1},
                                        .extra_env = "WIFIXR_PTF_CACHE=" + (dir_ / "cache").string() +
                                                     " WIFIXR_PTF_VALUES=" + values_file().string(),
                                        .extra_args = "--ptf-in-frame"});
    exit_code_ = run.exit_code;
    log_ = run.log;
  }
  static void TearDownTestSuite() { test::remove_output_if_passed(dir_); }

  static fs::path values_file() { return dir_ / "values.json"; }
  static json frame_json(int f) { return test::capture_record(dir_ / "captures", f); }
  static RgbImage capture(int f, int eye) {
    return load_rgb(test::capture_png(dir_ / "captures", frame_json(f), eye));
  }
  // Eye pixel of a panel pixel in frame f's capture.
  static glm::vec2 eye_pixel(int f, int eye, glm::vec2 panel_px) {
    const test::CapturedEye e = test::captured_eye(frame_json(f)["layers"][0]["views"][eye]);
    const app::StageFrame stage = test::traced_stage(dir_ / "trace.jsonl", f).value_or(app::StageFrame{});
    const render::View view = test::stage_eye_view(stage, e.pos_stage, e.rot_stage, e.fov);
    const glm::vec3 s = panel_.point_at_pixel(panel_px, glm::vec2(app::kPanelPx));
    const glm::vec4 clip =
        view.proj * view.T_view_enu * glm::vec4(stage.to_enu(XrVector3f{s.x, s.y, s.z}), 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * float(kEye), (clip.y / clip.w * 0.5f + 0.5f) * float(kEye)};
  }
  // Pixels of `img` inside the eye-space box of panel rectangle `r` that are distinctly red.
  static int red_pixels(const RgbImage& img, int f, int eye, const app::WidgetRect& r) {
    const glm::vec2 a = eye_pixel(f, eye, r.min), b = eye_pixel(f, eye, r.max);
    int n = 0;
    for (int y = int(std::floor(std::min(a.y, b.y))); y <= int(std::ceil(std::max(a.y, b.y))); ++y)
      for (int x = int(std::floor(std::min(a.x, b.x))); x <= int(std::ceil(std::max(a.x, b.x))); ++x) {
        if (x < 0 || y < 0 || x >= img.w || y >= img.h) continue;
        const std::uint8_t* px = &img.px[(std::size_t(y) * img.w + x) * 3];
        if (px[0] > px[1] + 40 && px[0] > px[2] + 40) ++n;
      }
    return n;
  }

  static fs::path dir_;
  static int exit_code_;
  static std::string log_;
  static glm::vec2 tab_px_, slider_px_, strongest_px_, broken_px_;
  static app::WidgetRect error_rect_;
  static float expected_threshold_dbm_;
  static app::PanelPlacement panel_;
};
fs::path XrPtfPanel::dir_;
int XrPtfPanel::exit_code_ = -1;
std::string XrPtfPanel::log_;
glm::vec2 XrPtfPanel::tab_px_, XrPtfPanel::slider_px_, XrPtfPanel::strongest_px_, XrPtfPanel::broken_px_;
app::WidgetRect XrPtfPanel::error_rect_;
float XrPtfPanel::expected_threshold_dbm_ = 0.0f;
app::PanelPlacement XrPtfPanel::panel_;

}  // namespace

TEST_F(XrPtfPanel, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
  EXPECT_NE(log_.find("PTF threshold: compiled"), std::string::npos) << log_;
}

TEST_F(XrPtfPanel, NothingChangedNothingDrawnDifferently) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int eye = 0; eye < 2; ++eye) EXPECT_EQ(differing(capture(kC0, eye), capture(kC1, eye), 0), 0u) << eye;
}

TEST_F(XrPtfPanel, SliderClickChangesTheNextCaptureAndPersists) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye)
    EXPECT_GT(differing(capture(kC1, eye), capture(kC2, eye), 8), pixels / 100) << "eye " << eye;
  const json values = json::parse(test::read_text(values_file()));
  ASSERT_TRUE(values.contains("threshold")) << values.dump();
  const float saved = values["threshold"]["threshold_dbm"].get<float>();
  EXPECT_NEAR(saved, expected_threshold_dbm_, 1.0f) << "the value where the slider was clicked";
  EXPECT_LT(saved, -75.0f) << "moved well away from the -67 dBm default";
}

TEST_F(XrPtfPanel, SwitchingPtfFromThePanelChangesTheCapture) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye)
    EXPECT_GT(differing(capture(kC2, eye), capture(kC3, eye), 8), pixels / 100) << "eye " << eye;
  EXPECT_NE(log_.find("PTF strongest: compiled"), std::string::npos) << "the folder's PTFs are compiled too";
}

TEST_F(XrPtfPanel, BrokenPtfShowsItsErrorInTheTab) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_NE(log_.find("broken.ptf.glsl:6: "), std::string::npos) << log_;
  for (int eye = 0; eye < 2; ++eye) {
    const int before = red_pixels(capture(kP0, eye), kP0, eye, error_rect_);
    const int after = red_pixels(capture(kP1, eye), kP1, eye, error_rect_);
    EXPECT_EQ(before, 0) << "eye " << eye << ": no red text before the broken PTF is selected";
    EXPECT_GT(after, 10) << "eye " << eye << ": the error text is drawn in red where the tab shows it";
  }
}
