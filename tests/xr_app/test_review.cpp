// @brief The Review tab's pure logic (issue 19), no GPU: the tape measure, viewpoints, the jump
// helpers on Locomotion, the A/B switch's state, the marker geometry, and the tab itself through
// PanelUi over a PinStore (a good file and a broken one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <sstream>

#include "assets/analysis/pins.hpp"
#include "locomotion.hpp"
#include "panel/panel_review_tab.hpp"
#include "panel_ui_driver.hpp"
#include "review/ab_switch.hpp"
#include "review/review_markers.hpp"
#include "review/tape_measure.hpp"
#include "review/viewpoints.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using namespace wifixr;
using namespace wifixr::app;

namespace {

std::string slurp(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p, std::ios::binary).rdbuf();
  return s.str();
}

glm::vec3 head_forward_enu(const StageFrame& stage, float yaw) {
  return stage.R_enu_stage() * glm::vec3(-std::sin(yaw), 0.0f, -std::cos(yaw));
}

}  // namespace

// --- Tape measure ---------------------------------------------------------------------------

TEST(TapeMeasure, FirstClickIsAThenBThenANewMeasure) {
  TapeMeasure t;
  EXPECT_FALSE(t.a());
  t.click({1, 2, 0});
  ASSERT_TRUE(t.a());
  EXPECT_FALSE(t.b());
  EXPECT_FALSE(t.complete());
  t.click({4, 6, 2});
  ASSERT_TRUE(t.complete());
  EXPECT_EQ(*t.a(), glm::vec3(1, 2, 0));
  EXPECT_EQ(*t.b(), glm::vec3(4, 6, 2));
  t.click({9, 9, 9});  // a third click starts again
  EXPECT_EQ(*t.a(), glm::vec3(9, 9, 9));
  EXPECT_FALSE(t.b());
  t.clear();
  EXPECT_FALSE(t.a());
}

TEST(TapeMeasure, DistanceHeightAndTheNearestAccessPointFromA) {
  const std::vector<MeasureAp> aps = {{{10, 0, 3}, "far"}, {{0, 4, 3}, "near"}};
  const TapeReading r = tape_reading({0, 0, 0}, {3, 4, 12}, aps);
  EXPECT_FLOAT_EQ(r.distance_m, 13.0f);
  EXPECT_FLOAT_EQ(r.horizontal_m, 5.0f);
  EXPECT_FLOAT_EQ(r.height_difference_m, 12.0f);
  ASSERT_TRUE(r.nearest_ap_m);
  EXPECT_FLOAT_EQ(*r.nearest_ap_m, 5.0f);
  EXPECT_EQ(r.nearest_ap_label, "near");
  EXPECT_NE(tape_text(r).find("13.00 m"), std::string::npos) << tape_text(r);
  EXPECT_NE(tape_text(r).find("nearest AP 5.0 m from A (near)"), std::string::npos) << tape_text(r);
}

TEST(TapeMeasure, WithoutAnEstimateItSaysSo) {
  const TapeReading r = tape_reading({0, 0, 5}, {0, 2, 4}, {});
  EXPECT_FALSE(r.nearest_ap_m);
  EXPECT_FLOAT_EQ(r.height_difference_m, -1.0f);
  EXPECT_NE(tape_text(r).find("nearest AP: no estimate"), std::string::npos) << tape_text(r);
}

// --- Jumps on Locomotion --------------------------------------------------------------------

TEST(ReviewJump, StageFacingPutsTheHeadInFrontOfTheTargetLookingAtIt) {
  StageFrame now;
  now.origin_enu_m = {100, 50, 0};
  now.yaw_rad = 0.7f;
  now.scale = 500.0f;  // from tabletop mode: back to walking scale
  const glm::vec3 head{0.3f, 1.65f, -0.2f};
  const float yaw = 0.4f;
  const glm::vec3 pin{-20, 80, 6};  // on a roof
  const StageFrame s = stage_facing(now, pin, head, yaw, 3.0f);
  EXPECT_FLOAT_EQ(s.scale, 1.0f);
  EXPECT_FLOAT_EQ(s.yaw_rad, now.yaw_rad);
  EXPECT_FLOAT_EQ(s.origin_enu_m.z, 6.0f) << "the floor stands at the pin's height";
  const glm::vec3 h = s.to_enu(XrVector3f{head.x, head.y, head.z});
  const glm::vec2 to_pin = glm::vec2(pin) - glm::vec2(h);
  EXPECT_NEAR(glm::length(to_pin), 3.0f, 1e-3f);
  const glm::vec2 fwd = glm::normalize(glm::vec2(head_forward_enu(s, yaw)));
  EXPECT_NEAR(glm::dot(glm::normalize(to_pin), fwd), 1.0f, 1e-4f) << "the head looks at the pin";
}

