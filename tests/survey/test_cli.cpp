// @brief The survey/bake subcommands end to end: messages, exit codes 0/1/2, nothing half-written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "assets/bake/layers.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int rc = -1;
  std::string out;
};

Run run_cli(const std::string& args) {
  Run r;
  const std::string cmd = std::string(WIFIXR_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string data(const char* name) {
  return (fs::path(WIFIXR_TEST_DATA_DIR) / "survey" / name).string();
}
fs::path out(const char* name) {
  return fs::path(WIFIXR_TEST_OUTPUT_DIR) / "cli" / name;
}

}  // namespace

TEST(SurveyCli, SurveyInfoSummarises) {
  auto r = run_cli("survey-info " + data("wigle16_quirks.csv") + " " + data("kismet_export.csv"));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("rows read: 27"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept: 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wigle16_quirks.csv:14: rssi_out_of_range: 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("networks by ssid+channel"), std::string::npos) << r.out;
}

TEST(SurveyCli, BadInputsGiveClearMessagesAndExitCodes) {
  struct Case {
    std::string args;
    int rc;
    const char* needle;
  };
  const Case cases[] = {
      {"survey-info " + data("wrong_header.csv"), 1, "not a WiGLE survey CSV"},
      {"survey-info " + data("binary_garbage.bin"), 1, "not a WiGLE survey CSV"},
      {"survey-info " + data("all_rejected.csv"), 1, "no usable WiFi samples"},
      {"survey-info " + data("header_only.csv"), 1, "no usable WiFi samples"},
      {"survey-info missing_file.csv", 1, "cannot open"},
      {"survey-info --key colour " + data("wigle16_quirks.csv"), 2, "--key"},
      {"survey-info", 2, "files"},
      {"bake " + data("wigle16_quirks.csv") + " --cell abc --out x.wfl", 2, "--cell"},
      {"bake " + data("wigle16_quirks.csv") + " --method magic --out x.wfl", 2, "--method"},
      {"bake " + data("wigle16_quirks.csv"), 2, "--out is required"},
  };
  for (const auto& c : cases) {
    auto r = run_cli(c.args);
    EXPECT_EQ(r.rc, c.rc) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.args << "\n" << r.out;
  }
}

TEST(SurveyCli, BakeThatCannotMakeAnythingWritesNothing) {
  fs::create_directories(out(""));
  const fs::path layers = out("nothing.wfl");
  fs::remove(layers);
  struct Case {
    std::string files;
    std::string extra;
    const char* needle;
  };
  const Case cases[] = {
      {data("header_only.csv"), "", "no usable WiFi samples"},
      {data("all_rejected.csv"), "", "no usable WiFi samples"},
      {data("wigle16_quirks.csv"), "--ssid 'nothing*'", "no networks left after the filters"},
      {data("wigle16_quirks.csv"), "", "1 sample(s)"},  // every network has one sample
      {data("wrong_header.csv"), "", "not a WiGLE survey CSV"},
  };
  for (const auto& c : cases) {
    auto r = run_cli("bake " + c.files + " " + c.extra + " --out " + layers.string() + " --geotiff " +
                     out("tif").string());
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(layers)) << c.files;
    EXPECT_FALSE(fs::exists(out("tif"))) << c.files;
  }
}

