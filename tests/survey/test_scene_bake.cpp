// @brief The generated campus as survey geometry, the manifest's survey block, and the bake-once
// cache of a scene's layers (ensure_scene_layers).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "assets/bake/layers.hpp"
#include "assets/bake/scene_bake.hpp"
#include "assets/generate/campus_generator.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/survey/simulate.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(WIFIXR_TEST_OUTPUT_DIR) / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string manifest_text(const std::string& survey) {
  return R"({"format": "wifixr-scene", "version": 1, "origin": {"lat_deg": 38.9869, "lon_deg": -76.9426, "height_m": 0},
  "buildings": {"gltf": "b.glb"}, "trees": {"csv": "t.csv", "model": "t.glb"},
  "map": {"image": "m.png", "bounds": {"south_deg": 38.9842, "west_deg": -76.9461, "north_deg": 38.9896, "east_deg": -76.9391}},
  "layers": "wifi.layers")" +
         (survey.empty() ? std::string() : ", \"survey\": " + survey) + "}";
}

}  // namespace

TEST(GeneratedSurveyCampus, ApsStandInsideGeneratedBuildingsAndWalkersUseTheirPaths) {
  auto campus = generated_survey_campus(CampusOptions{});
  ASSERT_TRUE(campus.ok()) << campus.error().message();
  EXPECT_GE(campus->buildings.size(), 60u);  // at least one footprint per building
  EXPECT_DOUBLE_EQ(campus->max_x_m - campus->min_x_m, 1000.0);
  const RadioModel model(*campus, SimulationOptions{});
  for (const auto& ap : model.access_points()) {
    bool inside = false;
    for (const auto& b : campus->buildings) {
      if (inside_polygon(b.ring_m, {ap.position_m.x, ap.position_m.y})) {
        inside = true;
        EXPECT_LT(ap.position_m.z, b.height_m + 3.5) << "AP above its building";
      }
    }
    EXPECT_TRUE(inside) << "AP " << ap.ssid << " ch" << ap.channel << " is not inside a generated building";
  }
  // The walk graph is one connected network: a walker started anywhere reaches most of the campus.
  SimulationOptions o;
  o.sessions = 1;
  o.receivers = 1;
  o.session_s = 1800.0;
  o.truth_cell_m = 25.0;
  const fs::path dir = scratch("gen-campus-walk");
  auto sim = simulate_survey(*campus, o, dir);
  ASSERT_TRUE(sim.ok()) << sim.error().message();
  std::ifstream in(sim->csv_files[0]);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  const EnuFrame frame(campus->origin);
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  int rows = 0;
  PropagationModel walls(campus->buildings, {});
  int indoors = 0;
  while (std::getline(in, line)) {
    // lat, lon are fields 8 and 9 (0-based 7, 8) when the SSID has no comma (the BLE rows).
    if (line.find(",BLE") == std::string::npos) continue;
    std::vector<std::string> f;
    std::size_t p = 0;
    for (std::size_t q; (q = line.find(',', p)) != std::string::npos; p = q + 1)
      f.push_back(line.substr(p, q - p));
    const auto e = frame.to_enu({std::stod(f[7]), std::stod(f[8]), 0.0});
    lo_x = std::min(lo_x, e.x), hi_x = std::max(hi_x, e.x), lo_y = std::min(lo_y, e.y),
    hi_y = std::max(hi_y, e.y);
    indoors += walls.indoors({e.x, e.y}) ? 1 : 0;
    ++rows;
  }
  ASSERT_GT(rows, 40);
  EXPECT_GT(hi_x - lo_x, 300.0) << "the walk stays in one corner";
  EXPECT_GT(hi_y - lo_y, 300.0) << "the walk stays in one corner";
  EXPECT_LT(indoors, rows / 5) << "walkers (with GPS error) should be mostly outdoors on paths";
  fs::remove_all(dir);
}

TEST(ManifestSurveyBlock, ParsedResolvedAndWrittenBack) {
  const fs::path dir = scratch("manifest-survey");
  write(dir / "scene.json",
        manifest_text(
            R"({"files": ["survey/a.csv", "b.csv"], "key": "bssid", "cell_m": 4, "min_samples": 5})"));
  auto m = load_manifest(dir / "scene.json");
  ASSERT_TRUE(m.ok()) << m.error().message();
  ASSERT_TRUE(m->survey);
  ASSERT_EQ(m->survey->files.size(), 2u);
  EXPECT_EQ(m->survey->files[0], (dir / "survey/a.csv").lexically_normal());
  EXPECT_EQ(*m->survey->key, "bssid");
  EXPECT_EQ(*m->survey->cell_m, 4.0);
  EXPECT_EQ(*m->survey->min_samples, 5);
  EXPECT_FALSE(m->survey->smoothing_m2);
  ASSERT_TRUE(write_manifest(dir / "again.json", *m).ok());
  auto again = load_manifest(dir / "again.json");
  ASSERT_TRUE(again.ok()) << again.error().message();
  EXPECT_EQ(again->survey->files, m->survey->files);
  EXPECT_EQ(*again->survey->cell_m, 4.0);
  auto settings = read_scene_bake_settings(dir / "scene.json");
  ASSERT_TRUE(settings.ok());
  EXPECT_NEAR(settings->area.max_x_m - settings->area.min_x_m, 605.0, 10.0);
  EXPECT_EQ(*settings->min_samples, 5u);
  fs::remove_all(dir);
}