TEST(ReviewJump, JumpToSetsTheStageAndTheTabletopState) {
  StageFrame start;
  Locomotion loco(start, nullptr, {0, 0, 0});
  StageFrame walk;
  walk.origin_enu_m = {5, 6, 0};
  walk.yaw_rad = 1.0f;
  loco.jump_to(walk);
  EXPECT_EQ(loco.stage().origin_enu_m, walk.origin_enu_m);
  EXPECT_FALSE(loco.tabletop());
  StageFrame table = walk;
  table.scale = 500.0f;
  table.origin_enu_m = {-100, -200, -450};
  loco.jump_to(table, walk);
  EXPECT_TRUE(loco.tabletop());
  ASSERT_TRUE(loco.walking_frame());
  EXPECT_EQ(loco.walking_frame()->origin_enu_m, walk.origin_enu_m);
  LocomotionInput in;
  in.tabletop_pressed = true;  // leaving tabletop mode returns to the saved walking frame
  loco.update(in);
  EXPECT_FALSE(loco.tabletop());
  EXPECT_EQ(loco.stage().origin_enu_m, walk.origin_enu_m);
  EXPECT_FLOAT_EQ(loco.stage().yaw_rad, 1.0f);
}

// --- Viewpoints -----------------------------------------------------------------------------

TEST(Viewpoints, SaveRestoreAndDelete) {
  const ptf::WifiLayers layers = ptf::default_campus_networks();
  ptf::PtfParams p = ptf::default_params(layers);
  p.iso_dbm = -61.0f;
  p.networks[1].enabled = 0;
  StageFrame st;
  st.origin_enu_m = {12, -30.5f, 0};
  Viewpoints list;
  list.add(make_viewpoint(st, std::nullopt, p, layers));
  ASSERT_EQ(list.list().size(), 1u);
  const Viewpoint& vp = list.list()[0];
  EXPECT_EQ(vp.stage.origin_enu_m, st.origin_enu_m);
  EXPECT_NE(viewpoint_summary(vp).find("E 12.0 N -30.5"), std::string::npos) << viewpoint_summary(vp);

  ptf::PtfParams later = ptf::default_params(layers);
  const auto back = restored_params(vp, later, layers);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->iso_dbm, -61.0f);
  EXPECT_EQ(back->networks[1].enabled, 0) << "the shown networks come back";

  // Other layers now (A/B or a what-if): a network the viewpoint names gets its saved look, one it
  // does not name keeps the current one.
  ptf::WifiLayers other = layers;
  other.networks[0].name = "planned1";
  later.networks[0].enabled = 0;
  later.networks[1].enabled = 1;
  const auto kept = restored_params(vp, later, other);
  ASSERT_TRUE(kept.ok()) << kept.error().message();
  EXPECT_EQ(kept->iso_dbm, -61.0f);
  EXPECT_EQ(kept->networks[0].enabled, 0) << "planned1 was not in the viewpoint: as it is now";
  EXPECT_EQ(kept->networks[1].enabled, 0) << "found by name: as it was saved";

  EXPECT_FALSE(list.remove(3));
  EXPECT_TRUE(list.remove(0));
  EXPECT_TRUE(list.list().empty());
}

// --- A/B ------------------------------------------------------------------------------------

