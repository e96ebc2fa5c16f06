// @brief The walkthrough's two stereo paths on the simulator: multiview (one 2-layer array
// swapchain, both eyes per pass) and per view (a swapchain and a pass per eye) give the same
// pixels, frame by frame, with validation on.
//
// The head is 800 m above the campus looking down at it, so the whole campus lies inside both
// views: lavapipe (CI's driver) mis-renders clipped primitives in multiview passes
// (render::multiview_reliable, docs/STEREO.md), and this test checks our paths, not its clipper.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "xr_script_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kEye = 160;
constexpr int kFrames = 6;

using WalkRun = wifixr::test::ScriptedResult;

WalkRun run_walk(const fs::path& dir, const std::string& stereo) {
  wifixr::test::ScriptedRun r;
  r.dir = dir / stereo;
  fs::create_directories(r.dir);
  r.scene = dir / "campus" / "scene.json";
  r.path_file = dir / "above.txt";
  r.eye_px = kEye;
  r.frames = kFrames;
  for (int f = 0; f < kFrames; ++f) r.capture_frames.push_back(f);
  r.extra_args = "--stereo " + stereo;
  return wifixr::test::run_scripted_walkthrough(r);
}

class StereoPaths : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = wifixr::test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "stereo-paths");
    ASSERT_TRUE(
        wifixr::test::generate_campus(WIFIXR_EXE, dir_ / "campus", "--seed 5 --trees 300 --map-px 512"));
    // 800 m above the stage origin looking straight down: the 1 km campus fits in both eyes.
    std::ofstream path(dir_ / "above.txt");
    for (int f = 0; f < kFrames; ++f)
      path << f / 90.0 << " head.pos=0,800,0 head.rot=-0.707107,0,0,0.707107\n";
    path.close();
    multiview_ = run_walk(dir_, "multiview");
    per_view_ = run_walk(dir_, "per-view");
  }
  static void TearDownTestSuite() { wifixr::test::remove_output_if_passed(dir_); }
  static json frame_json(const std::string& stereo, int f) {
    return wifixr::test::capture_record(dir_ / stereo / "captures", f);
  }

  static fs::path dir_;
  static WalkRun multiview_, per_view_;
};
fs::path StereoPaths::dir_;
WalkRun StereoPaths::multiview_, StereoPaths::per_view_;

}  // namespace

TEST_F(StereoPaths, BothRunsEndCleanlyWithNoValidationReports) {
  for (const WalkRun* r : {&multiview_, &per_view_}) {
    ASSERT_EQ(r->exit_code, 0) << r->log;
    EXPECT_EQ(wifixr::test::validation_reports(dir_ / (r == &multiview_ ? "multiview" : "per-view"), r->log),
              "");
  }
  EXPECT_NE(multiview_.log.find("(multiview stereo)"), std::string::npos) << multiview_.log;
  EXPECT_NE(per_view_.log.find("(per-view stereo)"), std::string::npos) << per_view_.log;
}

TEST_F(StereoPaths, MultiviewSubmitsOneArraySwapchainWithALayerPerEye) {
  ASSERT_EQ(multiview_.exit_code, 0) << multiview_.log;
  const json j = frame_json("multiview", kFrames - 1);
  ASSERT_FALSE(j.is_null());
  const auto& views = j["layers"][0]["views"];
  ASSERT_EQ(views.size(), 2u);
  for (int eye = 0; eye < 2; ++eye) {
    EXPECT_EQ(views[eye]["swapchain"]["array_size"].get<int>(), 2) << views.dump();
    EXPECT_EQ(views[eye]["image_array_index"].get<int>(), eye) << views.dump();
  }
  const json p = frame_json("per-view", kFrames - 1)["layers"][0]["views"];
  ASSERT_EQ(p.size(), 2u);
  for (int eye = 0; eye < 2; ++eye) {
    EXPECT_EQ(p[eye]["swapchain"]["array_size"].get<int>(), 1) << p.dump();
    EXPECT_EQ(p[eye]["image_array_index"].get<int>(), 0) << p.dump();
  }
}

TEST_F(StereoPaths, MultiviewAndPerViewGiveTheSamePixels) {
  ASSERT_EQ(multiview_.exit_code, 0) << multiview_.log;
  ASSERT_EQ(per_view_.exit_code, 0) << per_view_.log;
  int compared = 0;
  for (int f = 0; f < kFrames; ++f) {
    const json a = frame_json("multiview", f), b = frame_json("per-view", f);
    if (a.is_null() || b.is_null() || a["layers"].empty() || b["layers"].empty()) continue;
    for (int eye = 0; eye < 2; ++eye) {
      const auto ia =
          wifixr::test::load_rgb(wifixr::test::capture_png(dir_ / "multiview" / "captures", a, eye));
      const auto ib =
          wifixr::test::load_rgb(wifixr::test::capture_png(dir_ / "per-view" / "captures", b, eye));
      ASSERT_EQ(ia.w, kEye);
      ASSERT_EQ(ib.w, kEye);
      const auto &pa = ia.px, &pb = ib.px;
      std::size_t differing = 0, lit = 0;
      for (std::size_t i = 0; i < pa.size(); i += 3) {
        differing += pa[i] != pb[i] || pa[i + 1] != pb[i + 1] || pa[i + 2] != pb[i + 2];
        lit += pa[i] + pa[i + 1] + pa[i + 2] > 60;
      }
      EXPECT_GT(lit, std::size_t(kEye) * kEye / 2) << "frame " << f << " eye " << eye << " is (nearly) blank";
      EXPECT_EQ(differing, 0u) << "frame " << f << " eye " << eye;
      ++compared;
    }
  }
  EXPECT_GE(compared, 2 * (kFrames - 2));
}
