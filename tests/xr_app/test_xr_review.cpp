// @brief The panel's Review tab end to end on the simulator (issue 19; core + Vulkan validation on).
//
// The scene: a generated campus with two analytic networks written as its baked layers
// ("alpha/ch6" around A, 110 m ahead of the start; "beta/ch1" far off), F = −40 − 0.45·d dBm, no
// survey (so the planner has no AP estimates). One scripted walk (--planner-in-frame: the
// what-if finishes inside the frame that asks, so captures by frame number are deterministic):
//   1. Planner tab: the laser meets the ground at P0, "add virtual access point" (planned1, ch 6),
//      "disable network" (alpha); the UI is hidden for one capture and shown again;
//   2. Review tab: pin tool, category "dead zone", trigger on the ground at P1; category
//      "interference", trigger at P2; measure tool, trigger at P1 then P2; hide: capture kPins;
//   3. show, "save viewpoint", "go to" pin 1 (the user moves next to it), "jump" to the viewpoint;
//   4. the A/B toggle (to A: as surveyed); hide: capture kA (same place as kPins, which shows B).
// A second, short walk on a copy of the scene with a broken pins.geojson tries the pin tool.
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

#include "assets/analysis/pins.hpp"
#include "assets/bake/layers.hpp"
#include "assets/scene/height_field.hpp"
#include "assets/scene/scene.hpp"
#include "common/read_file.hpp"
#include "panel/panel_planner_tab.hpp"
#include "panel/panel_review_tab.hpp"
#include "panel/panel_ui.hpp"
#include "panel/planner_session.hpp"
#include "panel/pointer.hpp"
#include "panel/probe.hpp"
#include "render/view.hpp"
#include "review/ab_switch.hpp"
#include "review/viewpoints.hpp"
#include "run_command.hpp"
#include "scene_volume.hpp"
#include "walkthrough_panel.hpp"
#include "walkthrough_views.hpp"
#include "xr/stage_frame.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace wifixr;

namespace {

constexpr int kEye = 256;
constexpr double kCell = 5.0;
const glm::vec3 kHead{0.0f, 1.65f, 0.0f};
const glm::vec3 kGrip{0.2f, 1.3f, -0.3f};

// Ground points (stage frame, y up), each seen below the panel from the grip.
const glm::vec3 kP0{0.6f, 0.0f, -3.0f};   // the virtual AP
const glm::vec3 kP1{-2.0f, 0.0f, -3.5f};  // pin 1, measure A
const glm::vec3 kP2{1.6f, 0.0f, -2.4f};   // pin 2, measure B

// What the right aim ray points at (a panel widget or a ground point), per frame.
using Aim = std::string;
struct Step {
  Aim aim = "tab_review";
  bool menu = false, trigger = false;
};

struct Script {
  std::vector<Step> steps;
  std::map<std::string, int> marks;  ///< named frames
  void idle(int n, const Aim& aim) {
    for (int i = 0; i < n; ++i) steps.push_back({aim});
  }
  // Hover, pull (a panel click: ImGui's button is released on the third frame), release.
  void click(const Aim& aim) {
    steps.push_back({aim});
    steps.push_back({aim, false, true});
    steps.push_back({aim});
  }
  void menu(const Aim& aim) { steps.push_back({aim, true, false}); }
  void mark(const std::string& name) { marks[name] = int(steps.size()); }
};

Script review_script() {
  Script s;
  s.idle(1, "tab_planner");
  s.mark("base");  // as surveyed, no UI, no markers
  s.idle(1, "tab_planner");
  s.menu("tab_planner");  // show the UI
  s.click("tab_planner");
  s.idle(2, "P0");  // the probe point
  s.click("planner_add_ap");
  s.click("planner_disable");  // alpha (the tab's first network)
  s.menu("planner_add_ap");    // hide: the what-if's layers, no pins yet
  s.mark("no_pins");
  s.idle(1, "planner_add_ap");
  s.menu("tab_review");  // show again (same place: the head has not moved)
  s.click("tab_review");
  s.click("review_tool_pin");
  s.click("review_category_0");
  s.click("P1");
  s.click("review_category_1");
  s.click("P2");
  s.click("review_tool_measure");
  s.click("P1");
  s.click("P2");
  s.menu("review_save_viewpoint");  // hide: pins and tape alone
  s.mark("pins");
  s.idle(1, "review_save_viewpoint");
  s.menu("review_save_viewpoint");
  s.click("review_save_viewpoint");
  s.mark("saved");  // the frame after the click: the viewpoint holds this pose
  s.click("review_pin_goto_0");
  s.mark("at_pin");
  s.click("review_viewpoint_goto_0");
  s.mark("back");
  s.click("review_ab");
  s.menu("review_ab");  // hide: A at the same place as "pins"
  s.mark("a");
  s.idle(1, "review_ab");
  return s;
}

Script broken_script() {
  Script s;
  s.idle(2, "tab_review");
  s.menu("tab_review");
  s.click("tab_review");
  s.click("review_tool_pin");  // disabled
  s.click("P1");
  s.idle(1, "P1");
  return s;
}

void aim_ray(const glm::quat& grip, glm::vec3& origin, glm::vec3& dir) {
  test::aim_ray(kGrip, grip, origin, dir);
}

double field_dbm(glm::dvec2 p, glm::dvec2 centre) {
  return std::max(-100.0, -40.0 - 0.45 * glm::length(p - centre));
}

std::string slurp(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p, std::ios::binary).rdbuf();
  return s.str();
}