TEST(ManifestSurveyBlock, BadBlocksNameTheField) {
  const fs::path dir = scratch("manifest-survey-bad");
  const std::pair<const char*, const char*> cases[] = {
      {R"({"key": "ssid"})", "survey.files: required field missing"},
      {R"({"files": []})", "survey.files: expected a non-empty array"},
      {R"({"files": [3]})", "survey.files[0]: expected a non-empty path string"},
      {R"({"files": ["a.csv"], "key": "mac"})", "survey.key: expected"},
      {R"({"files": ["a.csv"], "cell_m": "2m"})", "survey.cell_m: expected a number, got string"},
      {R"({"files": ["a.csv"], "min_samples": 0})", "survey.min_samples: expected a positive integer"},
      {R"({"files": ["a.csv"], "smothing_m2": 3})", "survey.smothing_m2: unknown field"},
      {R"("a.csv")", "survey: expected an object, got string"},
  };
  for (const auto& [block, message] : cases) {
    write(dir / "scene.json", manifest_text(block));
    auto m = load_manifest(dir / "scene.json");
    ASSERT_FALSE(m.ok()) << block;
    EXPECT_NE(m.error().message().find(message), std::string::npos) << block << " → " << m.error().message();
    EXPECT_NE(m.error().message().find("scene.json"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(EnsureSceneLayers, BakesOnceThenUsesTheCacheAndRebakesWhenTheSurveyChanges) {
  const fs::path dir = scratch("ensure-layers");
  SurveyCampus campus = default_survey_campus({38.9869, -76.9426, 0.0}, 300.0, 2);
  SimulationOptions o;
  o.sessions = 2;
  o.session_s = 120.0;
  o.truth_cell_m = 10.0;
  auto sim = simulate_survey(campus, o, dir / "survey");
  ASSERT_TRUE(sim.ok()) << sim.error().message();
  write(dir / "scene.json",
        manifest_text(
            R"({"files": ["survey/session1_receiverA.csv", "survey/session2_receiverB.csv"], "cell_m": 8})"));
  auto m = load_manifest(dir / "scene.json");
  ASSERT_TRUE(m.ok()) << m.error().message();

  auto first = ensure_scene_layers(*m);
  ASSERT_TRUE(first.ok()) << first.error().message();
  EXPECT_EQ(*first, SceneLayersState::kBaked);
  auto layers = read_layers(dir / "wifi.layers");
  ASSERT_TRUE(layers.ok()) << layers.error().message();
  EXPECT_GE(layers->layers.size(), 5u);
  EXPECT_DOUBLE_EQ(layers->grid.cell_m, 8.0) << "the manifest's cell_m is used";
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "temp file left: " << e.path();

  const auto stamp = fs::last_write_time(dir / "wifi.layers");
  auto second = ensure_scene_layers(*m);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(*second, SceneLayersState::kCached);
  EXPECT_EQ(fs::last_write_time(dir / "wifi.layers"), stamp);

  fs::last_write_time(sim->csv_files[0], stamp + std::chrono::seconds(5));
  auto third = ensure_scene_layers(*m);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(*third, SceneLayersState::kBaked) << "a newer survey file is baked again";
  fs::remove_all(dir);
}

TEST(EnsureSceneLayers, MissingSurveyFileFailsAndWritesNothing) {
  const fs::path dir = scratch("ensure-layers-missing");
  write(dir / "scene.json", manifest_text(R"({"files": ["nope.csv"]})"));
  auto m = load_manifest(dir / "scene.json");
  ASSERT_TRUE(m.ok()) << m.error().message();
  auto r = ensure_scene_layers(*m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("nope.csv"), std::string::npos) << r.error().message();
  EXPECT_FALSE(fs::exists(dir / "wifi.layers"));
  write(dir / "plain.json", manifest_text(""));
  auto plain = load_manifest(dir / "plain.json");
  ASSERT_TRUE(plain.ok());
  auto state = ensure_scene_layers(*plain);
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(*state, SceneLayersState::kNoSurvey);
  fs::remove_all(dir);
}
