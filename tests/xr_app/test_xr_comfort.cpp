// @brief Comfort, world grab, settings and the screenshot button end to end on the simulator
// (core + Vulkan validation on), in one scripted run (256² eyes, 43 frames, no WiFi volume):
//   frames 0–3    rest, the head pitched 80° up (the sky fills the view: it does not change
//                 with a short walk, so captures at two places compare pixel by pixel);
//   frames 4–11   left stick forward (smooth walk at full speed): the vignette darkens the edges;
//   frames 12–16  rest again: no vignette;
//   frames 18–30  both grips held, the hands closing from 0.6 to 0.3 m apart and turning 30°:
//                 the trace's scale and yaw follow grab_two_hands();
//   frames 32–42  head level, panel shown; clicks on "tab_comfort", "comfort_fade" (fade off),
//                 "comfort_screenshot".
// XDG_CONFIG_HOME is the run's folder and holds a broken settings.json at start: the run warns
// with file, line and reason, sets it aside untouched, and saves a fresh file after the click.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "panel/panel_comfort_tab.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_ui.hpp"
#include "panel/pointer.hpp"
#include "ptf/ptf_params.hpp"
#include "walkthrough_panel.hpp"
#include "world_grab.hpp"
#include "xr/stage_frame.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace wifixr;

namespace {

constexpr int kEye = 256, kFrames = 43;
constexpr int kRestBefore = 3, kMoving = 9, kRestAfter = 15;
constexpr int kGrabFirst = 18, kGrabLast = 30;
constexpr int kShotFrame = 40;  // the screenshot button's release (ImGui buttons fire on release)
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};
const glm::vec3 kAimOffset{0.0f, 0.0f, -0.05f};  // the simulator's aim pose ahead of an unrotated grip
const char* kBroken = "{\n  \"comfort\": {\n    \"vignette_strength\": \"dark\"\n  }\n}\n";

struct TraceFrame {
  app::StageFrame stage;
  glm::vec3 head{0.0f};
};

// The grab's scripted hands (grip positions, STAGE) at frame f in [kGrabFirst, kGrabLast].
std::pair<glm::vec3, glm::vec3> grab_hands(int f) {
  const float k = float(f - kGrabFirst) / float(kGrabLast - kGrabFirst);
  const float t = glm::radians(30.0f) * k, half = 0.3f - 0.15f * k;
  const glm::vec3 centre = glm::vec3(0.0f, 1.2f, -0.4f) + k * glm::vec3(0.1f, 0.1f, 0.0f);
  const glm::vec3 along(std::cos(t), 0.0f, -std::sin(t));
  return {centre - half * along, centre + half * along};
}

enum class Aim { kTab, kFade, kShot };