class XrReview : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-review");
    campus_ = dir_ / "campus";
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, campus_, "--seed 2 --trees 200 --map-px 512"));
    auto plain = assets::load_scene(campus_ / "scene.json");
    ASSERT_TRUE(plain.ok()) << plain.error().message();
    heights_ = std::make_unique<assets::HeightField>(plain->buildings);
    start_.origin_enu_m = {plain->manifest.view.look_at_enu_m.x, plain->manifest.view.look_at_enu_m.y, 0.0f};
    write_baked_layers(*plain);

    auto scene = assets::load_scene(campus_ / "scene.json");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    scene_ = std::make_unique<assets::Scene>(std::move(scene).value());
    auto volume = app::default_scene_volume(*scene_);
    ASSERT_TRUE(volume.ok()) << volume.error().message();
    volume_ = std::make_unique<app::SceneVolume>(std::move(volume).value());
    ASSERT_NO_FATAL_FAILURE(find_widgets());
    ASSERT_NO_FATAL_FAILURE(aim_at_ground());

    script_ = review_script();
    write_path(dir_ / "review.txt", script_);
    const auto run =
        test::run_scripted_walkthrough({.dir = dir_,
                                        .scene = campus_ / "scene.json",
                                        .path_file = dir_ / "review.txt",
                                        .eye_px = kEye,
                                        .frames = int(script_.steps.size()),
                                        .capture_frames = {script_.marks["base"], script_.marks["no_pins"],
                                                           script_.marks["pins"], script_.marks["a"]},
                                        .extra_args = "--planner-in-frame"});
    exit_code_ = run.exit_code;
    log_ = run.log;

    // The broken-file walk: a copy of the scene (layers dated ahead again), a pins file cut short.
    broken_dir_ = dir_ / "broken";
    fs::create_directories(broken_dir_);
    fs::copy(campus_, broken_dir_ / "campus", fs::copy_options::recursive);
    fs::remove(broken_dir_ / "campus" / "pins.geojson");
    fs::last_write_time(broken_dir_ / "campus" / "wifi.layers",
                        fs::file_time_type::clock::now() + std::chrono::seconds(10));
    broken_text_ = "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\",\n";
    std::ofstream(broken_dir_ / "campus" / "pins.geojson", std::ios::binary) << broken_text_;
    const Script b = broken_script();
    write_path(broken_dir_ / "broken.txt", b);
    const auto broken = test::run_scripted_walkthrough({.dir = broken_dir_,
                                                        .scene = broken_dir_ / "campus" / "scene.json",
                                                        .path_file = broken_dir_ / "broken.txt",
                                                        .eye_px = 64,
                                                        .frames = int(b.steps.size()),
                                                        .capture_frames = {},
                                                        .extra_args = "--planner-in-frame"});
    broken_exit_ = broken.exit_code;
    broken_log_ = broken.log;
  }
  static void TearDownTestSuite() {
    test::remove_output_if_passed(dir_);
    volume_.reset();
    scene_.reset();
    heights_.reset();
  }

  // Alpha around A (110 m ahead, north of the start: its dome stands in view), beta far to the south-east; 5
  // m cells over the map. Written last and dated ahead, so the walkthrough does not re-bake them.
  static void write_baked_layers(const assets::Scene& plain) {
    a_ = glm::dvec2(start_.to_enu(XrVector3f{0.0f, 0.0f, -110.0f}));
    b_ = glm::dvec2(start_.origin_enu_m) + glm::dvec2(300.0, -300.0);
    assets::BakedLayers L;
    L.origin = plain.manifest.origin;
    const auto lo = plain.map.corners_enu_m[0], hi = plain.map.corners_enu_m[2];
    L.grid = assets::grid_covering(std::min(double(lo.x), double(hi.x)), std::min(double(lo.y), double(hi.y)),
                                   std::max(double(lo.x), double(hi.x)), std::max(double(lo.y), double(hi.y)),
                                   kCell);
    assets::set_geographic_bounds(L);
    L.clamp_min_dbm = -120.0f;
    L.clamp_max_dbm = 0.0f;
    auto add_layer = [&](const char* ssid, int channel, glm::dvec2 centre) {
      assets::LayerInfo li;
      li.ssid = ssid;
      li.channel = channel;
      li.key = std::string(ssid) + "/ch" + std::to_string(channel);
      li.band = assets::Band::k2g4;
      li.method = "ground-truth";
      li.min_dbm = -100.0f;
      li.max_dbm = -40.0f;
      L.layers.push_back(li);
      for (int j = 0; j < L.grid.ny; ++j)
        for (int i = 0; i < L.grid.nx; ++i)
          L.values_dbm.push_back(float(field_dbm({L.grid.x_m(i), L.grid.y_m(j)}, centre)));
    };
    add_layer("alpha", 6, a_);
    add_layer("beta", 1, b_);
    L.distance_m.assign(L.values_dbm.size(), 0.0f);
    json manifest = json::parse(std::ifstream(campus_ / "scene.json"));
    manifest["layers"] = "wifi.layers";
    std::ofstream(campus_ / "scene.json") << manifest.dump(2);
    ASSERT_TRUE(assets::write_layers(campus_ / "wifi.layers", L).ok());
    fs::last_write_time(campus_ / "wifi.layers", fs::file_time_type::clock::now() + std::chrono::seconds(10));
  }

  // The panel's widgets where the app draws them: the same tabs over equivalent state (a
  // writable store holding a pin, a viewpoint, a what-if to compare).
  static void find_widgets() {
    app::PlannerSession session(*scene_, volume_->layers);
    ASSERT_TRUE(session.ensure()) << session.message();
    fs::create_directories(dir_ / "layout");
    auto store = assets::PinStore::open(dir_ / "layout" / "pins.geojson", scene_->frame);
    ASSERT_TRUE(
        store.add(assets::make_pin(scene_->frame, {0, 0, 0}, assets::PinCategory::kOther, "", {}, "")).ok());
    app::Viewpoints viewpoints;
    viewpoints.add(app::make_viewpoint({}, std::nullopt, volume_->params, volume_->layers));
    app::AbSwitch ab(volume_->layers);
    ab.planner_swapped(volume_->layers, "a what-if");
    app::PanelUi ui;
    test::WalkthroughTabs tabs(&session, {&store, &viewpoints, &ab, &session, &scene_->frame});
    tabs.attach(ui);
    ptf::PtfParams params = volume_->params;
    auto open_tab = [&](const char* tab) {
      for (int i = 0; i < 2; ++i) ui.frame(1.0f / 90.0f, {}, true, params, volume_->layers, nullptr);
      const auto r = ui.widget_rect(tab);
      ASSERT_TRUE(r) << tab;
      rects_[tab] = *r;
      for (int down : {0, 1, 1, 0, 0, 0})
        ui.frame(1.0f / 90.0f, {true, r->centre(), down != 0}, true, params, volume_->layers, nullptr);
    };
    ASSERT_NO_FATAL_FAILURE(open_tab("tab_planner"));
    for (const char* id : {"planner_add_ap", "planner_disable"}) {
      const auto r = ui.widget_rect(id);
      ASSERT_TRUE(r) << id << ": " << session.message();
      rects_[id] = *r;
    }
    ASSERT_NO_FATAL_FAILURE(open_tab("tab_review"));
    for (const char* id :
         {"review_tool_pin", "review_tool_measure", "review_category_0", "review_category_1",
          "review_save_viewpoint", "review_pin_goto_0", "review_viewpoint_goto_0", "review_ab"}) {
      const auto r = ui.widget_rect(id);
      ASSERT_TRUE(r) << id;
      rects_[id] = *r;
    }
  }

  // Grips aiming at each widget and ground point; the ground points' expected hits, from the
  // aim ray and the ground plane (open ground there: no building).
  static void aim_at_ground() {
    const app::PanelPlacement panel = app::place_in_front(kHead, {0.0f, 0.0f, -1.0f});
    for (const auto& [id, r] : rects_)
      grips_[id] = test::grip_aiming_at(kGrip, panel.point_at_pixel(r.centre(), glm::vec2(app::kPanelPx)));
    for (const auto& [name, p] : std::map<std::string, glm::vec3>{{"P0", kP0}, {"P1", kP1}, {"P2", kP2}}) {
      const glm::quat g = test::grip_aiming_at(kGrip, p);
      grips_[name] = g;
      glm::vec3 o, d;
      aim_ray(g, o, d);
      ASSERT_FALSE(app::hit_panel(panel, glm::vec2(app::kPanelPx), o, d)) << name << " passes the panel";
      const glm::vec3 oe = start_.to_enu(XrVector3f{o.x, o.y, o.z});
      const glm::vec3 de = glm::normalize(start_.to_enu(XrVector3f{o.x + d.x, o.y + d.y, o.z + d.z}) - oe);
      ASSERT_LT(de.z, 0.0f);
      const glm::vec3 hit = oe + (-oe.z / de.z) * de;  // the ground plane z = 0
      ASSERT_LE(heights_->height_at(hit.x, hit.y), 0.0f) << name << " lies in a building";
      hits_[name] = hit;
    }
  }

  static void write_path(const fs::path& file, const Script& s) {
    std::ofstream path(file);
    for (std::size_t f = 0; f < s.steps.size(); ++f) {
      const auto g = grips_.find(s.steps[f].aim);
      ASSERT_NE(g, grips_.end()) << s.steps[f].aim;
      path << f / 90.0 << " head.pos=0,1.65,0 right.pos=0.2,1.3,-0.3 right.rot=" << test::quat_text(g->second)
           << " left.menu=" << (s.steps[f].menu ? 1 : 0) << " right.trigger=" << (s.steps[f].trigger ? 1 : 0)
           << "\n";
    }
  }

  static test::RgbImage capture(int f, int eye) {
    return test::load_rgb(
        test::capture_png(dir_ / "captures", test::capture_record(dir_ / "captures", f), eye));
  }
  // Pixel of an ENU point in frame f's eye (x right, y down), or nothing when behind.
  static std::optional<glm::vec2> project(int f, int eye, glm::vec3 p) {
    const json view = test::capture_record(dir_ / "captures", f)["layers"][0]["views"][eye];
    const test::CapturedEye e = test::captured_eye(view);
    const render::View v = test::stage_eye_view(start_, e.pos_stage, e.rot_stage, e.fov);
    const glm::vec4 c = v.proj * v.T_view_enu * glm::vec4(p, 1.0f);
    if (c.w <= 0.0f) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    return glm::vec2((ndc.x * 0.5f + 0.5f) * kEye, (ndc.y * 0.5f + 0.5f) * kEye);
  }
  // Pixels of frames f and g that differ (any channel by more than 8), inside [lo, hi] and outside.
  static std::pair<std::size_t, std::size_t> differing(int f, int g, int eye, glm::vec2 lo, glm::vec2 hi) {
    const test::RgbImage a = capture(f, eye), b = capture(g, eye);
    std::size_t in = 0, out = 0;
    for (int y = 0; y < kEye; ++y)
      for (int x = 0; x < kEye; ++x) {
        const std::size_t i = (std::size_t(y) * kEye + std::size_t(x)) * 3;
        bool d = false;
        for (int c = 0; c < 3; ++c) d = d || std::abs(int(a.px[i + c]) - int(b.px[i + c])) > 8;
        if (d) (x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y ? in : out)++;
      }
    return {in, out};
  }
  static glm::vec3 traced_head(int frame) {
    std::ifstream trace(dir_ / "trace.jsonl");
    for (std::string line; std::getline(trace, line);) {
      const json t = json::parse(line);
      if (t["frame"].get<int>() == frame)
        return {t["head_enu_m"][0].get<float>(), t["head_enu_m"][1].get<float>(),
                t["head_enu_m"][2].get<float>()};
    }
    ADD_FAILURE() << "no trace line for frame " << frame;
    return glm::vec3(NAN);
  }

  static fs::path dir_, campus_, broken_dir_;
  static int exit_code_, broken_exit_;
  static std::string log_, broken_log_, broken_text_;
  static Script script_;
  static app::StageFrame start_;
  static glm::dvec2 a_, b_;
  static std::map<std::string, app::WidgetRect> rects_;
  static std::map<std::string, glm::quat> grips_;
  static std::map<std::string, glm::vec3> hits_;
  static std::unique_ptr<assets::HeightField> heights_;
  static std::unique_ptr<assets::Scene> scene_;
  static std::unique_ptr<app::SceneVolume> volume_;
};
fs::path XrReview::dir_, XrReview::campus_, XrReview::broken_dir_;
int XrReview::exit_code_ = -1, XrReview::broken_exit_ = -1;
std::string XrReview::log_, XrReview::broken_log_, XrReview::broken_text_;
Script XrReview::script_;
app::StageFrame XrReview::start_;
glm::dvec2 XrReview::a_, XrReview::b_;
std::map<std::string, app::WidgetRect> XrReview::rects_;
std::map<std::string, glm::quat> XrReview::grips_;
std::map<std::string, glm::vec3> XrReview::hits_;
std::unique_ptr<assets::HeightField> XrReview::heights_;
std::unique_ptr<assets::Scene> XrReview::scene_;
std::unique_ptr<app::SceneVolume> XrReview::volume_;

}  // namespace

