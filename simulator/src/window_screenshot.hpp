/// @brief The desktop window's F12 screenshot: a copy of the window's swapchain image (after the
/// eyes were blitted in, before it is presented) to host memory, then an 8-bit RGB PNG.
///
/// Thread rules: as DesktopWindow (the runtime's lock). The copy is recorded into the window's
/// command buffer of the frame; write() runs after that frame's fence has signalled.
#pragma once

#include <openxr/openxr.h>

#include <ctime>
#include <string>

#include "host_buffer.hpp"
#include "vk_fns.hpp"

namespace wifixr::sim {

/// "wifixr-sim-YYYYMMDD-HHMMSS-x<x>y<y>z<z>-yaw<deg>.png": local time, the head's STAGE position
/// (metres, one decimal) and yaw about STAGE +y (whole degrees, 0..359, counter-clockwise).
std::string window_screenshot_name(std::time_t when, const XrPosef& head_stage);

class WindowScreenshot {
 public:
  explicit WindowScreenshot(const VkFns& vk) : vk_(vk) {}
  ~WindowScreenshot();
  WindowScreenshot(const WindowScreenshot&) = delete;
  WindowScreenshot& operator=(const WindowScreenshot&) = delete;

  /// Records the copy of `image` (TRANSFER_DST_OPTIMAL after transfer writes; left in
  /// TRANSFER_SRC_OPTIMAL) into `cmd`. False (with `error`) when no host buffer could be made.
  bool record(VkCommandBuffer cmd, VkImage image, VkFormat format, VkExtent2D extent, std::string& error);
  /// Writes the copied pixels to `path` (once the recorded commands completed).
  bool write(const std::string& path, std::string& error);

 private:
  const VkFns& vk_;
  HostBuffer buffer_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
};

}  // namespace wifixr::sim
