// @brief The panel's Planner tab end to end on the simulator (core + Vulkan validation on).
//
// The scene: a generated campus with two analytic networks written as its baked layers
// ("alpha/ch6" around A, 50 m ahead of the start; "beta/ch1" far off), F = −40 − 0.45·d dBm (so
// covered, ≥ −67 dBm, exactly within 60 m), and a survey of alpha's one AP at A (samples from
// the survey simulator's propagation model) so the planner estimates it. One scripted run:
//   1. the Planner tab is opened and "add virtual AP" clicked before the laser met the ground:
//      refused with a clear message;
//   2. "show access points" on, UI hidden: a marker stands at the estimated AP's pixel and
//      nowhere else differs from an offline render; off again: the marker is gone;
//   3. the laser meets the ground at P, "add virtual AP" (channel 6, 20 dBm) and "disable
//      network" (alpha) are clicked: the next captures match an offline render of the planner's
//      result (and not the base), and the metrics shown change as the fields say.
// The run passes --planner-in-frame: the fit and each what-if finish inside the frame that asks,
// so captures by frame number are deterministic (the background path: test_planner_background).
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "assets/analysis/footprints.hpp"
#include "assets/bake/layers.hpp"
#include "assets/scene/height_field.hpp"
#include "assets/scene/scene.hpp"
#include "assets/survey/propagation.hpp"
#include "assets/survey/simulate.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_ui.hpp"
#include "panel/planner_session.hpp"
#include "panel/pointer.hpp"
#include "panel/probe.hpp"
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
constexpr double kCell = 5.0, kCoverR = 60.0;
const glm::vec3 kHead{0.0f, 1.65f, 0.0f};
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};
const char* kAlphaBssid = "02:a1:b2:00:00:01";

// The script: what the right aim ray points at, and the buttons, per frame.
enum class Aim { kTab, kAdd, kMarkers, kGround, kDisable };
struct Step {
  Aim aim;
  bool menu = false, trigger = false;
};
// Frames to capture.
constexpr int kBase = 2, kMarkersOn = 14, kMarkersOff = 19, kAfter = 29;

std::vector<Step> script() {
  std::vector<Step> s(30, Step{Aim::kTab});
  auto click = [&](int first, Aim aim) {  // on the widget at `first`, pressed at +1, released at +2
    for (int f = first; f < first + 3; ++f) s[f].aim = aim;
    s[first + 1].trigger = true;
  };
  s[4].menu = true;  // show the UI
  click(4, Aim::kTab);
  click(7, Aim::kAdd);  // before any probe point: refused
  click(10, Aim::kMarkers);
  for (int f = 13; f < 15; ++f) s[f].aim = Aim::kMarkers;
  s[13].menu = true;  // hide: markers alone
  s[15].menu = true;  // show again (same place: the head has not moved)
  click(15, Aim::kMarkers);
  for (int f = 18; f < 20; ++f) s[f].aim = Aim::kMarkers;
  s[18].menu = true;  // hide
  s[20].menu = true;  // show, and point at the ground
  for (int f = 20; f < 22; ++f) s[f].aim = Aim::kGround;
  click(22, Aim::kAdd);
  click(25, Aim::kDisable);
  for (int f = 28; f < 30; ++f) s[f].aim = Aim::kDisable;
  s[28].menu = true;  // hide
  return s;
}

bool pixel_differs(const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& rgba, std::size_t i,
                   int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(rgb[i * 3 + c]) - int(rgba[i * 4 + c])) > tolerance) return true;
  return false;
}

std::size_t differing(const std::vector<std::uint8_t>& rgb, const std::vector<std::uint8_t>& rgba,
                      int tolerance) {
  return test::pixels_differing(rgb, 3, rgba, 4, std::size_t(kEye) * kEye, tolerance);
}

void aim_ray(const glm::quat& grip, glm::vec3& origin, glm::vec3& dir) {
  test::aim_ray(kGrip, grip, origin, dir);
}

double field_dbm(glm::dvec2 p, glm::dvec2 centre) {
  return std::max(-100.0, -40.0 - 0.45 * glm::length(p - centre));
}