TEST_F(XrReview, RunEndsCleanlyWithNoValidationReports) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_NE(log_.find("WiFi volume: 2 networks, baked layers"), std::string::npos) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
  EXPECT_EQ(test::log_lines(log_, "review refused").size(), 0u) << log_;
}

TEST_F(XrReview, ThePinsFileHoldsBothPinsWhereThePointerHit) {
  ASSERT_EQ(exit_code_, 0) << log_;
  auto pins = assets::read_pins(campus_ / "pins.geojson", scene_->frame);
  ASSERT_TRUE(pins.ok()) << pins.error().message() << "\n" << log_;
  ASSERT_EQ(pins->size(), 2u) << log_;
  const std::pair<const char*, assets::PinCategory> want[2] = {{"P1", assets::PinCategory::kDeadZone},
                                                               {"P2", assets::PinCategory::kInterference}};
  for (std::size_t i = 0; i < 2; ++i) {
    const assets::Pin& p = (*pins)[i];
    const glm::vec3 hit = hits_[want[i].first];
    EXPECT_LT(glm::length(glm::vec3(p.position_enu_m) - hit), 0.5f) << "pin " << i + 1;
    EXPECT_EQ(p.category, want[i].second) << "pin " << i + 1;
    // Every network the volume shows after the what-if: the virtual AP's and beta (alpha is off).
    EXPECT_EQ(p.dbm.size(), 2u) << "pin " << i + 1;
    EXPECT_FALSE(p.dbm.count("alpha/ch6")) << "pin " << i + 1;
    ASSERT_TRUE(p.dbm.count("beta/ch1")) << "pin " << i + 1;
    EXPECT_NEAR(p.dbm.at("beta/ch1"), field_dbm(glm::dvec2(hit), b_), 1.0) << "pin " << i + 1;
    EXPECT_NE(p.what_if.find("virtual AP 'planned1' on channel 6"), std::string::npos) << p.what_if;
    EXPECT_NE(p.what_if.find("; "), std::string::npos) << "both changes: " << p.what_if;
    EXPECT_NE(p.what_if.find("alpha/ch6"), std::string::npos) << p.what_if;
    EXPECT_NE(p.note.find("strongest"), std::string::npos) << p.note;
  }
}