TEST(SurveyCli, SimulateAndBakeProduceReadableLayers) {
  const fs::path dir = out("sim");
  fs::remove_all(dir);
  auto r = run_cli("simulate-survey --campus blocks --out " + dir.string() +
                   " --sessions 2 --session-s 120 --bake " + (dir / "layers.wfl").string() +
                   " --cell 4m --geotiff " + (dir / "tif").string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "session1_receiverA.csv"));
  EXPECT_TRUE(fs::exists(dir / "session2_receiverB.csv"));
  auto layers = wifixr::assets::read_layers(dir / "layers.wfl");
  ASSERT_TRUE(layers.ok()) << layers.error().message();
  EXPECT_GE(layers->layers.size(), 5u);
  EXPECT_DOUBLE_EQ(layers->grid.cell_m, 4.0);
  std::size_t tifs = 0;
  for (const auto& e : fs::directory_iterator(dir / "tif")) tifs += e.path().extension() == ".tif" ? 1 : 0;
  EXPECT_EQ(tifs, layers->layers.size()) << "one GeoTIFF per network";
  // Baking the written files again through `wifixr bake` gives the same layers file.
  auto again = run_cli("bake " + (dir / "session1_receiverA.csv").string() + " " +
                       (dir / "session2_receiverB.csv").string() + " --cell 4m --margin 0 --out " +
                       (dir / "again.wfl").string());
  EXPECT_EQ(again.rc, 0) << again.out;
  EXPECT_NE(again.out.find("baked"), std::string::npos);
  // A scene manifest can name the survey files, the bake settings and the output.
  {
    std::ofstream scene(dir / "scene.json");
    scene << R"({"format": "wifixr-scene", "version": 1,
                 "origin": {"lat_deg": 38.9869, "lon_deg": -76.9426, "height_m": 0},
                 "buildings": {"gltf": "buildings.glb"}, "trees": {"csv": "trees.csv", "model": "tree.glb"},
                 "map": {"image": "map.png", "bounds": {"south_deg": 38.9842, "west_deg": -76.9461,
                                                        "north_deg": 38.9896, "east_deg": -76.9391}},
                 "layers": "wifi.layers",
                 "survey": {"files": ["session1_receiverA.csv", "session2_receiverB.csv"],
                            "cell_m": 5.0, "smoothing_m2": 100.0}})";
  }
  // (smoothing is the per-AP thin-plate bake's setting; the per-BSSID kriging default has none)
  auto from_scene = run_cli("bake --method grid --scene " + (dir / "scene.json").string());
  ASSERT_EQ(from_scene.rc, 0) << from_scene.out;
  auto scene_layers = wifixr::assets::read_layers(dir / "wifi.layers");
  ASSERT_TRUE(scene_layers.ok()) << scene_layers.error().message();
  EXPECT_DOUBLE_EQ(scene_layers->grid.cell_m, 5.0);
  EXPECT_DOUBLE_EQ(scene_layers->layers[0].smoothing_m2, 100.0);
  EXPECT_DOUBLE_EQ(scene_layers->origin.lat_deg, 38.9869);
  EXPECT_NEAR(scene_layers->south_deg, 38.9842, 5.0 / 111000.0);
  EXPECT_NEAR(scene_layers->north_deg, 38.9896, 5.0 / 111000.0);
  auto bad_scene = run_cli("bake --scene " + data("wrong_header.csv") + " --out x.wfl");
  EXPECT_EQ(bad_scene.rc, 1);
  EXPECT_NE(bad_scene.out.find("not valid JSON"), std::string::npos) << bad_scene.out;

  auto help = run_cli("bake --help");
  EXPECT_EQ(help.rc, 0);
  EXPECT_NE(help.out.find("--smoothing"), std::string::npos);
}

// Helpers for the real-file findings below.
namespace {

// The number after `label` on the first line that holds it; -1 when absent.
long number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return -1;
  return std::strtol(text.c_str() + at + label.size(), nullptr, 10);
}

// Lines of `text` that contain `needle`.
std::vector<std::string> lines_with(const std::string& text, const std::string& needle) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (line.find(needle) != std::string::npos) out.push_back(line);
    start = end + 1;
  }
  return out;
}

}  // namespace

// A WiGLE server export (one row per network, its best fix, Channel −1) is read but named as such.
TEST(SurveyCli, SurveyInfoSaysWhenAFileIsAWigleServerExport) {
  auto r = run_cli("survey-info " + data("wigle_server_export.csv"));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("wigle_server_export.csv looks like a WiGLE server export"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("not a walk"), std::string::npos) << r.out;
  // A walk (BSSIDs seen again and again, channels known) is not flagged.
  auto walk = run_cli("survey-info " + data("same_data_v14.csv") + " " + data("walk_unknown_channel.csv"));
  EXPECT_EQ(walk.rc, 0) << walk.out;
  EXPECT_EQ(walk.out.find("server export"), std::string::npos) << walk.out;
}