class XrComfort : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-comfort");
    campus_ = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus_, "--seed 2 --trees 0 --map-px 256"));
    fs::create_directories(dir_ / "config" / "wifixr");
    std::ofstream(dir_ / "config" / "wifixr" / "settings.json") << kBroken;

    // Where the app draws the Comfort tab's widgets (same tabs: the walkthrough always has a Planner).
    app::PanelUi ui;
    test::WalkthroughTabs tabs;
    tabs.attach(ui);
    ptf::PtfParams params;
    ptf::WifiLayers layers;
    for (int i = 0; i < 2; ++i) ui.frame(1.0f / 90.0f, {}, true, params, layers, nullptr);
    const auto tab = ui.widget_rect("tab_comfort");
    ASSERT_TRUE(tab);
    for (int down : {0, 1, 0, 0})
      ui.frame(1.0f / 90.0f, {true, tab->centre(), down != 0}, true, params, layers, nullptr);
    const auto fade = ui.widget_rect("comfort_fade"), shot = ui.widget_rect("comfort_screenshot");
    ASSERT_TRUE(fade && shot);
    const app::PanelPlacement panel = app::place_in_front({0.0f, 1.65f, 0.0f}, {0.0f, 0.0f, -1.0f});
    auto aim_at = [&](const app::WidgetRect& r) {
      return test::grip_aiming_at(kGrip, panel.point_at_pixel(r.centre(), glm::vec2(app::kPanelPx)));
    };
    const std::map<Aim, glm::quat> grips = {
        {Aim::kTab, aim_at(*tab)}, {Aim::kFade, aim_at(*fade)}, {Aim::kShot, aim_at(*shot)}};

    const std::string up = test::quat_text(glm::angleAxis(glm::radians(80.0f), glm::vec3(1, 0, 0)));
    std::ofstream path(dir_ / "comfort.txt");
    for (int f = 0; f < kFrames; ++f) {
      path << f / 90.0 << " head.pos=0,1.65,0 head.rot=" << (f < 32 ? up : "0,0,0,1");
      path << " left.stick=" << (f >= 4 && f < 12 ? "0,1" : "0,0");
      if (f >= kGrabFirst && f <= kGrabLast) {
        const auto [a, b] = grab_hands(f);
        path << " left.pos=" << a.x << "," << a.y << "," << a.z << " right.pos=" << b.x << "," << b.y << ","
             << b.z << " left.rot=0,0,0,1 right.rot=0,0,0,1 left.squeeze=1 right.squeeze=1";
      } else {
        Aim aim = f < 35 ? Aim::kTab : f < 38 ? Aim::kFade : Aim::kShot;
        path << " left.pos=-0.2,1.3,-0.3 left.rot=0,0,0,1 left.squeeze=0 right.squeeze=0 right.pos="
             << kGrip.x << "," << kGrip.y << "," << kGrip.z
             << " right.rot=" << test::quat_text(grips.at(aim));
      }
      path << " left.menu=" << (f == 32 ? 1 : 0)
           << " right.trigger=" << (f == 33 || f == 36 || f == 39 ? 1 : 0) << "\n";
    }
    path.close();
    const auto run =
        test::run_scripted_walkthrough({.dir = dir_,
                                        .scene = campus_ / "scene.json",
                                        .path_file = dir_ / "comfort.txt",
                                        .eye_px = kEye,
                                        .frames = kFrames,
                                        .capture_frames = {kRestBefore, kMoving, kRestAfter, kShotFrame},
                                        .extra_env = "XDG_CONFIG_HOME=" + (dir_ / "config").string(),
                                        .extra_args = "--no-volume"});
    exit_code_ = run.exit_code;
    log_ = run.log;
    std::ifstream trace(dir_ / "trace.jsonl");
    for (std::string line; std::getline(trace, line);) {
      const json j = json::parse(line);
      TraceFrame t;
      for (int i = 0; i < 3; ++i) {
        t.stage.origin_enu_m[i] = j["origin_enu_m"][i].get<float>();
        t.head[i] = j["head_enu_m"][i].get<float>();
      }
      t.stage.yaw_rad = glm::radians(j["yaw_deg"].get<float>());
      t.stage.scale = j["scale"].get<float>();
      trace_[j["frame"].get<int>()] = t;
    }
  }
  static void TearDownTestSuite() { test::remove_output_if_passed(dir_); }

  static test::RgbImage capture(int f, int eye) {
    return test::load_rgb(
        test::capture_png(dir_ / "captures", test::capture_record(dir_ / "captures", f), eye));
  }
  // Mean brightness (sum of RGB) over the pixels of `img` inside the box [x0, x1) × [y0, y1).
  static double mean(const test::RgbImage& img, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (int c = 0; c < 3; ++c) sum += img.px[(std::size_t(y) * img.w + x) * 3 + c];
    return sum / double((x1 - x0) * (y1 - y0));
  }
  // The outer ring of the image (8 px wide) and the central box (±15% of the size).
  static double edge(const test::RgbImage& img) {
    const int b = 8, n = img.w;
    return (mean(img, 0, 0, n, b) + mean(img, 0, n - b, n, n) + mean(img, 0, b, b, n - b) +
            mean(img, n - b, b, n, n - b)) /
           4.0;
  }
  static std::size_t centre_differences(const test::RgbImage& a, const test::RgbImage& b, int tolerance) {
    std::size_t n = 0;
    const int lo = int(kEye * 0.35), hi = int(kEye * 0.65);
    for (int y = lo; y < hi; ++y)
      for (int x = lo; x < hi; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (std::size_t(y) * kEye + x) * 3 + c;
          if (std::abs(int(a.px[i]) - int(b.px[i])) > tolerance) {
            ++n;
            break;
          }
        }
    return n;
  }

  static fs::path dir_, campus_;
  static int exit_code_;
  static std::string log_;
  static std::map<int, TraceFrame> trace_;
};
fs::path XrComfort::dir_, XrComfort::campus_;
int XrComfort::exit_code_ = -1;
std::string XrComfort::log_;
std::map<int, TraceFrame> XrComfort::trace_;

}  // namespace

TEST_F(XrComfort, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
}