TEST_F(XrReview, TheReportListsThePins) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const fs::path out = dir_ / "report";
  const auto r =
      test::run_command(std::string(WIFIXR_EXE) + " report --scene " + (campus_ / "scene.json").string() +
                        " --no-snapshots --no-suggestion --out " + out.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("<h2>Pins</h2>"), std::string::npos);
  EXPECT_NE(html.find("dead zone"), std::string::npos);
  EXPECT_NE(html.find("interference"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "map_pins.png"));
}

TEST_F(XrReview, TheCapturesShowTheMarkersWhereThePinsStand) {
  ASSERT_EQ(exit_code_, 0) << log_;
  for (int eye = 0; eye < 2; ++eye)
    for (const char* name : {"P1", "P2"}) {
      const glm::vec3 p = hits_[name];
      const auto base = project(script_.marks["pins"], eye, p);
      const auto top = project(script_.marks["pins"], eye, p + glm::vec3(0.0f, 0.0f, 2.5f));
      ASSERT_TRUE(base && top);
      const glm::vec2 lo = glm::min(*base, *top) - 6.0f, hi = glm::max(*base, *top) + 6.0f;
      const auto [in, out] = differing(script_.marks["no_pins"], script_.marks["pins"], eye, lo, hi);
      EXPECT_GE(in, 30u) << "eye " << eye << ": no marker at " << name << " (" << top->x << ", " << top->y
                         << ")";
    }
}

