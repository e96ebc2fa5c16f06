/// @brief Helpers shared by the simulator-scripted walkthrough tests (panel, PTF files, planner):
/// captured eye images, pixel differences, and aiming the simulated right controller.
#pragma once

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace wifixr::test {

/// An 8-bit RGB image read from a capture PNG (empty when it could not be read).
struct RgbImage {
  int w = 0, h = 0;
  std::vector<std::uint8_t> px;  ///< row-major, 3 bytes per pixel
};

inline RgbImage load_rgb(const std::filesystem::path& png) {
  RgbImage img;
  int n = 0;
  unsigned char* data = stbi_load(png.c_str(), &img.w, &img.h, &n, 3);
  if (!data) return img;
  img.px.assign(data, data + std::size_t(img.w) * img.h * 3);
  stbi_image_free(data);
  return img;
}

/// Pixels (of the first `count`) where some RGB channel of `a` and `b` differs by more than
/// `tolerance`; `a_channels`/`b_channels` are 3 (RGB) or 4 (RGBA, alpha ignored).
inline std::size_t pixels_differing(std::span<const std::uint8_t> a, int a_channels,
                                    std::span<const std::uint8_t> b, int b_channels, std::size_t count,
                                    int tolerance) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if ((i + 1) * a_channels > a.size() || (i + 1) * b_channels > b.size()) break;
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a[i * a_channels + c]) - int(b[i * b_channels + c])) > tolerance) {
        ++n;
        break;
      }
  }
  return n;
}

