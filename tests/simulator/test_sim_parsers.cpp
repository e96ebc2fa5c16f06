// @brief Unit tests of the simulator's path-file, configuration and interaction profile table parsers
// (compiled from its sources).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "config.hpp"
#include "interaction_profiles.hpp"
#include "path_script.hpp"

namespace wifixr::sim {
namespace {

std::string write(const std::string& name, const std::string& text) {
  std::string dir = std::string(WIFIXR_TEST_OUTPUT_DIR) + "/sim_parsers";
  std::filesystem::create_directories(dir);
  std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

TEST(SimPathScript, ParsesSamplesAndHoldsUnsetFields) {
  std::string p = write("ok.txt",
                        "# comment\n"
                        "0 head.pos=0,1.6,0 left.trigger=0.5\n"
                        "\n"
                        "0.5 head.pos=1,1.6,0 right.stick=0.5,-1 right.a=1  # trailing comment\n");
  std::vector<PathSample> s;
  std::string err;
  ASSERT_TRUE(load_path_script(p, TrackedState{}, s, err)) << err;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_FLOAT_EQ(s[1].state.hands[0].trigger, 0.5f);  // held from the first sample
  EXPECT_TRUE(s[1].state.hands[1].a);
  TrackedState mid = sample_by_time(s, 0.25);
  EXPECT_NEAR(mid.head_pose_stage.position.x, 0.5, 1e-6);
  EXPECT_FALSE(mid.hands[1].a);  // buttons step at the later sample
  EXPECT_NEAR(mid.hands[1].stick.x, 0.25, 1e-6);
}

TEST(SimPathScript, ErrorsNameFileLineAndReason) {
  struct Case {
    const char* text;
    const char* needle;
  } cases[] = {
      {"0 head.pos=0,1\n", ":1: 'head.pos' needs x,y,z"},
      {"0\n1 left.trigger=2\n", ":2: 'left.trigger' needs a number in [0, 1]"},
      {"1\n0.5\n", ":2: time 0.5 is earlier"},
      {"x head.pos=0,0,0\n", ":1: the line must start with a time"},
      {"0 head.rot=0,0,0,3\n", "not a unit quaternion"},
      {"0 tail.pos=0,0,0\n", "unknown part 'tail'"},
      {"0 left.jump=1\n", "unknown controller field 'jump'"},
      {"0 left.a=yes\n", "needs 0 or 1"},
      {"# nothing\n", "has no samples"},
  };
  int i = 0;
  for (const auto& c : cases) {
    std::string p = write("bad" + std::to_string(i++) + ".txt", c.text);
    std::vector<PathSample> s;
    std::string err;
    EXPECT_FALSE(load_path_script(p, TrackedState{}, s, err)) << c.text;
    EXPECT_NE(err.find(p), std::string::npos) << err;
    EXPECT_NE(err.find(c.needle), std::string::npos) << err;
  }
  std::vector<PathSample> s;
  std::string err;
  EXPECT_FALSE(load_path_script("/nonexistent/path.txt", TrackedState{}, s, err));
}

TEST(SimConfig, DefaultsEnvironmentAndFile) {
  ::unsetenv("WIFIXR_SIM_CONFIG");
  ::unsetenv("WIFIXR_SIM_IPD_M");
  SimConfig c;
  std::string err;
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 2064u);
  EXPECT_DOUBLE_EQ(c.refresh_hz, 90.0);
  std::string f =
      write("cfg.json", R"({"ipd_m": 0.07, "mode": "window", "left_fov_deg": [-40, 40, 40, -40]})");
  ::setenv("WIFIXR_SIM_CONFIG", f.c_str(), 1);
  ::setenv("WIFIXR_SIM_REFRESH_HZ", "120", 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_DOUBLE_EQ(c.ipd_m, 0.07);
  EXPECT_EQ(c.mode, DriveMode::kWindow);
  EXPECT_DOUBLE_EQ(c.left_fov_deg.left_deg, -40.0);
  EXPECT_DOUBLE_EQ(c.refresh_hz, 120.0);  // the variable wins over the file
  ::unsetenv("WIFIXR_SIM_REFRESH_HZ");
  ::unsetenv("WIFIXR_SIM_CONFIG");
}

TEST(SimConfig, WindowModeRecommendsTheWindowsPerEyeSizeUnlessAnEyeSizeIsSet) {
  for (const char* v :
       {"WIFIXR_SIM_CONFIG", "WIFIXR_SIM_EYE_WIDTH_PX", "WIFIXR_SIM_EYE_HEIGHT_PX", "WIFIXR_SIM_WINDOW_EYES"})
    ::unsetenv(v);
  ::setenv("WIFIXR_SIM_MODE", "window", 1);
  ::setenv("WIFIXR_SIM_WINDOW_WIDTH_PX", "1000", 1);
  ::setenv("WIFIXR_SIM_WINDOW_HEIGHT_PX", "560", 1);
  SimConfig c;
  std::string err;
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 500u);  // both eyes side by side: half the width each
  EXPECT_EQ(c.eye_height_px, 560u);
  ::setenv("WIFIXR_SIM_WINDOW_EYES", "left", 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 1000u);  // one eye fills the window
  ::unsetenv("WIFIXR_SIM_WINDOW_EYES");
  // Within the maximum image size.
  ::setenv("WIFIXR_SIM_MAX_EYE_HEIGHT_PX", "400", 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_height_px, 400u);
  ::unsetenv("WIFIXR_SIM_MAX_EYE_HEIGHT_PX");
  // An explicit eye size wins, from the environment or the file; headless keeps the default.
  ::setenv("WIFIXR_SIM_EYE_WIDTH_PX", "320", 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 320u);
  EXPECT_EQ(c.eye_height_px, 2208u);
  ::unsetenv("WIFIXR_SIM_EYE_WIDTH_PX");
  std::string f = write("eyes.json", R"({"eye_height_px": 300})");
  ::setenv("WIFIXR_SIM_CONFIG", f.c_str(), 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 2064u);
  EXPECT_EQ(c.eye_height_px, 300u);
  ::unsetenv("WIFIXR_SIM_CONFIG");
  ::setenv("WIFIXR_SIM_MODE", "headless", 1);
  ASSERT_TRUE(load_config(c, err)) << err;
  EXPECT_EQ(c.eye_width_px, 2064u);
  EXPECT_EQ(c.eye_height_px, 2208u);
  for (const char* v : {"WIFIXR_SIM_MODE", "WIFIXR_SIM_WINDOW_WIDTH_PX", "WIFIXR_SIM_WINDOW_HEIGHT_PX"})
    ::unsetenv(v);
}

TEST(SimConfig, BadValuesAreReportedWithTheirSource) {
  ::unsetenv("WIFIXR_SIM_CONFIG");
  SimConfig c;
  std::string err;
  ::setenv("WIFIXR_SIM_PACING", "turbo", 1);
  EXPECT_FALSE(load_config(c, err));
  EXPECT_NE(err.find("WIFIXR_SIM_PACING: expected one of clock|fast"), std::string::npos) << err;
  ::unsetenv("WIFIXR_SIM_PACING");
  ::setenv("WIFIXR_SIM_RIGHT_FOV_DEG", "10,-10,40,-40", 1);
  EXPECT_FALSE(load_config(c, err));
  EXPECT_NE(err.find("left<right"), std::string::npos) << err;
  ::unsetenv("WIFIXR_SIM_RIGHT_FOV_DEG");
  std::string f = write("typo.json", R"({"ipd": 0.07})");
  ::setenv("WIFIXR_SIM_CONFIG", f.c_str(), 1);
  EXPECT_FALSE(load_config(c, err));
  EXPECT_NE(err.find("unknown key 'ipd'"), std::string::npos) << err;
  f = write("broken.json", "{\n \"ipd_m\": 0.07,\n }");
  ::setenv("WIFIXR_SIM_CONFIG", f.c_str(), 1);
  EXPECT_FALSE(load_config(c, err));
  EXPECT_NE(err.find("line 3"), std::string::npos) << err;
  ::unsetenv("WIFIXR_SIM_CONFIG");
}

TEST(SimProfiles, TheEmbeddedTableHasTheNineCoreProfiles) {
  const ProfileTable& t = profile_table();
  ASSERT_EQ(t.profiles.size(), 9u);
  const InteractionProfile* xbox = find_profile("/interaction_profiles/microsoft/xbox_controller");
  ASSERT_NE(xbox, nullptr);
  EXPECT_EQ(xbox->user_paths, std::vector<std::string>{"/user/gamepad"});
  EXPECT_TRUE(xbox->accepts("/user/gamepad", "output/haptic_left_trigger"));
  EXPECT_FALSE(xbox->accepts("/user/hand/left", "input/a/click"));
  const InteractionProfile* touch = find_profile("/interaction_profiles/oculus/touch_controller");
  ASSERT_NE(touch, nullptr);
  EXPECT_TRUE(touch->accepts("/user/hand/left", "input/x/click"));
  EXPECT_FALSE(touch->accepts("/user/hand/right", "input/x/click"));
  EXPECT_TRUE(touch->accepts("/user/hand/right", "input/trigger"));  // parent: runtime picks
  EXPECT_FALSE(touch->accepts("/user/hand/right", "input/trig"));
  const ProfileComponent* c =
      touch->resolve("/user/hand/right", "input/trigger", XR_ACTION_TYPE_BOOLEAN_INPUT);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->path, "input/trigger/value");  // no click on Touch: the value, thresholded
  c = touch->resolve("/user/hand/right", "input/grip", XR_ACTION_TYPE_POSE_INPUT);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->path, "input/grip/pose");
  EXPECT_EQ(touch->resolve("/user/hand/right", "input/a/click", XR_ACTION_TYPE_POSE_INPUT), nullptr);
  const InteractionProfile* daydream = find_profile("/interaction_profiles/google/daydream_controller");
  ASSERT_NE(daydream, nullptr);
  EXPECT_FALSE(daydream->accepts("/user/hand/left", "output/haptic"));  // no haptics on Daydream
  std::string user, comp;
  ASSERT_TRUE(split_user_path("/user/head/input/volume_up/click", user, comp));
  EXPECT_EQ(user, "/user/head");
  EXPECT_EQ(comp, "input/volume_up/click");
  EXPECT_FALSE(split_user_path("/user/handy/input/a/click", user, comp));
  EXPECT_TRUE(is_top_level_user_path("/user/treadmill"));
}

TEST(SimProfiles, TableErrorsNameTheProblem) {
  auto error_of = [](const std::string& json) {
    try {
      parse_profile_table(json);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = R"({"top_level_user_paths": ["/user/hand/left"], "profiles": [)";
  EXPECT_NE(
      error_of(head + R"({"path": "/interaction_profiles/x/y", "name": "X", "user_paths": ["/user/hand/left"],
      "components": {"/input/a/click": "bool"}}]})")
          .find("unknown component type 'bool'"),
      std::string::npos);
  EXPECT_NE(
      error_of(head + R"({"path": "/interaction_profiles/x/y", "name": "X", "user_paths": ["/user/feet"],
      "components": {}}]})")
          .find("'/user/feet' is not a top-level user path"),
      std::string::npos);
  EXPECT_NE(
      error_of(head + R"({"path": "/interaction_profiles/x/y", "name": "X", "user_paths": ["/user/hand/left"],
      "components": {"/a/click": "boolean"}}]})")
          .find("not under /input or /output"),
      std::string::npos);
}

}  // namespace
}  // namespace wifixr::sim
