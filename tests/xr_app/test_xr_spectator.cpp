// @brief The spectator window end to end: the walkthrough on the simulator (headless, both
// validation layers) with --spectator under a private Xvfb; while it runs, the "wifixr spectator"
// window shows the left eye (the head is still, so every frame is the same image): its mean
// colour matches the captured left eye's, and the run is clean.
// gtest and our headers before Xlib: its macros (None, Bool, Status) break them.
// clang-format off
#include "xr_script_support.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
// clang-format on
#include <signal.h>
#include <spawn.h>

#include <array>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace fs = std::filesystem;
using namespace wifixr;

namespace {

Window find_window(Display* d, Window w, const char* title) {
  char* name = nullptr;
  if (XFetchName(d, w, &name) && name) {
    const bool match = std::strcmp(name, title) == 0;
    XFree(name);
    if (match) return w;
  }
  Window root = 0, parent = 0, *children = nullptr;
  unsigned n = 0;
  Window found = 0;
  if (XQueryTree(d, w, &root, &parent, &children, &n)) {
    for (unsigned i = 0; i < n && !found; ++i) found = find_window(d, children[i], title);
    if (children) XFree(children);
  }
  return found;
}

std::array<double, 3> mean_rgb(Display* d, Window w) {
  XWindowAttributes attrs{};
  if (!XGetWindowAttributes(d, w, &attrs) || attrs.map_state != IsViewable) return {-1, -1, -1};
  XImage* img = XGetImage(d, w, 0, 0, unsigned(attrs.width), unsigned(attrs.height), AllPlanes, ZPixmap);
  if (!img) return {-1, -1, -1};
  std::array<double, 3> m{0, 0, 0};
  for (int y = 0; y < attrs.height; ++y)
    for (int x = 0; x < attrs.width; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      m[0] += double((p >> 16) & 0xff);
      m[1] += double((p >> 8) & 0xff);
      m[2] += double(p & 0xff);
    }
  XDestroyImage(img);
  for (double& v : m) v /= double(attrs.width) * attrs.height;
  return m;
}

class XrSpectator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_output_dir(WIFIXR_TEST_OUTPUT_DIR, "xr-spectator");
    ASSERT_TRUE(test::generate_campus(WIFIXR_EXE, dir_ / "campus", "--seed 2 --trees 0 --map-px 256"));
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const std::string fd = std::to_string(fds[1]);
    const char* argv[] = {"Xvfb",       "-displayfd", fd.c_str(), "-screen", "0",
                          "800x600x24", "-nolisten",  "tcp",      nullptr};
    ASSERT_EQ(posix_spawnp(&xvfb_, "Xvfb", nullptr, nullptr, const_cast<char**>(argv), environ), 0)
        << "Xvfb not found (package xvfb)";
    close(fds[1]);
    std::string number;
    char ch = 0;
    while (read(fds[0], &ch, 1) == 1 && ch != '\n') number += ch;
    close(fds[0]);
    ASSERT_FALSE(number.empty());
    ::setenv("DISPLAY", (":" + number).c_str(), 1);
    Display* d = XOpenDisplay(nullptr);
    ASSERT_NE(d, nullptr);

    std::ofstream path(dir_ / "still.txt");
    for (int f = 0; f < kFrames; ++f) path << f / 90.0 << " head.pos=0,1.65,0 head.yaw_deg=0\n";
    path.close();
    std::thread run([&] {
      result_ = test::run_scripted_walkthrough({.dir = dir_,
                                                .scene = dir_ / "campus" / "scene.json",
                                                .path_file = dir_ / "still.txt",
                                                .eye_px = 128,
                                                .frames = kFrames,
                                                .capture_frames = {5},
                                                .extra_args = "--no-volume --spectator"});
    });
    // Wait for the window, then for a frame in it (not the black of a fresh window).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < until) {
      const Window w = find_window(d, DefaultRootWindow(d), "wifixr spectator");
      if (w) {
        const auto m = mean_rgb(d, w);
        if (m[0] + m[1] + m[2] > 30.0) {
          shown_ = m;
          break;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    run.join();
    XCloseDisplay(d);
  }
  static void TearDownTestSuite() {
    if (xvfb_ > 0) {
      kill(xvfb_, SIGTERM);
      waitpid(xvfb_, nullptr, 0);
    }
    ::unsetenv("DISPLAY");
    test::remove_output_if_passed(dir_);
  }
  static constexpr int kFrames = 90;
  static fs::path dir_;
  static pid_t xvfb_;
  static test::ScriptedResult result_;
  static std::array<double, 3> shown_;
};
fs::path XrSpectator::dir_;
pid_t XrSpectator::xvfb_ = -1;
test::ScriptedResult XrSpectator::result_;
std::array<double, 3> XrSpectator::shown_{-1, -1, -1};

}  // namespace

TEST_F(XrSpectator, RunEndsCleanlyWithTheWindowOpen) {
  ASSERT_EQ(result_.exit_code, 0) << result_.log;
  EXPECT_NE(result_.log.find("spectator: the left eye in a 128x128 window"), std::string::npos)
      << result_.log;
  EXPECT_EQ(test::validation_reports(dir_, result_.log), "");
}

TEST_F(XrSpectator, TheWindowShowsTheLeftEye) {
  ASSERT_EQ(result_.exit_code, 0) << result_.log;
  ASSERT_GE(shown_[0], 0.0) << "no frame seen in the spectator window";
  const test::RgbImage eye =
      test::load_rgb(test::capture_png(dir_ / "captures", test::capture_record(dir_ / "captures", 5), 0));
  ASSERT_GT(eye.w, 0);
  std::array<double, 3> m{0, 0, 0};
  for (std::size_t i = 0; i < eye.px.size(); ++i) m[i % 3] += eye.px[i];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(shown_[k], m[k] / (double(eye.w) * eye.h), 3.0) << "channel " << k;
}