TEST_F(XrComfort, TheVignetteDarkensTheEdgesOnlyWhileMoving) {
  ASSERT_EQ(exit_code_, 0) << log_;
  ASSERT_GT(trace_[kRestAfter].head.y - trace_[kRestBefore].head.y, 0.2f) << "the user walked";
  for (int eye = 0; eye < 2; ++eye) {
    const test::RgbImage before = capture(kRestBefore, eye), moving = capture(kMoving, eye),
                         after = capture(kRestAfter, eye);
    ASSERT_EQ(before.w, kEye);
    ASSERT_EQ(moving.w, kEye);
    ASSERT_EQ(after.w, kEye);
    const double rest_edge = edge(before);
    ASSERT_GT(rest_edge, 60.0) << "eye " << eye << ": the sky is too dark to see a vignette";
    EXPECT_LT(edge(moving), 0.8 * rest_edge) << "eye " << eye << ": no vignette while walking";
    EXPECT_LT(centre_differences(before, moving, 2), std::size_t(kEye * kEye) / 500)
        << "eye " << eye << ": the vignette reaches the view's centre";
    EXPECT_NEAR(edge(after), rest_edge, 0.02 * rest_edge) << "eye " << eye << ": a vignette at rest";
    EXPECT_LT(test::pixels_differing(before.px, 3, after.px, 3, std::size_t(kEye) * kEye, 2),
              std::size_t(kEye * kEye) / 100)
        << "eye " << eye << ": the view at rest differs from the one before the walk";
  }
}

TEST_F(XrComfort, TheWorldFollowsBothGripsAsTheGrabLogicPredicts) {
  ASSERT_EQ(exit_code_, 0) << log_;
  ASSERT_TRUE(trace_.count(kGrabFirst - 1) && trace_.count(kGrabLast)) << log_;
  const app::StageFrame anchor = trace_[kGrabFirst - 1].stage;
  const auto [a0, b0] = grab_hands(kGrabFirst);
  for (int f = kGrabFirst; f <= kGrabLast; ++f) {
    const auto [a, b] = grab_hands(f);
    const app::StageFrame want = app::grab_two_hands(anchor, a0 + kAimOffset, b0 + kAimOffset, a + kAimOffset,
                                                     b + kAimOffset, 1.0f, 500.0f);
    const app::StageFrame& got = trace_[f].stage;
    EXPECT_NEAR(got.scale, want.scale, 2e-3f) << "frame " << f;
    EXPECT_NEAR(glm::degrees(got.yaw_rad), glm::degrees(want.yaw_rad), 2e-2f) << "frame " << f;
    EXPECT_LT(glm::length(got.origin_enu_m - want.origin_enu_m), 1e-2f) << "frame " << f;
  }
  EXPECT_NEAR(trace_[kGrabLast].stage.scale, 2.0f * anchor.scale, 1e-2f) << "hands half as far apart";
  EXPECT_NEAR(glm::degrees(trace_[kGrabLast].stage.yaw_rad - anchor.yaw_rad), -30.0f, 0.1f);
  EXPECT_NEAR(trace_[kGrabLast + 2].stage.scale, trace_[kGrabLast].stage.scale, 1e-4f)
      << "released: it stays";
}

TEST_F(XrComfort, ABrokenSettingsFileIsSetAsideAndTheChangedSettingSaved) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const fs::path folder = dir_ / "config" / "wifixr";
  EXPECT_NE(log_.find((folder / "settings.json").string() + ":3: comfort.vignette_strength must be a number"),
            std::string::npos)
      << log_;
  int broken = 0;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().rfind("settings.json.broken-", 0) == 0) {
      ++broken;
      std::stringstream text;
      text << std::ifstream(e.path()).rdbuf();
      EXPECT_EQ(text.str(), kBroken) << "the broken file was changed";
    }
  EXPECT_EQ(broken, 1);
  const json saved = json::parse(std::ifstream(folder / "settings.json"));
  EXPECT_EQ(saved["comfort"]["teleport_fade"], false) << saved.dump();
  EXPECT_EQ(saved["comfort"]["vignette"], true) << saved.dump();
}

TEST_F(XrComfort, TheScreenshotButtonWritesThatFramesLeftEye) {
  ASSERT_EQ(exit_code_, 0) << log_;
  std::vector<fs::path> shots;
  if (fs::exists(campus_ / "screenshots"))
    for (const auto& e : fs::directory_iterator(campus_ / "screenshots")) shots.push_back(e.path());
  ASSERT_EQ(shots.size(), 1u) << log_;
  const std::string name = shots[0].filename().string();
  const TraceFrame& t = trace_[kShotFrame];
  char pose[96];
  std::snprintf(pose, sizeof pose, "-e%.1fn%.1fu%.1f-yaw%d.png", t.head.x, t.head.y, t.head.z,
                int(std::lround(std::fmod(glm::degrees(t.stage.yaw_rad) + 360.0f, 360.0f))) % 360);
  EXPECT_EQ(name.rfind("wifixr-", 0), 0u) << name;
  EXPECT_NE(name.find(pose), std::string::npos) << name << " (want " << pose << ")";
  const test::RgbImage shot = test::load_rgb(shots[0]), eye = capture(kShotFrame, 0);
  ASSERT_EQ(shot.w, eye.w);
  ASSERT_EQ(shot.h, eye.h);
  EXPECT_EQ(test::pixels_differing(shot.px, 3, eye.px, 3, std::size_t(eye.w) * eye.h, 0), 0u);
}
