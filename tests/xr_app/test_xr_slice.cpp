// @brief The panel's Slice tab end to end on the simulator (core + Vulkan validation on).
//
// The scene: a generated campus (one building) with one network written as its baked layers, a
// cone F = −40 − 2.5·d dBm round a point A 20 m ahead of the start, so the volume's dome stands
// round A with its front wall a few metres ahead of the user. One scripted run (256² eyes, 19
// frames): the laser opens the Slice tab and ticks "clip plane" (no plane placed yet: it goes
// 10 m in front of the head, facing the user), the UI is hidden (capture), shown again, "height
// slice" is ticked and the UI hidden (capture). The captures match offline renders of the same
// eyes with the clip plane the tab must have placed and with the slice, and not renders without
// them; at a pixel whose ray meets the slice 3 m ahead the colour is the report's scale of the
// field there, blended at the slice's opacity over the scene.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "assets/analysis/rssi_scale.hpp"
#include "assets/bake/grid.hpp"
#include "assets/bake/layers.hpp"
#include "assets/scene/height_field.hpp"
#include "assets/scene/scene.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_slice_tab.hpp"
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

constexpr int kEye = 256;
const glm::vec3 kHead{0.0f, 1.65f, 0.0f};
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};
constexpr float kAheadM = 20.0f;  // A, the cone's centre, ahead of the start

enum class Aim { kTab, kClip, kSlice };
struct Step {
  Aim aim = Aim::kTab;
  bool menu = false, trigger = false;
};
constexpr int kBase = 3, kClipped = 12, kSliced = 18, kFrames = 19;

std::vector<Step> script() {
  std::vector<Step> s(kFrames);
  auto click = [&](int first, Aim aim) {  // on the widget at `first`, pressed at +1, released at +2
    for (int f = first; f < first + 3; ++f) s[std::size_t(f)].aim = aim;
    s[std::size_t(first + 1)].trigger = true;
  };
  s[4].menu = true;  // show the UI
  click(4, Aim::kTab);
  click(7, Aim::kClip);
  for (int f = 10; f < 13; ++f) s[std::size_t(f)].aim = Aim::kClip;
  s[10].menu = true;  // hide: the clipped volume alone
  s[13].menu = true;  // show again (same place: the head has not moved)
  click(13, Aim::kSlice);
  for (int f = 16; f < kFrames; ++f) s[std::size_t(f)].aim = Aim::kSlice;
  s[16].menu = true;  // hide
  return s;
}

double cone_dbm(glm::dvec2 p, glm::dvec2 centre) {
  return std::max(-100.0, -40.0 - 2.5 * glm::length(p - centre));
}

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
int to_srgb8(float linear) {
  linear = std::clamp(linear, 0.0f, 1.0f);
  const float s = linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return int(std::lround(s * 255.0f));
}

