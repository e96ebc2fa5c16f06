/// @brief Scripted path file: timestamps -> head pose, controller poses and input states.
///
/// Text format, one sample per line, '#' starts a comment:
///   <t_s> key=value key=value ...
/// Keys (poses in the STAGE space, metres, quaternions x,y,z,w; fields left out hold the value
/// of the previous sample, the first sample starts from the device model's rest pose):
///   head.pos=x,y,z  head.rot=x,y,z,w  head.yaw_deg=a (about +y, replaces head.rot)
///   left.pos / right.pos / left.rot / right.rot / left.yaw_deg ...   (grip poses)
///   <hand>.trigger=0..1  <hand>.squeeze=0..1  <hand>.stick=x,y (each -1..1)
///   <hand>.select|menu|system|a|b|x|y|stick_click|trigger_touch|stick_touch=0|1
/// t_s must not decrease. Errors name the file, the line and the reason.
#pragma once

#include <openxr/openxr.h>

#include <array>
#include <string>
#include <vector>

namespace wifixr::sim {

/// Inputs of one controller; the simulator maps interaction-profile paths onto these fields.
struct HandInput {
  XrPosef grip_pose_stage{};  ///< grip pose in STAGE (the aim pose is derived from it)
  float trigger = 0.0f, squeeze = 0.0f;
  XrVector2f stick{0.0f, 0.0f};
  bool select = false, menu = false, system = false, a = false, b = false, x = false, y = false;
  bool stick_click = false, trigger_touch = false, stick_touch = false;
};

/// Full tracked state at one instant.
struct TrackedState {
  XrPosef head_pose_stage{};         ///< head (centre between the eyes) in STAGE
  std::array<HandInput, 2> hands{};  ///< [0] left, [1] right
};

struct PathSample {
  double t_s = 0.0;
  TrackedState state;
};

/// Parses `path`; on failure returns false and sets `error` to "file:line: reason".
/// `rest` is the state the first sample's missing fields start from.
bool load_path_script(const std::string& path, const TrackedState& rest, std::vector<PathSample>& out,
                      std::string& error);

/// State at `t_s` (poses and analogue values interpolated linearly, buttons from the earlier sample).
TrackedState sample_by_time(const std::vector<PathSample>& samples, double t_s);

}  // namespace wifixr::sim