class XrPlanner : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-planner");
    campus_ = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus_, "--seed 2 --trees 200 --map-px 512"));
    auto plain = assets::load_scene(campus_ / "scene.json");
    ASSERT_TRUE(plain.ok()) << plain.error().message();
    const assets::HeightField heights(plain->buildings);

    // A: the first open spot 40–120 m ahead (north) of the start; B: far to the south-east.
    start_.origin_enu_m = {plain->manifest.view.look_at_enu_m.x, plain->manifest.view.look_at_enu_m.y, 0.0f};
    bool found = false;
    for (float ahead = 40.0f; ahead < 120.0f && !found; ahead += 5.0f) {
      const glm::vec3 c = start_.to_enu(XrVector3f{0.0f, 0.0f, -ahead});
      bool open = true;
      for (float dx = -12; dx <= 12; dx += 3)
        for (float dy = -12; dy <= 12; dy += 3) open = open && heights.height_at(c.x + dx, c.y + dy) <= 0.0f;
      if (open) a_ = {c.x, c.y}, found = true;
    }
    ASSERT_TRUE(found) << "no open spot ahead of the start";
    b_ = glm::dvec2(start_.origin_enu_m.x, start_.origin_enu_m.y) + glm::dvec2(300.0, -300.0);

    // The baked layers: the map rectangle at 5 m.
    assets::BakedLayers L;
    L.origin = plain->manifest.origin;
    const auto lo = plain->map.corners_enu_m[0], hi = plain->map.corners_enu_m[2];
    L.grid = assets::grid_covering(std::min(double(lo.x), double(hi.x)), std::min(double(lo.y), double(hi.y)),
                                   std::max(double(lo.x), double(hi.x)), std::max(double(lo.y), double(hi.y)),
                                   kCell);
    assets::set_geographic_bounds(L);
    L.clamp_min_dbm = -120.0f;
    L.clamp_max_dbm = 0.0f;
    auto add_layer = [&](const char* ssid, int channel, glm::dvec2 centre, assets::Bssid bssid) {
      assets::LayerInfo li;
      li.ssid = ssid;
      li.channel = channel;
      li.key = std::string(ssid) + "/ch" + std::to_string(channel);
      li.band = assets::Band::k2g4;
      li.bssids = {bssid};
      li.method = "ground-truth";
      li.min_dbm = -100.0f;
      li.max_dbm = -40.0f;
      L.layers.push_back(li);
      for (int j = 0; j < L.grid.ny; ++j)
        for (int i = 0; i < L.grid.nx; ++i)
          L.values_dbm.push_back(float(field_dbm({L.grid.x_m(i), L.grid.y_m(j)}, centre)));
    };
    add_layer("alpha", 6, a_, *assets::parse_bssid(kAlphaBssid));
    add_layer("beta", 1, b_, *assets::parse_bssid("02:a1:b2:00:00:02"));
    L.distance_m.assign(L.values_dbm.size(), 0.0f);
    layers_ = L;

    // Alpha's AP surveyed on a ring of walks around A (the propagation model the planner fits).
    const assets::PropagationModel model(assets::footprints_from_mesh(plain->buildings).rings,
                                         assets::propagation_params(assets::SimulationOptions{}));
    const assets::Transmitter tx{{a_.x, a_.y, model.params().receiver_height_m + 2.0}, 18.0, 2437};
    fs::create_directories(campus_ / "survey");
    std::ofstream csv(campus_ / "survey" / "alpha.csv");
    csv << "WigleWifi-1.6,appRelease=test,model=test,release=1,device=test,display=test,board=test,brand="
           "test,star=Sol,"
           "body=3,subBody=0\n"
           "MAC,SSID,AuthMode,FirstSeen,Channel,Frequency,RSSI,CurrentLatitude,CurrentLongitude,"
           "AltitudeMeters,"
           "AccuracyMeters,RCOIs,MfgrId,Type\n";
    int n = 0;
    for (double r = 8.0; r <= 80.0; r += 8.0)
      for (int k = 0; k < 24; ++k, ++n) {
        const double t = 2.0 * M_PI * (k + 0.37 * r) / 24.0;
        const glm::dvec2 p = a_ + r * glm::dvec2(std::cos(t), std::sin(t));
        const auto g = plain->frame.to_geo({p.x, p.y, 0.0});
        char line[256];
        std::snprintf(
            line, sizeof line,
            "%s,alpha,[WPA2-PSK-CCMP][ESS],2026-04-14 10:%02d:%02d,6,2437,%d,%.7f,%.7f,10.0,3.0,,,WIFI\n",
            kAlphaBssid, (n / 60) % 60, n % 60, int(std::lround(model.rssi_dbm(tx, p.x, p.y))), g.lat_deg,
            g.lon_deg);
        csv << line;
      }
    csv.close();
    json manifest = json::parse(std::ifstream(campus_ / "scene.json"));
    manifest["layers"] = "wifi.layers";
    manifest["survey"] = {{"files", json::array({"survey/alpha.csv"})}};
    std::ofstream(campus_ / "scene.json") << manifest.dump(2);
    // Written last and dated ahead: the walkthrough must not re-bake them from the survey
    // (assets::ensure_scene_layers bakes when the layers are older than the manifest or survey).
    ASSERT_TRUE(assets::write_layers(campus_ / "wifi.layers", L).ok());
    fs::last_write_time(campus_ / "wifi.layers", fs::file_time_type::clock::now() + std::chrono::seconds(10));

    auto scene = assets::load_scene(campus_ / "scene.json");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    scene_ = std::make_unique<assets::Scene>(std::move(scene).value());
    auto volume = app::default_scene_volume(*scene_);
    ASSERT_TRUE(volume.ok()) << volume.error().message();
    volume_ = std::make_unique<app::SceneVolume>(std::move(volume).value());
    session_ = std::make_unique<app::PlannerSession>(*scene_, volume_->layers);
    ASSERT_TRUE(session_->ensure()) << session_->message();
    ASSERT_EQ(session_->access_points().size(), 1u);

    // The panel's widgets where the app will draw them (same code, same session state).
    app::PanelUi ui;
    test::WalkthroughTabs tabs(session_.get());
    tabs.attach(ui);
    ptf::PtfParams params = volume_->params;
    for (int i = 0; i < 2; ++i)
      ui.frame(1.0f / 90.0f, {}, true, params, volume_->layers, nullptr);  // tab bars settle a frame late
    const auto tab_rect = ui.widget_rect("tab_planner");
    ASSERT_TRUE(tab_rect);
    for (int down : {0, 1, 1, 0, 0, 0}) {
      app::PointerState p{true, tab_rect->centre(), down != 0};
      ui.frame(1.0f / 90.0f, p, true, params, volume_->layers, nullptr);
    }
    for (const char* id : {"planner_add_ap", "planner_markers", "planner_disable"}) {
      const auto r = ui.widget_rect(id);
      ASSERT_TRUE(r) << id << " (planner_markers " << bool(ui.widget_rect("planner_markers"))
                     << ", tab_networks " << bool(ui.widget_rect("tab_networks")) << ", net_enable_0 "
                     << bool(ui.widget_rect("net_enable_0")) << "): " << session_->message();
      rects_[id] = *r;
    }
    rects_["tab_planner"] = *tab_rect;

    const app::PanelPlacement panel = app::place_in_front(kHead, {0.0f, 0.0f, -1.0f});
    auto on_panel = [&](const char* id) {
      return panel.point_at_pixel(rects_[id].centre(), glm::vec2(app::kPanelPx));
    };
    // The ground point P: 3.5 m ahead, 2 m left (stage frame: y up), a ray below the panel.
    const glm::vec3 ground_stage{-2.0f, 0.0f, -3.5f};
    const glm::vec3 ground_enu = start_.to_enu(XrVector3f{ground_stage.x, ground_stage.y, ground_stage.z});
    ASSERT_LE(heights.height_at(ground_enu.x, ground_enu.y), 0.0f) << "P lies in a building";
    std::map<Aim, glm::quat> grips = {
        {Aim::kTab, test::grip_aiming_at(kGrip, on_panel("tab_planner"))},
        {Aim::kAdd, test::grip_aiming_at(kGrip, on_panel("planner_add_ap"))},
        {Aim::kMarkers, test::grip_aiming_at(kGrip, on_panel("planner_markers"))},
        {Aim::kDisable, test::grip_aiming_at(kGrip, on_panel("planner_disable"))},
        {Aim::kGround, test::grip_aiming_at(kGrip, ground_stage)}};
    {
      glm::vec3 o, d;
      aim_ray(grips[Aim::kGround], o, d);
      ASSERT_FALSE(app::hit_panel(panel, glm::vec2(app::kPanelPx), o, d))
          << "the ground ray passes the panel";
      const glm::vec3 oe = start_.to_enu(XrVector3f{o.x, o.y, o.z});
      const glm::vec3 de = glm::normalize(start_.to_enu(XrVector3f{o.x + d.x, o.y + d.y, o.z + d.z}) - oe);
      auto hit = app::ray_hit_ground(oe, de, heights, volume_->params.ground_z_m);
      ASSERT_TRUE(hit);
      probe_ = *hit;
      for (Aim a : {Aim::kTab, Aim::kAdd, Aim::kMarkers, Aim::kDisable}) {
        aim_ray(grips[a], o, d);
        ASSERT_TRUE(app::hit_panel(panel, glm::vec2(app::kPanelPx), o, d));
      }
    }

    std::ofstream path(dir_ / "planner.txt");
    const auto steps = script();
    for (std::size_t f = 0; f < steps.size(); ++f) {
      const glm::quat g = grips[steps[f].aim];
      path << f / 90.0 << " head.pos=0,1.65,0 right.pos=0.2,1.3,-0.3 right.rot=" << test::quat_text(g)
           << " left.menu=" << (steps[f].menu ? 1 : 0) << " right.trigger=" << (steps[f].trigger ? 1 : 0)
           << "\n";
    }
    path.close();
    const auto run =
        test::run_scripted_walkthrough({.dir = dir_,
                                        .scene = campus_ / "scene.json",
                                        .path_file = dir_ / "planner.txt",
                                        .eye_px = kEye,
                                        .frames = int(steps.size()),
                                        .capture_frames = {kBase, kMarkersOn, kMarkersOff, kAfter},
                                        .extra_args = "--planner-in-frame"});
    exit_code_ = run.exit_code;
    log_ = run.log;
  }
  static void TearDownTestSuite() {
    test::remove_output_if_passed(dir_);
    session_.reset();
    volume_.reset();
    scene_.reset();
  }

  static json view_json(int f, int eye) {
    return test::capture_record(dir_ / "captures", f)["layers"][0]["views"][eye];
  }
  static RgbImage capture(int f, int eye) {
    return load_rgb(test::capture_png(dir_ / "captures", test::capture_record(dir_ / "captures", f), eye));
  }
  static render::View eye_view(int f, int eye) {
    const test::CapturedEye e = test::captured_eye(view_json(f, eye));
    return test::stage_eye_view(start_, e.pos_stage, e.rot_stage, e.fov);
  }
  std::vector<std::uint8_t> offline(int f, int eye, const ptf::WifiLayers& layers,
                                    const ptf::PtfParams& params) {
    if (!offline_) offline_ = std::make_unique<test::OfflineEyes>(ctx(), *scene_, volume_->layers, kEye);
    return offline_->render(eye_view(f, eye), params, &layers);
  }
  // Pixel of an ENU point in frame f's eye (x right, y down), or nothing when behind.
  static std::optional<glm::vec2> project(int f, int eye, glm::vec3 p) {
    const render::View v = eye_view(f, eye);
    const glm::vec4 c = v.proj * v.T_view_enu * glm::vec4(p, 1.0f);
    if (c.w <= 0.0f) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    return glm::vec2((ndc.x * 0.5f + 0.5f) * kEye, (ndc.y * 0.5f + 0.5f) * kEye);
  }
  static std::vector<std::string> log_lines(const std::string& prefix) {
    return test::log_lines(log_, prefix);
  }
  static double number_after(const std::string& line, const std::string& what) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(what + " ([0-9.]+)"))) return -1.0;
    return std::stod(m[1]);
  }

  // The what-if the scripted walk adds: "planned1" on channel 6 (20 dBm) where the laser met the
  // ground.
  static assets::WhatIf scripted_virtual_ap() {
    assets::WhatIf add;
    add.kind = assets::WhatIf::Kind::kAddAp;
    add.ssid = "planned1";
    add.channel = 6;
    add.tx_power_dbm = 20.0;
    add.position_m = {probe_.x, probe_.y};
    return add;
  }

  static fs::path dir_, campus_;
  static int exit_code_;
  static std::string log_;
  static app::StageFrame start_;
  static glm::dvec2 a_, b_;
  static glm::vec3 probe_;
  static assets::BakedLayers layers_;
  static std::map<std::string, app::WidgetRect> rects_;
  static std::unique_ptr<assets::Scene> scene_;
  static std::unique_ptr<app::SceneVolume> volume_;
  static std::unique_ptr<app::PlannerSession> session_;
  std::unique_ptr<test::OfflineEyes> offline_;
};
fs::path XrPlanner::dir_, XrPlanner::campus_;
int XrPlanner::exit_code_ = -1;
std::string XrPlanner::log_;
app::StageFrame XrPlanner::start_;
glm::dvec2 XrPlanner::a_, XrPlanner::b_;
glm::vec3 XrPlanner::probe_;
assets::BakedLayers XrPlanner::layers_;
std::map<std::string, app::WidgetRect> XrPlanner::rects_;
std::unique_ptr<assets::Scene> XrPlanner::scene_;
std::unique_ptr<app::SceneVolume> XrPlanner::volume_;
std::unique_ptr<app::PlannerSession> XrPlanner::session_;

}  // namespace