class XrSlice : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-slice");
    const fs::path campus = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus,
                                      "--seed 2 --buildings 1 --trees 0 --size-m 300 --map-px 256"));
    auto plain = assets::load_scene(campus / "scene.json");
    ASSERT_TRUE(plain.ok()) << plain.error().message();
    start_.origin_enu_m = {plain->manifest.view.look_at_enu_m.x, plain->manifest.view.look_at_enu_m.y, 0.0f};
    const glm::vec3 a = start_.to_enu(XrVector3f{0.0f, 0.0f, -kAheadM});
    a_ = {a.x, a.y};
    const assets::HeightField heights(plain->buildings);
    for (float dx = -40; dx <= 40; dx += 4)
      for (float dy = -40; dy <= 40; dy += 4)
        ASSERT_LE(heights.height_at(a.x + dx, a.y + dy), 0.0f) << "a building stands near A";

    assets::BakedLayers L;
    L.origin = plain->manifest.origin;
    const auto lo = plain->map.corners_enu_m[0], hi = plain->map.corners_enu_m[2];
    L.grid = assets::grid_covering(std::min(double(lo.x), double(hi.x)), std::min(double(lo.y), double(hi.y)),
                                   std::max(double(lo.x), double(hi.x)), std::max(double(lo.y), double(hi.y)),
                                   2.5);
    assets::set_geographic_bounds(L);
    L.clamp_min_dbm = -120.0f;
    L.clamp_max_dbm = 0.0f;
    assets::LayerInfo li;
    li.ssid = "alpha";
    li.channel = 6;
    li.key = "alpha/ch6";
    li.band = assets::Band::k2g4;
    li.bssids = {*assets::parse_bssid("02:a1:b2:00:00:01")};
    li.method = "ground-truth";
    li.min_dbm = -100.0f;
    li.max_dbm = -40.0f;
    L.layers.push_back(li);
    for (int j = 0; j < L.grid.ny; ++j)
      for (int i = 0; i < L.grid.nx; ++i)
        L.values_dbm.push_back(float(cone_dbm({L.grid.x_m(i), L.grid.y_m(j)}, a_)));
    L.distance_m.assign(L.values_dbm.size(), 0.0f);
    json manifest = json::parse(std::ifstream(campus / "scene.json"));
    manifest["layers"] = "wifi.layers";
    std::ofstream(campus / "scene.json") << manifest.dump(2);
    ASSERT_TRUE(assets::write_layers(campus / "wifi.layers", L).ok());
    fs::last_write_time(campus / "wifi.layers", fs::file_time_type::clock::now() + std::chrono::seconds(10));

    auto scene = assets::load_scene(campus / "scene.json");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    scene_ = std::make_unique<assets::Scene>(std::move(scene).value());
    auto volume = app::default_scene_volume(*scene_);
    ASSERT_TRUE(volume.ok()) << volume.error().message();
    volume_ = std::make_unique<app::SceneVolume>(std::move(volume).value());

    // The widgets where the app draws them: the same tabs (the walkthrough always has a Planner
    // tab), the Slice tab opened.
    app::PanelUi ui;
    test::WalkthroughTabs tabs;
    tabs.attach(ui);
    ptf::PtfParams params = volume_->params;
    for (int i = 0; i < 2; ++i) ui.frame(1.0f / 90.0f, {}, true, params, volume_->layers, nullptr);
    const auto tab = ui.widget_rect("tab_slice");
    ASSERT_TRUE(tab);
    for (int down : {0, 1, 1, 0, 0, 0})
      ui.frame(1.0f / 90.0f, {true, tab->centre(), down != 0}, true, params, volume_->layers, nullptr);
    const auto clip = ui.widget_rect("slice_clip_on"), on = ui.widget_rect("slice_on");
    ASSERT_TRUE(clip && on);
    const app::PanelPlacement panel = app::place_in_front(kHead, {0.0f, 0.0f, -1.0f});
    auto at = [&](const app::WidgetRect& r) {
      // A checkbox's rectangle holds its box and label: aim at the box.
      const glm::vec2 box{r.min.x + 0.5f * (r.max.y - r.min.y), r.centre().y};
      return test::grip_aiming_at(kGrip, panel.point_at_pixel(box, glm::vec2(app::kPanelPx)));
    };
    const std::map<Aim, glm::quat> grips = {
        {Aim::kTab,
         test::grip_aiming_at(kGrip, panel.point_at_pixel(tab->centre(), glm::vec2(app::kPanelPx)))},
        {Aim::kClip, at(*clip)},
        {Aim::kSlice, at(*on)}};

    std::ofstream path(dir_ / "slice.txt");
    const auto steps = script();
    for (std::size_t f = 0; f < steps.size(); ++f)
      path << f / 90.0 << " head.pos=0,1.65,0 right.pos=0.2,1.3,-0.3 right.rot="
           << test::quat_text(grips.at(steps[f].aim)) << " left.menu=" << (steps[f].menu ? 1 : 0)
           << " right.trigger=" << (steps[f].trigger ? 1 : 0) << "\n";
    path.close();
    const auto run = test::run_scripted_walkthrough({.dir = dir_,
                                                     .scene = campus / "scene.json",
                                                     .path_file = dir_ / "slice.txt",
                                                     .eye_px = kEye,
                                                     .frames = kFrames,
                                                     .capture_frames = {kBase, kClipped, kSliced}});
    exit_code_ = run.exit_code;
    log_ = run.log;
  }
  static void TearDownTestSuite() {
    test::remove_output_if_passed(dir_);
    scene_.reset();
    volume_.reset();
  }

  static RgbImage capture(int f, int eye) {
    return load_rgb(test::capture_png(dir_ / "captures", test::capture_record(dir_ / "captures", f), eye));
  }
  static render::View eye_view(int f, int eye) {
    const json v = test::capture_record(dir_ / "captures", f)["layers"][0]["views"][eye];
    const test::CapturedEye e = test::captured_eye(v);
    return test::stage_eye_view(start_, e.pos_stage, e.rot_stage, e.fov);
  }
  std::vector<std::uint8_t> offline(int f, int eye, const ptf::PtfParams& p,
                                    const render::SliceSettings* s = nullptr) {
    if (!offline_) offline_ = std::make_unique<test::OfflineEyes>(ctx(), *scene_, volume_->layers, kEye);
    return offline_->render(eye_view(f, eye), p, nullptr, s);
  }
  static std::size_t differing(const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& rgba,
                               int tol) {
    return test::pixels_differing(rgb, 3, rgba, 4, std::size_t(kEye) * kEye, tol);
  }
  // The plane the tab places when the clip is ticked with none placed: 10 m in front of the head,
  // facing it (the head looks along stage −z).
  static ptf::PtfParams clipped_params() {
    ptf::PtfParams p = volume_->params;
    const glm::vec3 head = start_.to_enu(XrVector3f{kHead.x, kHead.y, kHead.z});
    const glm::vec3 ahead = start_.to_enu(XrVector3f{kHead.x, kHead.y, kHead.z - 1.0f}) - head;
    p.clip_plane_enu = app::clip_plane_facing(head + 10.0f * ahead, ahead, false);
    return p;
  }

  static fs::path dir_;
  static int exit_code_;
  static std::string log_;
  static app::StageFrame start_;
  static glm::dvec2 a_;
  static std::unique_ptr<assets::Scene> scene_;
  static std::unique_ptr<app::SceneVolume> volume_;
  std::unique_ptr<test::OfflineEyes> offline_;
};
fs::path XrSlice::dir_;
int XrSlice::exit_code_ = -1;
std::string XrSlice::log_;
app::StageFrame XrSlice::start_;
glm::dvec2 XrSlice::a_;
std::unique_ptr<assets::Scene> XrSlice::scene_;
std::unique_ptr<app::SceneVolume> XrSlice::volume_;

