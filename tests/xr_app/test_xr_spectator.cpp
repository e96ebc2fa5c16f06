// @brief The spectator window (#19 item 7) end to end: the walkthrough on the headless simulator
// with `--spectator mirror` under a private Xvfb. While it runs, this test finds the window by its
// title, reads its pixels from the X server and compares them with the simulator's capture of the
// left eye (the head holds still, so every frame is the same picture); then it closes the window
// the way a window manager does and checks that the session went on to its last frame. F12
// pressed in the window writes the left eye's screenshot.
// Plus the pure rules: when a window opens, its size, the letterbox.
// clang-format off
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "xr/spectator_window.hpp"
#include "xr_script_support.hpp"
#include "xvfb.hpp"
#include "x11_windows.hpp"
#include <X11/keysym.h>
// clang-format on

using namespace wifixr;
namespace fs = std::filesystem;

namespace {

constexpr int kEye = 128, kFrames = 80, kCaptured = 70;

TEST(SpectatorRules, AutoOpensBesideAHeadsetRuntimeWithADisplayOnly) {
  using app::SpectatorMode;
  EXPECT_TRUE(app::spectator_wanted(SpectatorMode::kAuto, ":0", "Monado(XRT) by Collabora"));
  EXPECT_FALSE(app::spectator_wanted(SpectatorMode::kAuto, nullptr, "Monado(XRT) by Collabora"));
  EXPECT_FALSE(app::spectator_wanted(SpectatorMode::kAuto, "", "SteamVR/OpenXR"));
  EXPECT_FALSE(app::spectator_wanted(SpectatorMode::kAuto, ":0", "wifixr simulator"));
  EXPECT_TRUE(app::spectator_wanted(SpectatorMode::kMirror, ":0", "wifixr simulator"));
  EXPECT_TRUE(app::spectator_wanted(SpectatorMode::kMirror, nullptr, "wifixr simulator"));  // then a warning
  EXPECT_FALSE(app::spectator_wanted(SpectatorMode::kOff, ":0", "SteamVR/OpenXR"));
}

TEST(SpectatorRules, TheMirrorKeepsTheEyesAspectCentred) {
  const app::PixelRect same = app::letterbox(128, 128, 128, 128);
  EXPECT_EQ(same.x, 0);
  EXPECT_EQ(same.y, 0);
  EXPECT_EQ(same.width, 128u);
  EXPECT_EQ(same.height, 128u);
  const app::PixelRect wide = app::letterbox(2064, 2208, 1280, 720);  // a tall eye in a wide window
  EXPECT_EQ(wide.height, 720u);
  EXPECT_EQ(wide.width, 673u);  // 720 · 2064 / 2208
  EXPECT_EQ(wide.x, (1280 - 673) / 2);
  EXPECT_EQ(wide.y, 0);
  const app::PixelRect tall = app::letterbox(1600, 900, 800, 800);
  EXPECT_EQ(tall.width, 800u);
  EXPECT_EQ(tall.height, 450u);
  EXPECT_EQ(tall.y, 175);
  const app::PixelRect window = app::spectator_window_size(2064, 2208);
  EXPECT_EQ(window.height, 960u);
  EXPECT_EQ(window.width, 897u);  // 960 · 2064 / 2208, never larger than 1280×960
  const app::PixelRect small = app::spectator_window_size(640, 720);
  EXPECT_EQ(small.width, 640u);
  EXPECT_EQ(small.height, 720u);
}

class XrSpectator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-spectator");
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, dir_ / "campus", "--seed 2 --trees 100 --map-px 256"));
    std::ofstream(dir_ / "still.txt") << "0 head.pos=0,1.65,0\n";
    std::atomic<bool> done = false;
    std::thread run([&] {
      const auto r = test::run_scripted_walkthrough({.dir = dir_,
                                                     .scene = dir_ / "campus" / "scene.json",
                                                     .path_file = dir_ / "still.txt",
                                                     .eye_px = kEye,
                                                     .frames = kFrames,
                                                     .capture_frames = {kCaptured},
                                                     .extra_args = "--spectator mirror"});
      exit_code_ = r.exit_code;
      log_ = r.log;
      done = true;
    });
    watch_window(done);
    run.join();
  }
  static void TearDownTestSuite() { test::remove_output_if_passed(dir_); }

  // Finds the window, reads it once its picture holds still, then asks it to close.
  static void watch_window(const std::atomic<bool>& done) {
    test::tolerate_x_errors();  // the app's window goes away when its run ends
    Display* d = XOpenDisplay(nullptr);
    ASSERT_NE(d, nullptr);
    Window w = 0;
    std::vector<std::uint8_t> last;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!w) w = test::find_window(d, DefaultRootWindow(d), "wifixr spectator");
      if (!w) continue;
      XWindowAttributes attrs{};
      if (!XGetWindowAttributes(d, w, &attrs)) continue;
      window_size_ = {attrs.width, attrs.height};
      auto now = test::window_rgb(d, w, 0, 0, kEye, kEye);
      const bool drawn = std::any_of(now.begin(), now.end(), [](std::uint8_t v) { return v > 8; });
      if (drawn && now == last) {
        shown_ = std::move(now);
        break;
      }
      last = std::move(now);
    }
    if (w && !shown_.empty()) {
      press_f12(d, w);
      const auto shots = dir_ / "campus" / "screenshots";
      while (!done && !(fs::exists(shots) && !fs::is_empty(shots)))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      XEvent ev{};
      ev.xclient.type = ClientMessage;
      ev.xclient.window = w;
      ev.xclient.message_type = XInternAtom(d, "WM_PROTOCOLS", 0);
      ev.xclient.format = 32;
      ev.xclient.data.l[0] = long(XInternAtom(d, "WM_DELETE_WINDOW", 0));
      XSendEvent(d, w, 0, NoEventMask, &ev);
      XFlush(d);
      closed_at_ = std::chrono::steady_clock::now();
    }
    XCloseDisplay(d);
  }

  static void press_f12(Display* d, Window w) {
    for (const bool press : {true, false}) wifixr::test::send_key_event(d, w, XK_F12, press);
    XFlush(d);
  }

  static fs::path dir_;
  static int exit_code_;
  static std::string log_;
  static std::vector<std::uint8_t> shown_;
  static std::pair<int, int> window_size_;
  static std::optional<std::chrono::steady_clock::time_point> closed_at_;
};

