// @brief `wifixr report` with pins, as a user runs it: the scene folder's pins.geojson (or --pins
// FILE) listed as a table and drawn on the pins map; a broken pins file fails the report with
// its file, feature and reason, writing nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "assets/analysis/report.hpp"
#include "assets/bake/layers.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"
#include "run_command.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;
using wifixr::test::read_text;
using wifixr::test::write_text;

namespace {

constexpr const char* kOrigin = "38.9867,-76.94275";

wifixr::test::CommandRun wifixr_run(const std::string& args) {
  return wifixr::test::run_command(std::string(WIFIXR_EXE) + " " + args + " 2>&1");
}

class ReportPins : public ::testing::Test {
 protected:
  // One small scene per process: one building, a 100 m simulated survey baked at 4 m.
  static void SetUpTestSuite() {
    base_ = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("report-pins-" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_);
    write_text(
        base_ / "b.geojson",
        R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"building":"yes","height":"12"},)"
        R"("geometry":{"type":"Polygon","coordinates":[[[-76.9430,38.9865],[-76.9425,38.9865],[-76.9425,38.9869],)"
        R"([-76.9430,38.9869],[-76.9430,38.9865]]]}}]})");
    auto sim =
        wifixr_run("simulate-survey --campus blocks --origin " + std::string(kOrigin) +
                   " --sessions 1 --session-s 60 --size 100 --blocks 1 --out " + (base_ / "sim").string() +
                   " --bake " + (base_ / "layers.wfl").string() + " --cell 4m");
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    auto imp = wifixr_run("import-campus --geojson " + (base_ / "b.geojson").string() + " --origin " +
                          kOrigin + " --out " + (base_ / "scene").string() + " --map-px 64");
    ASSERT_EQ(imp.exit_code, 0) << imp.output;
    std::string manifest = read_text(base_ / "scene" / "scene.json");
    const auto at = manifest.find("\"buildings\"");
    ASSERT_NE(at, std::string::npos) << manifest;
    manifest.insert(at, "\"layers\": \"../layers.wfl\", ");
    write_text(base_ / "scene" / "scene.json", manifest);
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

  void SetUp() override {
    auto m = load_manifest(base_ / "scene" / "scene.json");
    ASSERT_TRUE(m.ok()) << m.error().message();
    frame_.emplace(m->origin);
    fs::remove(base_ / "scene" / kPinsFileName);
    out_ = base_ / ("out-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
  }

  wifixr::test::CommandRun report(const std::string& extra = "") {
    return wifixr_run("report --scene " + (base_ / "scene" / "scene.json").string() +
                      " --no-snapshots --out " + out_.string() + " " + extra);
  }

  std::vector<Pin> two_pins() {
    return {make_pin(*frame_, {-20.0, 15.0, 0.0}, PinCategory::kDeadZone, "no bars by the <b>bike</b> racks",
                     {{"net-a/ch1", -91.5}}, ""),
            make_pin(*frame_, {25.0, -10.0, 12.0}, PinCategory::kApCandidate, "roof mount here",
                     {{"net-a/ch1", -62.0}, {"net-b/ch6", -70.25}}, "channel net-b/ch6 11")};
  }

  // The pin's marker colour at its map position in map_pins.png.
  void expect_marker(const Pin& pin) {
    auto layers = read_layers(base_ / "layers.wfl");
    ASSERT_TRUE(layers.ok()) << layers.error().message();
    auto image = load_image(out_ / "map_pins.png");
    ASSERT_TRUE(image.ok()) << image.error().message();
    const glm::dvec2 px = map_plot_pixel(*layers, {pin.position_enu_m.x, pin.position_enu_m.y});
    const Rgba want = pin_colour(pin.category);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto x = static_cast<std::size_t>(px.x) + dx, y = static_cast<std::size_t>(px.y) + dy;
        ASSERT_LT(x, image->width);
        ASSERT_LT(y, image->height);
        const std::uint8_t* p = &image->pixels[(y * image->width + x) * 4];
        EXPECT_EQ((Rgba{p[0], p[1], p[2], 255}), want) << "at " << x << "," << y << " for " << pin.note;
      }
    }
  }

  static fs::path base_;
  std::optional<EnuFrame> frame_;
  fs::path out_;
};
fs::path ReportPins::base_;

TEST_F(ReportPins, TheSceneFoldersPinsAreListedAndDrawn) {
  const auto pins = two_pins();
  ASSERT_TRUE(write_pins(base_ / "scene" / kPinsFileName, pins).ok());
  const std::string before = read_text(base_ / "scene" / kPinsFileName);
  const auto r = report();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(out_ / "report.html");
  EXPECT_NE(html.find("<h2>Pins</h2>"), std::string::npos);
  EXPECT_NE(
      html.find("<td>1</td><td>dead zone</td><td>no bars by the &lt;b&gt;bike&lt;/b&gt; racks</td><td>" +
                pins[0].created_utc + "</td>"),
      std::string::npos)
      << html.substr(html.find("Pins"), 3000);
  EXPECT_NE(html.find("<td>2</td><td>AP candidate</td><td>roof mount here</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>net-b/ch6 dBm</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>-70.2</td><td>channel net-b/ch6 11</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>-91.5</td><td></td><td>none</td>"), std::string::npos);
  for (const Pin& p : pins) expect_marker(p);
  EXPECT_EQ(read_text(base_ / "scene" / kPinsFileName), before);  // an input: only read
}

TEST_F(ReportPins, PinsOptionOverridesTheSceneFolder) {
  ASSERT_TRUE(write_pins(base_ / "scene" / kPinsFileName, two_pins()).ok());
  const fs::path other = base_ / "other_pins.geojson";
  const std::vector<Pin> one = {
      make_pin(*frame_, {5.0, 30.0, 0.0}, PinCategory::kInterference, "microwave oven", {}, "")};
  ASSERT_TRUE(write_pins(other, one).ok());
  const auto r = report("--pins " + other.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_text(out_ / "report.html");
  EXPECT_NE(html.find("<td>1</td><td>interference</td><td>microwave oven</td>"), std::string::npos);
  EXPECT_EQ(html.find("roof mount here"), std::string::npos);
  expect_marker(one[0]);
}

TEST_F(ReportPins, NoPinsFileNoPinsSection) {
  const auto r = report();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(out_ / "report.html").find("<h2>Pins</h2>"), std::string::npos);
  EXPECT_FALSE(fs::exists(out_ / "map_pins.png"));
}

TEST_F(ReportPins, ABrokenPinsFileFailsTheReportWritingNothing) {
  ASSERT_TRUE(write_pins(base_ / "scene" / kPinsFileName, two_pins()).ok());
  std::string text = read_text(base_ / "scene" / kPinsFileName);
  text.replace(text.find("\"ap_candidate\""), 14, "\"apcandidate\"");
  write_text(base_ / "scene" / kPinsFileName, text);
  auto r = report();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("pins.geojson: feature 1: properties.category: unknown category 'apcandidate'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out_));
  EXPECT_EQ(read_text(base_ / "scene" / kPinsFileName), text);

  write_text(base_ / "bad.geojson", "{\"type\": \"FeatureCollection\",\n \"features\": [}\n");
  r = report("--pins " + (base_ / "bad.geojson").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.geojson:2:15: not valid JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out_));

  r = report("--pins " + (base_ / "missing.geojson").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("missing.geojson: pins file does not exist"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
