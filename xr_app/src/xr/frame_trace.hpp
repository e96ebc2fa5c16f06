// @brief The walkthrough's per-frame trace (XrRunOptions::trace_path): one JSON line per frame,
// kept in memory and written atomically at the end of the run.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>

#include "common/result.hpp"
#include "stage_frame.hpp"

namespace wifixr::app {

class FrameTrace {
 public:
  /// A disabled trace records nothing and writes nothing.
  explicit FrameTrace(std::string path) : path_(std::move(path)) {}
  [[nodiscard]] bool enabled() const { return !path_.empty(); }

  /// Opens frame `frame`'s line once the user has moved: head position and stage origin in ENU
  /// metres, yaw in degrees, stage scale, tabletop mode.
  void begin_frame(std::uint64_t frame, const glm::vec3& head_enu_m, const StageFrame& stage, bool tabletop);
  /// Closes the open line (if any) after xrEndFrame: whether a projection layer was submitted,
  /// the frame's wall time and the predicted display period (ms), the render scale, the
  /// submitted imageRect's size in pixels and the volume's march ("shells", "shells-half", or
  /// "off" without the volume pass).
  void end_frame(bool submitted, double frame_ms, double period_ms, float render_scale,
                 std::uint32_t width_px, std::uint32_t height_px, const char* volume);
  /// Writes every line to the path, atomically; Ok when disabled.
  [[nodiscard]] Status write() const;

 private:
  std::string path_;
  std::string text_;
  bool open_ = false;  ///< text_'s last line waits for the frame's time
};

}  // namespace wifixr::app