TEST(AbSwitch, DisabledWithAReasonUntilAWhatIfThenLabelsWhatIsShown) {
  const ptf::WifiLayers a = ptf::default_campus_networks();
  AbSwitch ab(a);
  EXPECT_FALSE(ab.available());
  EXPECT_EQ(ab.label(), "A: as surveyed");
  EXPECT_NE(ab.reason().find("no what-if"), std::string::npos);
  ab.request_toggle();
  EXPECT_FALSE(ab.toggle_pending()) << "nothing to toggle to";
  ptf::WifiLayers b = a;
  b.networks.pop_back();
  ab.planner_swapped(b, "disable x/ch1");
  EXPECT_TRUE(ab.available());
  EXPECT_TRUE(ab.showing_b());
  EXPECT_EQ(ab.label(), "B: what-if disable x/ch1");
  EXPECT_EQ(ab.shown_what_if(), "disable x/ch1");
  EXPECT_EQ(ab.reason(), "");
  ab.request_toggle();
  EXPECT_TRUE(ab.toggle_pending());
  ab.planner_swapped(a, "");  // undo all: B is gone
  EXPECT_FALSE(ab.available());
  EXPECT_FALSE(ab.toggle_pending());
  EXPECT_EQ(ab.shown_what_if(), "");
}

// --- Markers --------------------------------------------------------------------------------

TEST(ReviewMarkers, SevenSegmentNumbersAndPinsAndTape) {
  std::vector<render::OverlayQuad> q;
  append_segment_text(q, "8", {0, 10, 1}, 1.0f, {0, 0, 1}, glm::vec3(1));
  EXPECT_EQ(q.size(), 7u);
  q.clear();
  append_segment_text(q, "1.7", {0, 10, 1}, 1.0f, {0, 0, 1}, glm::vec3(1));
  EXPECT_EQ(q.size(), 2u + 1u + 3u);
  // Glyphs run left to right as the viewer sees them (looking north: towards east).
  EXPECT_LT(q.front().corner_enu_m.x, q.back().corner_enu_m.x);
  q.clear();
  append_pin_marker(q, {0, 10, 0}, 2, pin_marker_colour(assets::PinCategory::kDeadZone), {0, 0, 1.6f});
  ASSERT_EQ(q.size(), 2u + 5u);  // pillar, head, "2"
  EXPECT_GT(q[0].color.r, 0.5f);
  EXPECT_LT(q[0].color.g, 0.1f) << "dead zone: magenta";
  q.clear();
  append_tape(q, {0, 5, 0}, std::nullopt, {0, 0, 1.6f});
  EXPECT_EQ(q.size(), 1u);
  append_tape(q, {0, 5, 0}, glm::vec3(0, 8, 0), {0, 0, 1.6f});
  EXPECT_EQ(q.size(), 1u + 3u + 5u + 1u + 6u);  // A; then A, B, line and "3.0"
}

// --- The tab over a PinStore ------------------------------------------------------------------

class ReviewTabTest : public test::PanelUiDriver, public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_output_dir(
        WIFIXR_TEST_OUTPUT_DIR,
        std::string("review-tab-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    ui_.set_review_tab(&tab_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  void open(const std::string* text) {
    if (text) std::ofstream(dir_ / "pins.geojson", std::ios::binary) << *text;
    store_.emplace(assets::PinStore::open(dir_ / "pins.geojson", frame_));
    tab_.set_context({&*store_, &viewpoints_, &ab_, nullptr, &frame_});
    click(rect("tab_review").centre());
  }
  ProbeReading probe_here(glm::vec3 p) { return probe_at(p, layers_, params_, frame_); }

  fs::path dir_;
  assets::EnuFrame frame_{assets::GeoPoint{52.0, 13.0, 40.0}};
  std::optional<assets::PinStore> store_;
  Viewpoints viewpoints_;
  AbSwitch ab_{ptf::default_campus_networks()};
  ReviewTab tab_;
};

TEST_F(ReviewTabTest, PinToolDropsAPinWithCategoryDbmAndWhatIf) {
  open(nullptr);
  click(rect("review_tool_pin").centre());
  EXPECT_EQ(tab_.tool(), ReviewTool::kPin);
  click(rect("review_category_2").centre());
  ab_.planner_swapped(layers_, "disable x/ch1");
  tab_.surface_click(probe_here({20, 30, 0}), layers_);
  ASSERT_EQ(store_->pins().size(), 1u) << tab_.message();
  const assets::Pin& pin = store_->pins()[0];
  EXPECT_EQ(pin.category, assets::PinCategory::kApCandidate);
  EXPECT_NEAR(pin.position_enu_m.x, 20.0, 1e-3);
  EXPECT_EQ(pin.what_if, "disable x/ch1");
  EXPECT_EQ(pin.dbm.size(), layers_.networks.size());
  EXPECT_NE(pin.note.find("strongest"), std::string::npos) << pin.note;
  auto on_disk = assets::read_pins(dir_ / "pins.geojson", frame_);
  ASSERT_TRUE(on_disk.ok()) << on_disk.error().message();
  ASSERT_EQ(on_disk->size(), 1u);
  frame({});
  ASSERT_TRUE(ui_.widget_text("review_pin_0"));
  EXPECT_NE(ui_.widget_text("review_pin_0")->find("#1 AP candidate"), std::string::npos)
      << *ui_.widget_text("review_pin_0");
  click(rect("review_pin_delete_0").centre());
  EXPECT_TRUE(store_->pins().empty());
  EXPECT_TRUE(assets::read_pins(dir_ / "pins.geojson", frame_)->empty());
}

