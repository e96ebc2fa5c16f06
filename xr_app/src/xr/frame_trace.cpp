// @brief FrameTrace: the trace's line format (tests parse it; keep the fields and precision).
#include "frame_trace.hpp"

#include <cstdio>
#include <glm/trigonometric.hpp>

#include "common/atomic_file.hpp"

namespace wifixr::app {

void FrameTrace::begin_frame(std::uint64_t frame, const glm::vec3& head, const StageFrame& stage,
                             bool tabletop) {
  if (!enabled()) return;
  char line[320];
  std::snprintf(line, sizeof line,
                "{\"frame\":%llu,\"head_enu_m\":[%.4f,%.4f,%.4f],\"origin_enu_m\":[%.4f,%.4f,%.4f],"
                "\"yaw_deg\":%.3f,\"scale\":%.3f,\"tabletop\":%s",
                static_cast<unsigned long long>(frame), head.x, head.y, head.z, stage.origin_enu_m.x,
                stage.origin_enu_m.y, stage.origin_enu_m.z, glm::degrees(stage.yaw_rad), stage.scale,
                tabletop ? "true" : "false");
  text_ += line;
  open_ = true;
}

void FrameTrace::end_frame(bool submitted, double frame_ms, double period_ms, float render_scale,
                           std::uint32_t width_px, std::uint32_t height_px, const char* volume) {
  if (!open_) return;
  char tail[200];
  std::snprintf(tail, sizeof tail,
                ",\"rendered\":%s,\"frame_ms\":%.3f,\"period_ms\":%.3f,\"render_scale\":%.3f,\"render_px\":[%"
                "u,%u],\"volume\":\"%s\"}\n",
                submitted ? "true" : "false", frame_ms, period_ms, render_scale, width_px, height_px, volume);
  text_ += tail;
  open_ = false;
}

Status FrameTrace::write() const {
  if (!enabled()) return Ok{};
  return write_file_atomic(path_, text_);
}

}  // namespace wifixr::app
