/// @brief The compositors xrEndFrame feeds (frame capture, the desktop window) and the session's
/// pose source; the interfaces are in frame_output.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "frame_output.hpp"
#include "runtime.hpp"

namespace wifixr::sim {

/// The session's pose source: the path script (or rest pose) plus the desktop window's offset.
class SessionPoses final : public PoseSource {
 public:
  explicit SessionPoses(const Session& s) : s_(s) {}
  [[nodiscard]] XrPosef head_pose_stage() const override;
  [[nodiscard]] XrPosef eye_pose_stage(int eye) const override;

 private:
  const Session& s_;
};

/// Captures the frames the configuration names (capture_every / capture_frames): the first
/// projection layer's colour and depth images as PNG and the frame's JSON record (docs/SIMULATOR.md
/// "Capture output"), through `writer`, which it observes.
std::unique_ptr<Compositor> make_capture_compositor(CaptureWriter& writer, const SimConfig& config);

/// Presents the first projection layer's eye images in the desktop window, which it observes.
std::unique_ptr<Compositor> make_window_compositor(DesktopWindow& window);

}  // namespace wifixr::sim
