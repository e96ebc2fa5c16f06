// @brief Locomotion through OpenXR: scripted controllers on the simulator move the user as expected.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "assets/scene/gltf_mesh.hpp"
#include "assets/scene/height_field.hpp"
#include "xr_script_support.hpp"

namespace fs = std::filesystem;

namespace {

struct TraceFrame {
  glm::vec3 head{0.0f};
  float yaw_deg = 0.0f, scale = 1.0f;
  bool tabletop = false;
};

class XrLocomotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = wifixr::test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-locomotion");
    campus_ = dir_ / "campus";
    ASSERT_TRUE(wifixr::test::generate_campus(WIFIXR_EXE, campus_, "--seed 2 --trees 200 --map-px 512"));
    // One sample per frame (the simulator's per-frame timing): still, walk 45 frames, still,
    // tabletop on and off, then aim the right controller level (north) and press/release A.
    std::ofstream path(dir_ / "controls.txt");
    for (int f = 0; f < 100; ++f) {
      path << f / 90.0 << " head.pos=0,1.65,0";
      path << " left.stick=" << (f >= 10 && f < 55 ? "0,1" : "0,0");
      path << " left.x=" << (f == 60 || f == 66 ? 1 : 0);
      // The grip pitched 30° up: the simulator's aim pose (30° below the grip) then points level, north.
      path << " right.pos=0.2,1.3,-0.3 right.rot=0.258819,0,0,0.965926";
      path << " right.a=" << (f >= 75 && f < 80 ? 1 : 0) << "\n";
    }
    path.close();
    const std::string cmd =
        "WIFIXR_SIMULATOR_MANIFEST=" + std::string(WIFIXR_SIMULATOR_MANIFEST) +
        " WIFIXR_SIM_EYE_WIDTH_PX=64 WIFIXR_SIM_EYE_HEIGHT_PX=64 WIFIXR_SIM_PACING=fast " +
        "WIFIXR_SIM_INTERACTION_PROFILE=/interaction_profiles/oculus/touch_controller XDG_CONFIG_HOME=" +
        (dir_ / "config").string() + " " + WIFIXR_EXE + " --scene " + (campus_ / "scene.json").string() +
        " --simulator --headless --frames 100 --path " + (dir_ / "controls.txt").string() + " --trace " +
        (dir_ / "trace.jsonl").string() + " > " + (dir_ / "run.log").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream trace(dir_ / "trace.jsonl");
    for (std::string line; std::getline(trace, line);) {
      auto j = nlohmann::json::parse(line);
      TraceFrame t;
      for (int i = 0; i < 3; ++i) t.head[i] = j["head_enu_m"][i].get<float>();
      t.yaw_deg = j["yaw_deg"].get<float>();
      t.scale = j["scale"].get<float>();
      t.tabletop = j["tabletop"].get<bool>();
      frames_[j["frame"].get<int>()] = t;
    }
  }
  static void TearDownTestSuite() { wifixr::test::remove_output_if_passed(dir_); }
  static std::string log() {
    std::stringstream s;
    s << std::ifstream(dir_ / "run.log").rdbuf();
    return s.str();
  }
  static fs::path dir_, campus_;
  static int exit_code_;
  static std::map<int, TraceFrame> frames_;
};
fs::path XrLocomotion::dir_, XrLocomotion::campus_;
int XrLocomotion::exit_code_ = -1;
std::map<int, TraceFrame> XrLocomotion::frames_;

}  // namespace

TEST_F(XrLocomotion, ThumbstickWalksTheExpectedDistance) {
  ASSERT_EQ(exit_code_, 0) << log();
  ASSERT_TRUE(frames_.count(5) && frames_.count(58)) << log();
  // 45 frames of full forward stick at 3 m/s and 90 Hz: 1.5 m north (the head faces north).
  const glm::vec3 moved = frames_[58].head - frames_[5].head;
  EXPECT_NEAR(moved.y, 1.5f, 0.04f);
  EXPECT_NEAR(moved.x, 0.0f, 1e-3f);
  EXPECT_NEAR(moved.z, 0.0f, 1e-3f);
}

TEST_F(XrLocomotion, TabletopScalesTheWorldAndComesBack) {
  ASSERT_EQ(exit_code_, 0) << log();
  int table_frames = 0;
  for (auto& [f, t] : frames_)
    if (t.tabletop) {
      ++table_frames;
      EXPECT_FLOAT_EQ(t.scale, 500.0f) << "frame " << f;
    }
  EXPECT_GE(table_frames, 4);
  EXPECT_LE(table_frames, 8);
  EXPECT_FLOAT_EQ(frames_[70].scale, 1.0f);
  EXPECT_LT(glm::length(frames_[70].head - frames_[58].head), 1e-3f) << "back where the user stood";
}

TEST_F(XrLocomotion, TeleportLandsOnTheGroundOutsideBuildings) {
  ASSERT_EQ(exit_code_, 0) << log();
  // Released at frame 80: the comfort fade (on by default) holds the jump back 150 ms (~14
  // frames at 90 Hz) while the view fades out; it lands by frame 94.
  const glm::vec3 before = frames_[74].head, held = frames_[88].head, after = frames_[99].head;
  EXPECT_LT(glm::length(held - before), 1e-3f) << "the jump waits for the fade to black";
  const float jump = glm::length(glm::vec2(after - before));
  EXPECT_GT(jump, 4.0f)
      << "the user teleported forward (a level 12 m/s arc from 1.3 m lands about 6 m ahead)";
  EXPECT_NEAR(after.z, 1.65f, 1e-3f) << "feet on the ground: head at eye height";
  EXPECT_GT(after.y, before.y) << "the arc points north";
  auto mesh = wifixr::assets::load_gltf_mesh(campus_ / "buildings.glb");
  ASSERT_TRUE(mesh.ok());
  const wifixr::assets::HeightField buildings(*mesh);
  EXPECT_EQ(buildings.height_at(after.x, after.y), 0.0f) << "landed inside a building";
}