TEST_F(ReviewTabTest, MeasureToolReadsOutTheDistance) {
  open(nullptr);
  click(rect("review_tool_measure").centre());
  tab_.surface_click(probe_here({0, 0, 0}), layers_);
  tab_.surface_click(probe_here({6, 8, 0}), layers_);
  frame({});
  ASSERT_TRUE(ui_.widget_text("review_measure"));
  EXPECT_EQ(ui_.widget_text("review_measure")->rfind("A-B 10.00 m (height +0.00 m", 0), 0u)
      << *ui_.widget_text("review_measure");
  EXPECT_NE(ui_.widget_text("review_measure")->find("no estimate"), std::string::npos);
  EXPECT_TRUE(store_->pins().empty()) << "measuring drops no pin";
}

TEST_F(ReviewTabTest, ABrokenPinsFileIsShownWithFileAndReasonDisablesPinsAndStaysByteIdentical) {
  const std::string broken = "{\"type\": \"FeatureCollection\", \"features\": [ {\"type\": \"Feature\",";
  open(&broken);
  frame({});
  const auto error = ui_.widget_text("review_pins_error");
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("pins.geojson"), std::string::npos) << *error;
  EXPECT_NE(error->find("not valid JSON"), std::string::npos) << *error;
  EXPECT_TRUE(ui_.widget_rect("review_set_aside"));
  click(rect("review_tool_pin").centre());
  EXPECT_EQ(tab_.tool(), ReviewTool::kNone) << "the pin tool is disabled";
  tab_.set_tool(ReviewTool::kPin);  // even if it were selected
  tab_.surface_click(probe_here({1, 1, 0}), layers_);
  EXPECT_NE(tab_.message().find("refused"), std::string::npos) << tab_.message();
  EXPECT_EQ(slurp(dir_ / "pins.geojson"), broken);
  frame({});
  EXPECT_EQ(tab_.tool(), ReviewTool::kNone);
}

TEST_F(ReviewTabTest, TheAbToggleIsDisabledWithoutAWhatIf) {
  open(nullptr);
  frame({});
  ASSERT_TRUE(ui_.widget_text("review_ab_reason"));
  click(rect("review_ab").centre());
  EXPECT_FALSE(ab_.toggle_pending());
  ab_.planner_swapped(layers_, "disable x/ch1");
  click(rect("review_ab").centre());
  EXPECT_TRUE(ab_.toggle_pending());
  EXPECT_EQ(*ui_.widget_text("review_ab_label"), "B: what-if disable x/ch1");
}

TEST_F(ReviewTabTest, SetAsideKeepsTheBrokenFileBesideAndStartsAnEmptyList) {
  const std::string broken = "not json at all\n";
  open(&broken);
  click(rect("review_set_aside").centre());
  EXPECT_TRUE(store_->writable()) << tab_.message();
  EXPECT_FALSE(fs::exists(dir_ / "pins.geojson"));
  std::vector<fs::path> aside;
  for (const auto& e : fs::directory_iterator(dir_))
    if (e.path().filename().string().rfind("pins.geojson.broken-", 0) == 0) aside.push_back(e.path());
  ASSERT_EQ(aside.size(), 1u) << tab_.message();
  EXPECT_EQ(slurp(aside[0]), broken) << "renamed, not rewritten";
  EXPECT_NE(tab_.message().find("set aside"), std::string::npos) << tab_.message();
  click(rect("review_tool_pin").centre());
  EXPECT_EQ(tab_.tool(), ReviewTool::kPin) << "the pin tool works again";
}