TEST_F(XrReview, TheMeasureReadsTheDistanceBetweenTheHitsAndTheVirtualAp) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const auto lines = test::log_lines(log_, "review: measure ");
  ASSERT_EQ(lines.size(), 2u) << log_;  // A, then the reading
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(lines[1], m, std::regex("^review: measure ([0-9.]+) m \\(height ([-+0-9.]+) m")))
      << lines[1];
  EXPECT_NEAR(std::stod(m[1]), glm::length(hits_["P2"] - hits_["P1"]), 0.5) << lines[1];
  EXPECT_NEAR(std::stod(m[2]), 0.0, 0.1) << lines[1];
  // The nearest AP is the virtual one, on the ground point P0 (at its antenna height).
  app::PlannerSession expected(*scene_, volume_->layers);
  ASSERT_TRUE(expected.ensure());
  assets::WhatIf add;
  add.kind = assets::WhatIf::Kind::kAddAp;
  add.ssid = "planned1";
  add.channel = 6;
  add.tx_power_dbm = 20.0;
  add.position_m = {hits_["P0"].x, hits_["P0"].y};
  ASSERT_TRUE(expected.apply(add)) << expected.message();
  std::optional<glm::vec3> ap;
  for (const app::ApMarker& mk : expected.markers())
    if (mk.label.find("planned1") != std::string::npos) ap = mk.position_enu_m;
  ASSERT_TRUE(ap);
  ASSERT_TRUE(std::regex_search(lines[1], m, std::regex("nearest AP ([0-9.]+) m from A"))) << lines[1];
  EXPECT_NEAR(std::stod(m[1]), glm::length(*ap - hits_["P1"]), 0.5) << lines[1];
}