TEST_F(XrPlanner, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_NE(log_.find("WiFi volume: 2 networks, baked layers"), std::string::npos) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
}

TEST_F(XrPlanner, TheEstimatedAccessPointIsNearTheSurveyedOne) {
  const auto& ap = session_->access_points().front();
  std::printf("estimated AP %.1f m from the true one (± %.1f m)\n", glm::length(ap.position_m - a_),
              ap.uncertainty_m);
  EXPECT_LT(glm::length(ap.position_m - a_), 3.0);
}

TEST_F(XrPlanner, AMarkerStandsAtTheEstimatedAccessPointAndGoesWhenSwitchedOff) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  const app::ApMarker m = session_->markers().front();
  for (int eye = 0; eye < 2; ++eye) {
    const auto base = project(kMarkersOn, eye, {m.position_enu_m.x, m.position_enu_m.y, 0.0f});
    const auto top = project(kMarkersOn, eye, m.position_enu_m);
    ASSERT_TRUE(base && top);
    const RgbImage on = capture(kMarkersOn, eye);
    const auto plain = offline(kMarkersOn, eye, volume_->layers, volume_->params);
    // Differences near the marker (its pillar from the ground to the AP), none elsewhere.
    const glm::vec2 lo = glm::min(*base, *top) - 10.0f, hi = glm::max(*base, *top) + 10.0f;
    std::size_t near = 0, far = 0;
    for (int y = 0; y < kEye; ++y)
      for (int x = 0; x < kEye; ++x) {
        if (!pixel_differs(on.px, plain, std::size_t(y) * kEye + x, 8)) continue;
        (x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y ? near : far)++;
      }
    EXPECT_GE(near, 12u) << "eye " << eye << ": no marker at (" << top->x << ", " << top->y << ")";
    EXPECT_LT(far, pixels / 500) << "eye " << eye << ": the capture differs away from the marker";
    // The AP's own pixel is the marker's (the pillar passes through it).
    const glm::ivec2 c(glm::round(*top + glm::vec2(0.0f, 1.0f)));
    bool hit = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        hit = hit || pixel_differs(on.px, plain, std::size_t(c.y + dy) * kEye + c.x + dx, 8);
    EXPECT_TRUE(hit) << "eye " << eye;
    EXPECT_LT(differing(capture(kMarkersOff, eye).px,
                        offline(kMarkersOff, eye, volume_->layers, volume_->params), 2),
              pixels / 500)
        << "eye " << eye << ": the marker is still drawn after switching it off";
  }
}

