// @brief The walkthrough's options and entry point, shared by the default command and `demo`.
#pragma once

#include <cstdint>
#include <string>

namespace wifixr::app {

struct WalkArgs {
  std::string scene;         ///< manifest; empty: the default campus
  bool simulator = false;    ///< point the Khronos loader at the bundled simulator
  bool headless = false;     ///< simulator without a window
  bool window = false;       ///< simulator in a desktop window
  std::string path;          ///< simulator path file (scripted head/controllers)
  std::uint64_t frames = 0;  ///< end after N frames (0: when the user or runtime ends it)
  std::string capture;       ///< simulator capture folder
  bool validation = false;
  std::string trace;               ///< per-frame JSON lines of the user's position
  std::string stereo = "auto";     ///< "auto", "multiview" or "per-view" (see StereoPath)
  std::string spectator = "auto";  ///< --spectator: auto, mirror or off
  bool ptf_in_frame = false;       ///< user PTFs compiled and built inside the frame (XrRunOptions)
  bool planner_in_frame = false;   ///< the planner's fit and what-ifs inside the frame (XrRunOptions)
  std::string render_scale = "1";  ///< "auto" or F in (0, 1] (parse_render_scale, XrRunOptions)
  std::string ptf;                 ///< PTF mix list replacing the scene's switches; empty: the scene's
  bool no_volume = false;          ///< scene passes only (benchmarks)
  std::string volume_resolution = "auto";  ///< --volume-resolution: auto, half or full (XrRunOptions)
};

/// Runs the stereo walkthrough; prints its own messages; returns an ExitCode.
int run_walkthrough(const WalkArgs& args);

}  // namespace wifixr::app