TEST_F(XrReview, AfterTheJumpBackTheHeadIsWhereTheViewpointWasSaved) {
  ASSERT_EQ(exit_code_, 0) << log_;
  const glm::vec3 saved = traced_head(script_.marks["saved"]);
  const glm::vec3 at_pin = traced_head(script_.marks["at_pin"]);
  const glm::vec3 back = traced_head(script_.marks["back"]);
  EXPECT_NEAR(glm::length(glm::vec2(at_pin) - glm::vec2(hits_["P1"])), 3.0f, 0.05f)
      << "go to: 3 m from pin 1";
  EXPECT_GT(glm::length(at_pin - saved), 0.5f) << "go to moved the user";
  EXPECT_LT(glm::length(back - saved), 1e-3f) << "jump back restores the head's pose";
  EXPECT_EQ(test::log_lines(log_, "review: viewpoint 1 saved").size(), 1u) << log_;
  EXPECT_EQ(test::log_lines(log_, "review: jumped to viewpoint 1").size(), 1u) << log_;
  // The viewpoint is in the scene folder's viewpoints.json too, with the stage it was saved at.
  auto file = read_file(campus_ / app::kViewpointsFileName);
  ASSERT_TRUE(file.ok()) << file.error().message();
  auto saved_list = app::parse_viewpoints("viewpoints.json", *file);
  ASSERT_TRUE(saved_list.ok()) << saved_list.error().message();
  ASSERT_EQ(saved_list->size(), 1u);
  const auto traced = test::traced_stage(dir_ / "trace.jsonl", script_.marks["saved"]);
  ASSERT_TRUE(traced);
  EXPECT_LT(glm::length((*saved_list)[0].stage.origin_enu_m - traced->origin_enu_m), 1e-3f);
  EXPECT_FALSE((*saved_list)[0].walking);
}

