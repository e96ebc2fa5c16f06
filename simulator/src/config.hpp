/// @brief Simulator configuration: device model, drive mode, pacing, capture and exit settings.
///
/// Every option has a default (close to a current consumer headset). Values come from, in
/// increasing priority: built-in defaults, the JSON file named by WIFIXR_SIM_CONFIG, and one
/// environment variable per option (WIFIXR_SIM_<KEY in upper case>). docs/SIMULATOR.md lists them.
/// Frames: OpenXR's y-up convention (+x right, +y up, -z forward) in the STAGE space, metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wifixr::sim {

/// Field of view of one eye as OpenXR angles (radians at run time, degrees in configuration).
/// left/down are negative for a symmetric frustum.
struct FovDeg {
  double left_deg, right_deg, up_deg, down_deg;
};

enum class DriveMode { kHeadless, kWindow };
enum class Pacing { kClock, kFast };             ///< clock: sleep to the refresh rate; fast: never sleep
enum class ScriptTiming { kPerFrame, kByTime };  ///< path file: sample i at frame i, or by seconds
enum class WindowEyes { kBoth, kLeft, kRight };

struct SimConfig {
  // Device model.
  /// Recommended per-eye image size (pixels). In window mode, unless either was set (file or
  /// environment), load_config sets them to the window's per-eye size: half the window's width
  /// (window_eyes both) or all of it (left/right) by its height, so an app that renders the
  /// recommendation renders what the window shows, 1:1.
  uint32_t eye_width_px = 2064;
  uint32_t eye_height_px = 2208;
  uint32_t max_eye_width_px = 4128;
  uint32_t max_eye_height_px = 4416;
  uint32_t max_samples = 4;  ///< recommended sample count is always 1
  double refresh_hz = 90.0;
  FovDeg left_fov_deg{-49.0, 43.0, 45.0, -52.0};  ///< outer side wider, as on real optics
  FovDeg right_fov_deg{-43.0, 49.0, 45.0, -52.0};
  double ipd_m = 0.063;
  double eye_height_m = 1.65;  ///< head height above the STAGE floor at start
  double stage_width_m = 4.0;  ///< STAGE bounds along x
  double stage_depth_m = 3.0;  ///< STAGE bounds along z
  std::string interaction_profile = "/interaction_profiles/oculus/touch_controller";  ///< preferred

  // Driving.
  DriveMode mode = DriveMode::kHeadless;
  Pacing pacing = Pacing::kClock;
  std::string path_file;  ///< scripted poses/inputs; empty: still head, still controllers
  ScriptTiming script_timing = ScriptTiming::kPerFrame;
  WindowEyes window_eyes = WindowEyes::kBoth;
  uint32_t window_width_px = 1280;  ///< window client size (both eyes side by side)
  uint32_t window_height_px = 680;

  // Capture.
  std::string capture_dir;               ///< empty: capture off
  std::string screenshot_dir;            ///< the window's F12 screenshots; empty: the working folder
  uint32_t capture_every = 0;            ///< capture frames with index % N == 0 (0: off)
  std::vector<uint64_t> capture_frames;  ///< and these frame indices (0-based xrEndFrame count)
  int png_compression = 1;               ///< zlib level 0..9 (1: fast)

  // Ending.
  uint64_t exit_after_frames = 0;  ///< 0: never; else STOPPING -> EXITING after N ended frames
  double exit_after_s = 0.0;       ///< 0: never; else after this much predicted display time
  uint64_t lose_after_frames = 0;  ///< 0: never; else LOSS_PENDING after N frames (for tests)
};

/// Reads defaults, then the file named by WIFIXR_SIM_CONFIG, then WIFIXR_SIM_* variables.
/// On any bad value returns false and sets `error` to "<source>: <key>: <reason>".
bool load_config(SimConfig& out, std::string& error);

}  // namespace wifixr::sim