TEST_F(XrPlanner, AVirtualApAndADisabledNetworkChangeTheNextCapturesAsThePlannerPredicts) {
  ASSERT_EQ(exit_code_, 0) << log_;
  app::PlannerSession expected(*scene_, volume_->layers);
  ASSERT_TRUE(expected.ensure());
  ASSERT_TRUE(expected.apply(scripted_virtual_ap())) << expected.message();
  ASSERT_TRUE(expected.apply_text("disable alpha/ch6")) << expected.message();
  auto after_layers = expected.take_volume_layers();
  ASSERT_TRUE(after_layers);
  ptf::PtfParams after_params = volume_->params;
  app::rebind_networks(after_params, volume_->layers, *after_layers);
  const std::size_t pixels = std::size_t(kEye) * kEye;
  for (int eye = 0; eye < 2; ++eye) {
    const RgbImage after = capture(kAfter, eye);
    EXPECT_LT(differing(after.px, offline(kAfter, eye, *after_layers, after_params), 2), pixels / 500)
        << "eye " << eye;
    EXPECT_GT(differing(after.px, offline(kAfter, eye, volume_->layers, volume_->params), 2), pixels / 50)
        << "eye " << eye << ": the capture still shows the base layers";
  }
}

TEST_F(XrPlanner, TheMetricsShownChangeAsTheFieldsSay) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const auto lines = log_lines("planner: ");
  ASSERT_EQ(lines.size(), 2u) << log_;
  EXPECT_NE(lines[0].find("virtual AP 'planned1' on channel 6"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("alpha/ch6 disabled"), std::string::npos) << lines[1];

  // Before: two disjoint discs of radius 60 m are covered; everything else is dead.
  const assets::GridSpec& g = layers_.grid;
  double covered_a = 0, covered_b = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const glm::dvec2 p{g.x_m(i), g.y_m(j)};
      covered_a += field_dbm(p, a_) >= -67.0;
      covered_b += field_dbm(p, b_) >= -67.0;
    }
  const double cell = kCell * kCell, region = double(g.count()) * cell;
  const assets::Metrics* base = session_->metrics();
  ASSERT_TRUE(base);
  EXPECT_NEAR(base->dead_zone_area_m2, region - (covered_a + covered_b) * cell, 0.5);
  EXPECT_NEAR(covered_a * cell, M_PI * kCoverR * kCoverR, 0.05 * M_PI * kCoverR * kCoverR);

  const double dead_add = number_after(lines[0], "dead zones"),
               dead_dis = number_after(lines[1], "dead zones");
  const double co_add = number_after(lines[0], "co-channel"), co_dis = number_after(lines[1], "co-channel");
  // A virtual AP on alpha's channel, some 40–120 m from A: dead zones shrink, and where both are
  // audible (≥ −85 dBm) the two channel-6 networks contend.
  EXPECT_LT(dead_add, base->dead_zone_area_m2);
  EXPECT_GT(co_add, 0.0);
  EXPECT_EQ(assets::total_overlap_area_m2(*base), 0.0);
  // Alpha gone: only one channel-6 network is left, beta is on 1 (clear of 6): no overlap; the
  // dead zones grow by alpha's cells that neither the virtual AP nor beta covers.
  EXPECT_EQ(co_dis, 0.0);
  app::PlannerSession expected(*scene_, volume_->layers);
  ASSERT_TRUE(expected.ensure());
  ASSERT_TRUE(expected.apply(scripted_virtual_ap())) << expected.message();
  const assets::BakedLayers& with_virtual = *expected.layers();
  const float* virt = with_virtual.values(2);
  double only_alpha = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const glm::dvec2 p{g.x_m(i), g.y_m(j)};
      only_alpha += field_dbm(p, a_) >= -67.0 && field_dbm(p, b_) < -67.0 && virt[g.index(i, j)] < -67.0f;
    }
  EXPECT_NEAR(dead_dis - dead_add, only_alpha * cell, 1.0) << lines[0] << "\n" << lines[1];
  EXPECT_GT(only_alpha, 0.0);
}