TEST(SurveyCli, BakeWarnsAboutAWigleServerExportButUsesIt) {
  fs::create_directories(out(""));
  const fs::path layers = out("server_export.wfl");
  fs::remove(layers);
  auto r = run_cli("bake " + data("walk_unknown_channel.csv") + " " + data("wigle_server_export.csv") +
                   " --cell 4m --out " + layers.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(
      r.out.find("wifixr: warning: " + data("wigle_server_export.csv") + " looks like a WiGLE server export"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("not their coverage"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("warning: " + data("walk_unknown_channel.csv")), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(layers));
}

// survey-info's summary and its network listing count networks the same way (each hidden BSSID
// is its own network under ssid+channel), so one file gives one number.
TEST(SurveyCli, SurveyInfoPrintsOneNetworkCount) {
  for (const char* file : {"wigle_server_export.csv", "wigle16_quirks.csv", "same_data_v16.csv"}) {
    auto r = run_cli("survey-info " + data(file));
    ASSERT_EQ(r.rc, 0) << r.out;
    const long summary = number_after(r.out, "networks (ssid+channel): ");
    const long listing = number_after(r.out, "networks by ssid+channel: ");
    EXPECT_GT(summary, 0) << file << "\n" << r.out;
    EXPECT_EQ(summary, listing) << file << "\n" << r.out;
  }
  // The server export: 5 named SSIDs (all on an unknown channel) and 3 hidden BSSIDs.
  auto r = run_cli("survey-info " + data("wigle_server_export.csv"));
  EXPECT_EQ(number_after(r.out, "networks (ssid+channel): "), 8) << r.out;
}

// Channel −1/0 (unknown) is never printed as channel 0.
TEST(SurveyCli, UnknownChannelIsPrintedAsUnknown) {
  auto info = run_cli("survey-info " + data("walk_unknown_channel.csv"));
  ASSERT_EQ(info.rc, 0) << info.out;
  const auto listed = lines_with(info.out, "NoChannelNet");
  ASSERT_EQ(listed.size(), 1u) << info.out;
  EXPECT_NE(listed[0].find("ch ?"), std::string::npos) << listed[0];
  EXPECT_EQ(listed[0].find("ch 0"), std::string::npos) << listed[0];
  const auto six = lines_with(info.out, "ChannelSix");
  ASSERT_EQ(six.size(), 1u) << info.out;
  EXPECT_NE(six[0].find("ch 6"), std::string::npos) << six[0];

  fs::create_directories(out(""));
  const fs::path layers = out("unknown_channel.wfl");
  auto bake = run_cli("bake " + data("walk_unknown_channel.csv") + " --cell 4m --out " + layers.string());
  ASSERT_EQ(bake.rc, 0) << bake.out;
  const auto baked = lines_with(bake.out, "NoChannelNet");
  ASSERT_EQ(baked.size(), 1u) << bake.out;
  EXPECT_NE(baked[0].find("ch ?"), std::string::npos) << baked[0];
  EXPECT_EQ(baked[0].find("ch 0"), std::string::npos) << baked[0];
}

TEST(SurveyCli, EvalBakeComparesTheBakeWithBaselinesAndWritesJson) {
  const fs::path dir = out("eval");
  fs::remove_all(dir);
  auto sim = run_cli(
      "simulate-survey --realistic --campus blocks --size 240 --blocks 2 --sessions 4 --session-s 240 "
      "--out " +
      dir.string());
  ASSERT_EQ(sim.rc, 0) << sim.out;
  const fs::path json = dir / "eval.json";
  auto r =
      run_cli("eval-bake " + (dir / "session1_receiverA.csv").string() + " " +
              (dir / "session2_receiverB.csv").string() + " " + (dir / "session3_receiverA.csv").string() +
              " " + (dir / "session4_receiverB.csv").string() + " --cell 8m --json " + json.string());
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("folds by file: 4 folds"), std::string::npos) << r.out;
  std::ifstream in(json);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* p :
       {"\"bake\"", "\"idw\"", "\"nearest\"", "\"mean\"", "\"kriging\"", "\"0-10m\"", "\"rmse_db\""})
    EXPECT_NE(text.find(p), std::string::npos) << p;
  auto in_sample =
      run_cli("eval-bake " + (dir / "session1_receiverA.csv").string() + " --folds in-sample --cell 8m");
  EXPECT_EQ(in_sample.rc, 0) << in_sample.out;
  EXPECT_NE(in_sample.out.find("folds by in-sample: 1 folds"), std::string::npos) << in_sample.out;
  // Time folds, and the usage errors.
  auto t = run_cli("eval-bake " + (dir / "session1_receiverA.csv").string() + " --folds time:3 --cell 8m");
  EXPECT_EQ(t.rc, 0) << t.out;
  EXPECT_NE(t.out.find("time block 3/3"), std::string::npos) << t.out;
  // The simulator's truth as an oracle and as a second reference for every predictor.
  const fs::path truth_json = dir / "eval_truth.json";
  auto truth =
      run_cli("eval-bake " + (dir / "session1_receiverA.csv").string() + " " +
              (dir / "session2_receiverB.csv").string() + " --cell 8m --predictors bake,idw,truth --truth " +
              (dir / "truth.wfl").string() + " --json " + truth_json.string());
  ASSERT_EQ(truth.rc, 0) << truth.out;
  EXPECT_NE(truth.out.find("against the truth"), std::string::npos) << truth.out;
  std::ifstream tin(truth_json);
  const std::string ttext((std::istreambuf_iterator<char>(tin)), std::istreambuf_iterator<char>());
  EXPECT_NE(ttext.find("\"vs_truth\""), std::string::npos) << ttext;
  const std::string two =
      (dir / "session1_receiverA.csv").string() + " " + (dir / "session2_receiverB.csv").string();
  const struct {
    std::string args;
    int rc;
    const char* needle;
  } bad[] = {
      {"eval-bake " + (dir / "session1_receiverA.csv").string(), 1, "at least two survey files"},
      {"eval-bake " + (dir / "session1_receiverA.csv").string() + " --folds time:1", 2, "--folds"},
      {"eval-bake " + (dir / "session1_receiverA.csv").string() + " --folds rows", 2,
       "expected file, time:N or in-sample"},
      {"eval-bake " + (dir / "session1_receiverA.csv").string() + " --folds time:2 --predictors bake,guess",
       1, "unknown predictor 'guess'"},
      {"eval-bake", 2, "give the survey files"},
      {"eval-bake " + two + " --predictors bake,truth", 1, "needs a ground-truth layers file"},
      {"eval-bake " + two + " --truth " + (dir / "missing.wfl").string(), 1, "missing.wfl"},
      {"eval-bake " + two + " --hold 0,50", 2, "--hold"},
      {"eval-bake " + two + " --hold soon", 2, "expected auto, off or SECONDS,METRES"},
  };
  for (const auto& c : bad) {
    auto b = run_cli(c.args);
    EXPECT_EQ(b.rc, c.rc) << c.args << "\n" << b.out;
    EXPECT_NE(b.out.find(c.needle), std::string::npos) << c.args << "\n" << b.out;
  }
}
