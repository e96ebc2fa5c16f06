/// @brief The interfaces between xrEndFrame and what it feeds: a pose source (where the device
/// was for the frame) and compositors (frame capture, the desktop window) that take each
/// validated frame.
///
/// Compositors are called under the runtime lock on the thread that calls xrEndFrame, after
/// validate_frame_layers accepted every layer: they may look handles up without checking them
/// again. They report their failures on stderr; a failure never changes xrEndFrame's result.
#pragma once

#include <openxr/openxr.h>

#include <cstdint>

namespace wifixr::sim {

/// Where the device was at the frame's display time, in STAGE (metres, unit quaternions).
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  [[nodiscard]] virtual XrPosef head_pose_stage() const = 0;
  /// `eye` 0 is the left eye, 1 the right.
  [[nodiscard]] virtual XrPosef eye_pose_stage(int eye) const = 0;
};

/// One validated xrEndFrame: all observed, valid for the compose() call only.
struct SubmittedFrame {
  uint64_t index = 0;  ///< frames ended before this one
  const XrFrameEndInfo* info = nullptr;
  XrDuration period_ns = 0;  ///< the predicted display period
  const PoseSource* poses = nullptr;
};

class Compositor {
 public:
  virtual ~Compositor() = default;
  virtual void compose(const SubmittedFrame& frame) = 0;
};

}  // namespace wifixr::sim
