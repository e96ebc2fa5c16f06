// @brief An unmodified third-party OpenXR app (Khronos hello_xr, Debian libopenxr-utils) runs
// on the simulator with both Vulkan bindings and renders something that is captured.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "sim_test_support.hpp"

namespace wifixr::test {
namespace {

// Runs hello_xr with `graphics` (under xvfb-run when `xvfb`); its stdin stays open until it
// exits, because hello_xr quits on a key press or end of input.
int run_hello_xr(const std::string& graphics, bool xvfb, const std::string& log_path) {
  int in[2];
  if (pipe(in) != 0) return -1;
  pid_t pid = fork();
  if (pid == 0) {
    dup2(in[0], 0);
    int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(log, 1);
    dup2(log, 2);
    close(in[1]);
    if (xvfb) {
      execlp("xvfb-run", "xvfb-run", "-a", "-s", "-screen 0 1024x768x24 -nolisten tcp", "hello_xr", "-g",
             graphics.c_str(), static_cast<char*>(nullptr));
    } else {
      execlp("hello_xr", "hello_xr", "-g", graphics.c_str(), static_cast<char*>(nullptr));
    }
    _exit(127);
  }
  close(in[0]);
  int status = 0;
  for (int i = 0; i < 1200; ++i) {  // up to 120 s on a loaded machine
    if (waitpid(pid, &status, WNOHANG) == pid) {
      close(in[1]);
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  close(in[1]);
  return -2;
}

class HelloXr : public SimTest, public ::testing::WithParamInterface<std::tuple<const char*, bool>> {};

TEST_P(HelloXr, RunsToExitAndRendersItsScene) {
  const std::string graphics = std::get<0>(GetParam());
  const bool window = std::get<1>(GetParam());
  std::string dir = fresh_output_dir(std::string("hello_xr_") + graphics + (window ? "_window" : ""));
  if (window) set_env("WIFIXR_SIM_MODE", "window");
  set_env("WIFIXR_SIM_EYE_WIDTH_PX", "320");
  set_env("WIFIXR_SIM_EYE_HEIGHT_PX", "240");
  set_env("WIFIXR_SIM_EXIT_AFTER_FRAMES", "20");
  set_env("WIFIXR_SIM_CAPTURE_DIR", dir);
  set_env("WIFIXR_SIM_CAPTURE_FRAMES", "10");
  const char* layers = std::getenv("XR_ENABLE_API_LAYERS");
  if (layers && *layers) {
    set_env("XR_CORE_VALIDATION_EXPORT_TYPE", "text");
    set_env("XR_CORE_VALIDATION_FILE_NAME", dir + "/core_validation.txt");
  }
  const std::string log = dir + "/hello_xr.log";
  ASSERT_EQ(run_hello_xr(graphics, window, log), 0) << "see " << log;
  std::stringstream text;
  text << std::ifstream(log).rdbuf();
  EXPECT_NE(text.str().find("XR_SESSION_STATE_EXITING"), std::string::npos) << "see " << log;
  EXPECT_EQ(text.str().find("Validation Error"), std::string::npos) << "Vulkan validation, see " << log;
  if (layers && *layers) {  // the layer really ran (it announces its output mode once)
    EXPECT_NE(text.str().find("Core Validation output type"), std::string::npos) << "see " << log;
  }
  std::stringstream reports;
  reports << std::ifstream(dir + "/core_validation.txt").rdbuf();
  EXPECT_EQ(reports.str().find("[VALID_"), std::string::npos) << reports.str();
  // hello_xr clears to a grey and draws coloured cubes: the capture must show several colours.
  for (const char* eye : {"/frame_000010_left.png", "/frame_000010_right.png"}) {
    PngImage img;
    std::string err;
    ASSERT_TRUE(read_png(dir + eye, img, err)) << err;
    EXPECT_EQ(img.width, 320u);
    std::set<uint32_t> colours;
    for (size_t p = 0; p < size_t(img.width) * img.height; ++p)
      colours.insert(uint32_t(img.data8[p * 3]) << 16 | uint32_t(img.data8[p * 3 + 1]) << 8 |
                     img.data8[p * 3 + 2]);
    EXPECT_GE(colours.size(), 4u) << eye;
  }
}

INSTANTIATE_TEST_SUITE_P(Bindings, HelloXr,
                         ::testing::Combine(::testing::Values("Vulkan2", "Vulkan"), ::testing::Bool()),
                         [](const auto& param_info) {
                           return std::string(std::get<0>(param_info.param)) +
                                  (std::get<1>(param_info.param) ? "_window" : "_headless");
                         });

}  // namespace
}  // namespace wifixr::test
