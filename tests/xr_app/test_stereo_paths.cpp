// @brief The walkthrough's two stereo paths on the simulator: multiview (one 2-layer array
// swapchain, both eyes per pass) and per view (a swapchain and a pass per eye) give the same
// pixels, frame by frame, with validation on.
//
// The head is 800 m above the campus looking down at it, so the whole campus lies inside both
// views: lavapipe (CI's driver) mis-renders clipped primitives in multiview passes
// (render::multiview_reliable, docs/STEREO.md), and this test checks our paths, not its clipper.
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kEye = 160;
constexpr int kFrames = 6;

struct WalkRun {
  int exit_code = -1;
  std::string log;
};

WalkRun run_walk(const fs::path& dir, const std::string& stereo) {
  const fs::path out = dir / stereo;
  fs::create_directories(out);
  const std::string env = "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) +
                          " WIFIXR_SIM_EYE_WIDTH_PX=" + std::to_string(kEye) +
                          " WIFIXR_SIM_EYE_HEIGHT_PX=" + std::to_string(kEye) +
                          " WIFIXR_SIM_PACING=fast XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation"
                          " XR_CORE_VALIDATION_EXPORT_TYPE=text XR_CORE_VALIDATION_FILE_NAME=" +
                          (out / "core_validation.txt").string();
  const std::string cmd = env + " " + WIFIXR_EXE + " --scene " + (dir / "campus" / "scene.json").string() +
                          " --simulator --headless --validation --stereo " + stereo + " --frames " +
                          std::to_string(kFrames) + " --path " + (dir / "above.txt").string() +
                          " --capture " + (out / "captures").string() + " > " + (out / "run.log").string() +
                          " 2>&1";
  WalkRun r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream log;
  log << std::ifstream(out / "run.log").rdbuf() << std::ifstream(out / "core_validation.txt").rdbuf();
  r.log = log.str();
  return r;
}

std::vector<unsigned char> load_rgb(const fs::path& p, int& w, int& h) {
  int channels = 0;
  unsigned char* data = stbi_load(p.c_str(), &w, &h, &channels, 3);
  if (!data) return {};
  std::vector<unsigned char> px(data, data + std::size_t(w) * h * 3);
  stbi_image_free(data);
  return px;
}

class StereoPaths : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(WIFIXR_TEST_OUTPUT_DIR) / ("stereo-paths-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string gen = std::string(WIFIXR_EXE) +
                            " generate-campus --seed 5 --trees 300 --map-px 512 --out " +
                            (dir_ / "campus").string() + " > " + (dir_ / "generate.log").string() + " 2>&1";
    ASSERT_EQ(std::system(gen.c_str()), 0);
    // 800 m above the stage origin looking straight down: the 1 km campus fits in both eyes.
    std::ofstream path(dir_ / "above.txt");
    for (int f = 0; f < kFrames; ++f)
      path << f / 90.0 << " head.pos=0,800,0 head.rot=-0.707107,0,0,0.707107\n";
    path.close();
    multiview_ = run_walk(dir_, "multiview");
    per_view_ = run_walk(dir_, "per-view");
  }
  static void TearDownTestSuite() {
    if (::testing::UnitTest::GetInstance()->current_test_suite()->Passed()) fs::remove_all(dir_);
  }
  static json frame_json(const std::string& stereo, int f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.json", f);
    std::ifstream in(dir_ / stereo / "captures" / name);
    return in ? json::parse(in) : json();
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
    EXPECT_EQ(r->log.find("Validation Error"), std::string::npos) << r->log;
    EXPECT_EQ(r->log.find("[VALID_"), std::string::npos) << r->log;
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
      int wa = 0, ha = 0, wb = 0, hb = 0;
      const auto pa = load_rgb(
          dir_ / "multiview" / "captures" / a["layers"][0]["views"][eye]["png"].get<std::string>(), wa, ha);
      const auto pb = load_rgb(
          dir_ / "per-view" / "captures" / b["layers"][0]["views"][eye]["png"].get<std::string>(), wb, hb);
      ASSERT_EQ(wa, kEye);
      ASSERT_EQ(wb, kEye);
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