fs::path XrSpectator::dir_;
int XrSpectator::exit_code_ = -1;
std::string XrSpectator::log_;
std::vector<std::uint8_t> XrSpectator::shown_;
std::pair<int, int> XrSpectator::window_size_;
std::optional<std::chrono::steady_clock::time_point> XrSpectator::closed_at_;

TEST_F(XrSpectator, RunEndsCleanlyWithNoValidationReports) {
  EXPECT_EQ(exit_code_, 0) << log_;
  EXPECT_EQ(test::validation_reports(dir_, log_), "");
}

TEST_F(XrSpectator, TheWindowShowsTheLeftEyeAsSubmitted) {
  ASSERT_FALSE(shown_.empty()) << "no spectator window with a still picture was seen\n" << log_;
  EXPECT_EQ(window_size_, std::make_pair(kEye, kEye));  // an eye this small is mirrored 1:1
  const auto record = test::capture_record(dir_ / "captures", kCaptured);
  ASSERT_FALSE(record.is_null()) << log_;
  const test::RgbImage left = test::load_rgb(test::capture_png(dir_ / "captures", record, 0));
  ASSERT_EQ(left.w, kEye);
  ASSERT_EQ(shown_.size(), left.px.size());
  const std::size_t off = test::pixels_differing(shown_, 3, left.px, 3, std::size_t(kEye) * kEye, 2);
  EXPECT_EQ(off, 0u) << "pixels of the window that differ by more than 2 levels from the left eye";
  const test::RgbImage right = test::load_rgb(test::capture_png(dir_ / "captures", record, 1));
  EXPECT_GT(test::pixels_differing(shown_, 3, right.px, 3, std::size_t(kEye) * kEye, 2), 100u)
      << "the window should show the left eye, which differs from the right";
}

TEST_F(XrSpectator, F12InTheWindowWritesTheLeftEyesScreenshot) {
  std::vector<fs::path> shots;
  if (fs::exists(dir_ / "campus" / "screenshots"))
    for (const auto& e : fs::directory_iterator(dir_ / "campus" / "screenshots")) shots.push_back(e.path());
  ASSERT_EQ(shots.size(), 1u) << "one F12 press, one screenshot\n" << log_;
  const std::string name = shots[0].filename().string();
  EXPECT_EQ(name.rfind("wifixr-", 0), 0u) << name;
  EXPECT_NE(name.find("-yaw"), std::string::npos) << name << ": the pose is in the name";
  const test::RgbImage shot = test::load_rgb(shots[0]);
  const auto record = test::capture_record(dir_ / "captures", kCaptured);
  ASSERT_FALSE(record.is_null()) << log_;
  const test::RgbImage left = test::load_rgb(test::capture_png(dir_ / "captures", record, 0));
  ASSERT_EQ(shot.w, left.w);
  ASSERT_EQ(shot.h, left.h);
  EXPECT_EQ(test::pixels_differing(shot.px, 3, left.px, 3, std::size_t(kEye) * kEye, 2), 0u)
      << "the screenshot is the (still) left eye";
}

TEST_F(XrSpectator, ClosingTheWindowEndsTheMirrorNotTheSession) {
  ASSERT_TRUE(closed_at_.has_value()) << log_;
  EXPECT_NE(log_.find("spectator window: closed by the user; the session goes on"), std::string::npos)
      << log_;
  EXPECT_NE(log_.find("session ended after " + std::to_string(kFrames - 1) + " rendered frames"),
            std::string::npos)
      << log_;
  // "spectator window: N frames mirrored": fewer than the session's, since it closed early.
  const auto at = log_.find(" frames mirrored");
  ASSERT_NE(at, std::string::npos) << log_;
  const auto from = log_.rfind("spectator window: ", at);
  ASSERT_NE(from, std::string::npos);
  const int mirrored = std::stoi(log_.substr(from + 18, at - from - 18));
  EXPECT_GT(mirrored, 0);
  EXPECT_LT(mirrored, kFrames - 1);
}

}  // namespace