TEST_F(XrReview, TheAbToggleShowsTheSurveyedLayersWhereTheWhatIfChangedThem) {
  ASSERT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(test::log_lines(log_, "review: A/B shows A: as surveyed").size(), 1u) << log_;
  const std::size_t pixels = std::size_t(kEye) * kEye;
  const int base = script_.marks["base"], no_pins = script_.marks["no_pins"], b = script_.marks["pins"],
            a = script_.marks["a"];
  for (int eye = 0; eye < 2; ++eye) {
    // The markers' pixels: where B with them differs from B without them.
    const test::RgbImage cb = capture(b, eye), cn = capture(no_pins, eye), c0 = capture(base, eye),
                         ca = capture(a, eye);
    auto differs = [](const test::RgbImage& x, const test::RgbImage& y, std::size_t i) {
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(x.px[i * 3 + c]) - int(y.px[i * 3 + c])) > 8) return true;
      return false;
    };
    std::size_t a_vs_base = 0, b_vs_base = 0, a_vs_b = 0, unmarked = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
      if (differs(cb, cn, i)) continue;  // a marker
      ++unmarked;
      a_vs_base += differs(ca, c0, i);
      b_vs_base += differs(cb, c0, i);
      a_vs_b += differs(ca, cb, i);
    }
    ASSERT_GT(unmarked, pixels / 2);
    // Off the markers A is the walk's first frame again (the surveyed layers, before the what-if)
    // and B is not: the toggle swapped what the volume draws, at the same place.
    EXPECT_LT(a_vs_base, pixels / 500) << "eye " << eye << ": A is not the surveyed layers";
    EXPECT_GT(b_vs_base, pixels / 50) << "eye " << eye << ": the what-if changed nothing in view";
    EXPECT_GT(a_vs_b, pixels / 50) << "eye " << eye << ": A looks like B";
  }
}

TEST_F(XrReview, ABrokenPinsFileIsNamedWithItsReasonAndLeftByteIdentical) {
  ASSERT_EQ(broken_exit_, 0) << broken_log_;
  EXPECT_NE(broken_log_.find("pins.geojson"), std::string::npos) << broken_log_;
  EXPECT_NE(broken_log_.find("not valid JSON"), std::string::npos) << broken_log_;
  EXPECT_EQ(test::log_lines(broken_log_, "review: pin ").size(), 0u) << broken_log_;
  EXPECT_EQ(slurp(broken_dir_ / "campus" / "pins.geojson"), broken_text_);
}