/// A fresh, empty folder for one test suite's files: `root`/`name`-PID (so parallel ctest
/// processes never share one).
inline std::filesystem::path fresh_output_dir(const std::filesystem::path& root, const std::string& name) {
  const std::filesystem::path dir = root / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Deletes a suite's folder when every test of the running suite passed and
/// WIFIXR_KEEP_TEST_OUTPUT is unset; a failure keeps its files for a look.
inline void remove_output_if_passed(const std::filesystem::path& dir) {
  if (::testing::UnitTest::GetInstance()->current_test_suite()->Passed() &&
      !std::getenv("WIFIXR_KEEP_TEST_OUTPUT"))
    std::filesystem::remove_all(dir);
}

/// Runs `exe generate-campus ARGS --out out`, its output in `out`.log; true when it exited 0.
inline bool generate_campus(const std::string& exe, const std::filesystem::path& out,
                            const std::string& args) {
  const std::string cmd =
      exe + " generate-campus " + args + " --out " + out.string() + " > " + out.string() + ".log 2>&1";
  return std::system(cmd.c_str()) == 0;
}

/// The simulator's capture record of `frame` (captures/frame_NNNNNN.json); null when that frame
/// was not captured.
inline nlohmann::json capture_record(const std::filesystem::path& captures, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.json", frame);
  std::ifstream in(captures / name);
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

/// The PNG of view `eye` of the first layer of a capture record.
inline std::filesystem::path capture_png(const std::filesystem::path& captures, const nlohmann::json& record,
                                         int eye) {
  return captures / record["layers"][0]["views"][eye]["png"].get<std::string>();
}

/// The simulator's aim pose is the grip's, 5 cm ahead and pitched 30° down. The grip orientation
/// (stage frame) at `grip_pos` whose aim ray passes through `target` (stage metres), by a few
/// fixed-point rounds.
inline glm::quat grip_aiming_at(glm::vec3 grip_pos, glm::vec3 target) {
  const glm::quat aim_in_grip = glm::angleAxis(glm::radians(-30.0f), glm::vec3(1, 0, 0));
  glm::quat grip(1.0f, 0.0f, 0.0f, 0.0f);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 aim_origin = grip_pos + grip * glm::vec3(0.0f, 0.0f, -0.05f);
    const glm::quat aim = glm::quatLookAt(glm::normalize(target - aim_origin), glm::vec3(0, 1, 0));
    grip = aim * glm::inverse(aim_in_grip);
  }
  return grip;
}

/// The aim ray (stage metres) of a grip at `grip_pos` with orientation `grip`: the simulator's
/// aim pose, 5 cm ahead of the grip and pitched 30° down.
inline void aim_ray(glm::vec3 grip_pos, const glm::quat& grip, glm::vec3& origin, glm::vec3& dir) {
  const glm::quat aim_in_grip = glm::angleAxis(glm::radians(-30.0f), glm::vec3(1, 0, 0));
  origin = grip_pos + grip * glm::vec3(0.0f, 0.0f, -0.05f);
  dir = glm::normalize(grip * aim_in_grip * glm::vec3(0, 0, -1));
}

/// The lines of `log` that start with `prefix`.
inline std::vector<std::string> log_lines(const std::string& log, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

/// "x,y,z,w" as the simulator's script files take an orientation.
inline std::string quat_text(const glm::quat& q) {
  char s[128];
  std::snprintf(s, sizeof s, "%.7f,%.7f,%.7f,%.7f", q.x, q.y, q.z, q.w);
  return s;
}

/// One headless walkthrough on the simulator (Oculus Touch profile, OpenXR core validation and
/// the app's Vulkan validation on, fast pacing), driven by a path script. XDG_CONFIG_HOME is
/// `dir`/config (the user's settings.json is never read or written; `extra_env` may override). `exe` and
/// `simulator_manifest` default to the test build's (WIFIXR_EXE, WIFIXR_SIMULATOR_MANIFEST).
struct ScriptedRun {
#if defined(WIFIXR_EXE) && defined(WIFIXR_SIMULATOR_MANIFEST)
  std::string exe = WIFIXR_EXE;
  std::string simulator_manifest = WIFIXR_SIMULATOR_MANIFEST;
#else
  std::string exe;                 ///< the wifixr executable
  std::string simulator_manifest;  ///< the simulator runtime's JSON manifest
#endif
  std::filesystem::path dir;        ///< run.log, trace.jsonl, captures/, core_validation.txt go here
  std::filesystem::path scene;      ///< scene.json
  std::filesystem::path path_file;  ///< the simulator's path script
  int eye_px = 128;                 ///< square eye size
  int frames = 0;
  std::vector<int> capture_frames;  ///< frames whose eyes are captured
  std::string extra_env;            ///< more VAR=value words, space-separated
  std::string extra_args;           ///< more app options, space-separated
};
struct ScriptedResult {
  int exit_code = -1;
  std::string log;  ///< the app's stdout and stderr
};

inline ScriptedResult run_scripted_walkthrough(const ScriptedRun& r) {
  std::string captures;
  for (int f : r.capture_frames) captures += (captures.empty() ? "" : ",") + std::to_string(f);
  const std::string env =
      "WIFIXR_SIMULATOR_MANIFEST=" + r.simulator_manifest +
      " WIFIXR_SIM_EYE_WIDTH_PX=" + std::to_string(r.eye_px) +
      " WIFIXR_SIM_EYE_HEIGHT_PX=" + std::to_string(r.eye_px) +
      " WIFIXR_SIM_PACING=fast WIFIXR_SIM_CAPTURE_EVERY=0 WIFIXR_SIM_CAPTURE_FRAMES=" + captures +
      " WIFIXR_SIM_INTERACTION_PROFILE=/interaction_profiles/oculus/touch_controller XDG_CONFIG_HOME=" +
      (r.dir / "config").string() + " " + r.extra_env +
      " XR_ENABLE_API_LAYERS=XR_APILAYER_LUNARG_core_validation XR_CORE_VALIDATION_EXPORT_TYPE=text"
      " XR_CORE_VALIDATION_FILE_NAME=" +
      (r.dir / "core_validation.txt").string();
  const std::string cmd = env + " " + r.exe + " --scene " + r.scene.string() +
                          " --simulator --headless --validation " + r.extra_args + " --frames " +
                          std::to_string(r.frames) + " --path " + r.path_file.string() + " --trace " +
                          (r.dir / "trace.jsonl").string() + " --capture " + (r.dir / "captures").string() +
                          " > " + (r.dir / "run.log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ScriptedResult out;
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream log;
  log << std::ifstream(r.dir / "run.log").rdbuf();
  out.log = log.str();
  return out;
}

/// What the validation layers reported during a scripted run whose files are in `dir` and whose
/// output is `log`; "" when nothing: the app's "validation error: …" / "validation warning: …"
/// lines (its Vulkan debug messenger), the OpenXR core validation layer not having run (its
/// banner missing from the log), and that layer's [VALID_…] reports (core_validation.txt).
inline std::string validation_reports(const std::filesystem::path& dir, const std::string& log) {
  std::string out;
  for (const char* what : {"validation error", "validation warning"})
    if (const auto at = log.find(what); at != std::string::npos)
      out += log.substr(at, log.find('\n', at) - at) + "\n";
  if (log.find("Core Validation output type") == std::string::npos)
    out += "the OpenXR core validation layer did not run\n";
  std::stringstream reports;
  reports << std::ifstream(dir / "core_validation.txt").rdbuf();
  if (reports.str().find("[VALID_") != std::string::npos) out += reports.str();
  return out;
}

}  // namespace wifixr::test