TEST_F(XrPlanner, AWhatIfThatCannotBeDoneSaysWhyAndChangesNothing) {
  ASSERT_EQ(exit_code_, 0) << log_;
  // In the run: "add virtual AP" before the laser met the ground.
  const auto refused = log_lines("planner refused: ");
  ASSERT_EQ(refused.size(), 1u) << log_;
  EXPECT_NE(refused[0].find("point the laser at the ground first"), std::string::npos) << refused[0];
  // Through the same session: an unknown network, a channel outside the band, the last network.
  app::PlannerSession s(*scene_, volume_->layers);
  ASSERT_TRUE(s.ensure());
  const std::string before = s.summary();
  EXPECT_FALSE(s.apply_text("disable nosuch/ch6"));
  EXPECT_NE(s.message().find("unknown network 'nosuch/ch6'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("alpha/ch6"), std::string::npos)
      << "the message lists the known networks: " << s.message();
  EXPECT_FALSE(s.apply_text("channel alpha/ch6 40"));
  EXPECT_NE(s.message().find("not a 2.4GHz channel"), std::string::npos) << s.message();
  EXPECT_FALSE(s.apply_text("move 02:a1:b2:00:00:99 10,10"));
  EXPECT_NE(s.message().find("no access-point estimate"), std::string::npos) << s.message();
  EXPECT_FALSE(s.apply_text("channel alpha/ch6"));
  EXPECT_NE(s.message().find("expected"), std::string::npos) << s.message();
  ASSERT_TRUE(s.apply_text("disable beta/ch1"));
  EXPECT_FALSE(s.apply_text("disable alpha/ch6"));
  EXPECT_NE(s.message().find("last network"), std::string::npos) << s.message();
  EXPECT_EQ(s.changes().size(), 1u);
  EXPECT_TRUE(s.take_volume_layers());
  EXPECT_FALSE(s.take_volume_layers()) << "refused changes hand the volume nothing";
  s.reset();
  EXPECT_EQ(s.summary(), before);
}