const std::size_t kPixels = std::size_t(kEye) * kEye;

}  // namespace

TEST_F(XrSlice, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_NE(log_.find("WiFi volume: 1 networks, baked layers"), std::string::npos) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
}

// Before any click the captures are the plain walkthrough's (the control for the two below).
TEST_F(XrSlice, BeforeTheClicksTheCapturesArePlain) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int eye = 0; eye < 2; ++eye)
    EXPECT_LT(differing(capture(kBase, eye).px, offline(kBase, eye, volume_->params), 8), kPixels / 500)
        << eye;
}

// Ticking the clip placed the plane 10 m ahead facing the user: the dome's front wall is gone
// (the capture is the clipped render, and differs from the unclipped one where the wall was).
TEST_F(XrSlice, TickingTheClipHidesTheVolumeBeforeThePlane) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int eye = 0; eye < 2; ++eye) {
    const RgbImage cap = capture(kClipped, eye);
    EXPECT_LT(differing(cap.px, offline(kClipped, eye, clipped_params()), 8), kPixels / 500) << eye;
    EXPECT_GT(differing(cap.px, offline(kClipped, eye, volume_->params), 8), kPixels / 20)
        << "eye " << eye << ": the volume before the plane is still drawn";
  }
}

// Ticking the slice drew it at 1.5 m (the clip still on): the capture is the offline render with
// the slice, and at the pixel whose ray meets the slice 3 m ahead its colour is the report's
// scale of the field there, over the scene at the slice's opacity.
TEST_F(XrSlice, TickingTheSliceDrawsTheReportColourAtTheFloorHeight) {
  ASSERT_EQ(exit_code_, 0) << log_;
  render::SliceSettings s;
  s.on = true;
  const ptf::PtfParams p = clipped_params();
  ptf::PtfParams nothing = p;  // the scene alone: no network shown
  nothing.networks[0].enabled = 0;
  for (int eye = 0; eye < 2; ++eye) {
    const RgbImage cap = capture(kSliced, eye);
    EXPECT_LT(differing(cap.px, offline(kSliced, eye, p, &s), 8), kPixels / 500) << eye;
    EXPECT_GT(differing(cap.px, offline(kSliced, eye, p), 8), kPixels / 10) << eye << ": no slice drawn";

    const render::View v = eye_view(kSliced, eye);
    const glm::vec3 target =
        start_.to_enu(XrVector3f{0.0f, 0.0f, -3.0f}) + glm::vec3(0.0f, 0.0f, p.ground_z_m + s.height_m);
    const glm::vec4 c = v.proj * v.T_view_enu * glm::vec4(target, 1.0f);
    const glm::ivec2 px((c.x / c.w * 0.5f + 0.5f) * kEye, (c.y / c.w * 0.5f + 0.5f) * kEye);
    const glm::vec2 ndc((float(px.x) + 0.5f) / kEye * 2.0f - 1.0f, (float(px.y) + 0.5f) / kEye * 2.0f - 1.0f);
    const glm::vec4 pn = glm::inverse(v.proj * v.T_view_enu) * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(pn) / pn.w - v.eye_enu_m);
    const float t = (p.ground_z_m + s.height_m - v.eye_enu_m.z) / dir.z;
    ASSERT_GT(t, 0.0f);
    const glm::vec3 hit = v.eye_enu_m + t * dir;
    const float dbm = volume_->layers.sample(0, glm::vec2(hit)) - p.falloff_db_per_m * s.height_m;
    const assets::Rgba ramp = assets::rssi_colour(dbm);
    const auto under = offline(kSliced, eye, nothing);
    const std::size_t i = std::size_t(px.y) * kEye + std::size_t(px.x);
    for (int ch = 0; ch < 3; ++ch) {
      const float lin = s.opacity * srgb_to_linear(ramp[std::size_t(ch)] / 255.0f) +
                        (1.0f - s.opacity) * srgb_to_linear(under[i * 4 + std::size_t(ch)] / 255.0f);
      const int want = to_srgb8(lin);
      EXPECT_NEAR(int(cap.px[i * 3 + std::size_t(ch)]), want, 2)
          << "eye " << eye << " pixel " << px.x << "," << px.y << " channel " << ch << ": " << dbm << " dBm";
    }
  }
}