// --- viewpoints.json --------------------------------------------------------------------------

TEST(ViewpointsFile, SavedAfterEachChangeAndLoadedBackExactly) {
  const fs::path dir = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "review-viewpoints");
  const fs::path file = dir / kViewpointsFileName;
  const ptf::WifiLayers layers = ptf::default_campus_networks();
  ptf::PtfParams p = ptf::default_params(layers);
  p.iso_dbm = -61.25f;
  p.networks[0].enabled = 0;
  StageFrame walk;
  walk.origin_enu_m = {12.5f, -30.25f, 0.0f};
  walk.yaw_rad = 0.3f;
  StageFrame table = walk;
  table.scale = 500.0f;
  {
    Viewpoints v = Viewpoints::open(file);
    EXPECT_FALSE(v.load_error());
    EXPECT_TRUE(v.list().empty());
    v.add(make_viewpoint(walk, std::nullopt, p, layers));
    v.add(make_viewpoint(table, walk, p, layers));
    EXPECT_FALSE(v.save_error());
  }
  Viewpoints back = Viewpoints::open(file);
  ASSERT_FALSE(back.load_error()) << back.load_error()->message();
  ASSERT_EQ(back.list().size(), 2u);
  const Viewpoint& a = back.list()[0];
  EXPECT_EQ(a.stage.origin_enu_m, walk.origin_enu_m);
  EXPECT_EQ(a.stage.yaw_rad, walk.yaw_rad);
  EXPECT_FALSE(a.walking);
  const auto restored = restored_params(a, ptf::default_params(layers), layers);
  ASSERT_TRUE(restored.ok()) << restored.error().message();
  EXPECT_EQ(std::memcmp(&*restored, &p, sizeof p), 0) << "every saved setting comes back exactly";
  EXPECT_NE(slurp(file).find("\"iso_dbm\": -61.25"), std::string::npos) << "settings by name, as written";
  EXPECT_EQ(a.networks.size(), layers.networks.size());
  ASSERT_TRUE(back.list()[1].walking);
  EXPECT_EQ(back.list()[1].stage.scale, 500.0f);
  EXPECT_EQ(back.list()[1].walking->origin_enu_m, walk.origin_enu_m);
  EXPECT_TRUE(back.remove(0));
  EXPECT_EQ(Viewpoints::open(file).list().size(), 1u) << "written after a delete";
  fs::remove_all(dir);
}

TEST(ViewpointsFile, ABrokenFileIsReportedAndNeverOverwritten) {
  const fs::path dir = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "review-viewpoints-broken");
  const fs::path file = dir / kViewpointsFileName;
  const std::string broken = "{\"format\": \"wifixr-viewpoints\", \"version\": 1, \"viewpoints\": [{]}";
  std::ofstream(file, std::ios::binary) << broken;
  Viewpoints v = Viewpoints::open(file);
  ASSERT_TRUE(v.load_error());
  EXPECT_NE(v.load_error()->message().find("viewpoints.json"), std::string::npos)
      << v.load_error()->message();
  EXPECT_NE(v.load_error()->message().find("at line 1, column"), std::string::npos)
      << "a syntax error names its place: " << v.load_error()->message();
  const ptf::WifiLayers layers = ptf::default_campus_networks();
  v.add(make_viewpoint({}, std::nullopt, ptf::default_params(layers), layers));
  EXPECT_EQ(v.list().size(), 1u) << "kept for the session";
  EXPECT_EQ(slurp(file), broken);
  // A hand-edited setting of the wrong type: refused naming the viewpoint and the key.
  auto other = parse_viewpoints("v.json",
                                R"({"format": "wifixr-viewpoints", "version": 1, "viewpoints": [
      {"origin_enu_m": [0, 0, 0], "yaw_rad": 0, "scale": 1, "walking": null, "ptf": {"iso_dbm": "loud"},
       "networks": [], "channels_shown": 4294967295, "colour_by_channel": false,
       "clip_plane_enu": [0, 0, 0, 0]}]})");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message().find("viewpoint 1"), std::string::npos) << other.error().message();
  EXPECT_NE(other.error().message().find("iso_dbm"), std::string::npos) << other.error().message();
  fs::remove_all(dir);
}
