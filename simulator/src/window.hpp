/// @brief Desktop window: an X11 window presenting the submitted eye images through Vulkan WSI on
/// the application's device, and the keyboard/mouse that drive the head and controllers.
///
/// Controls (documented in docs/SIMULATOR.md):
///   W/S forward/back, A/D left/right, Q/E down/up (1.5 m/s in the head's yaw frame);
///   mouse with the left button held: look (or point the selected controller);
///   Tab: cycle the mouse between head, left controller, right controller;
///   left controller: F trigger, G squeeze, R menu, X/C x/y buttons, I/J/K/L thumbstick;
///   right controller: Space trigger, H squeeze, B/N a/b buttons, arrow keys thumbstick;
///   F12: screenshot of the window's image (both eyes side by side, as shown) to
///        <screenshot_dir>/wifixr-sim-YYYYMMDD-HHMMSS-x<x>y<y>z<z>-yaw<deg>.png (the head's STAGE
///        position in metres and yaw in degrees; screenshot_dir defaults to the working folder),
///        an 8-bit RGB PNG written atomically, the path printed to stderr;
///   Escape or closing the window: quit (the session goes to STOPPING, then EXITING).
/// Thread rules: called only from the runtime under its lock (frame calls of the application).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "config.hpp"
#include "path_script.hpp"
#include "vk_fns.hpp"

namespace wifixr::sim {

/// What one eye submitted this frame: image region in COLOR_ATTACHMENT_OPTIMAL layout.
struct EyeImage {
  VkImage image = VK_NULL_HANDLE;  ///< observed; VK_NULL_HANDLE if the eye was not submitted
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t array_layer = 0;
  int32_t x = 0, y = 0, width = 0, height = 0;
};

/// Input gathered since the last poll.
struct WindowInput {
  float move_right = 0, move_up = 0, move_back = 0;  ///< each -1, 0 or 1 (keys held)
  float mouse_dx = 0, mouse_dy = 0;                  ///< pixels moved with the left button held
  bool cycle_mouse_target = false;
  bool quit = false;
  std::array<HandInput, 2> hands{};  ///< button/trigger/stick state from keys (poses unused)
};

class DesktopWindow {
 public:
  /// Opens the X display ($DISPLAY), a window titled "wifixr simulator", a surface and a
  /// swapchain on the application's device. On failure returns nullptr and sets `error`.
  static std::unique_ptr<DesktopWindow> create(const VkFns& vk, VkQueue queue, uint32_t queue_family,
                                               const SimConfig& config, std::string& error);
  ~DesktopWindow();
  DesktopWindow(const DesktopWindow&) = delete;
  DesktopWindow& operator=(const DesktopWindow&) = delete;

  /// Drains pending X events into the key state; returns the state to apply this frame.
  WindowInput poll();

  /// Blits the eye images side by side (or one eye) into the window and presents it; after an
  /// F12 press, also writes that image as a screenshot named with `head_stage` (see above).
  bool present(const std::array<EyeImage, 2>& eyes, const XrPosef& head_stage, std::string& error);

  /// Waits until the window's blits of earlier frames have finished (before their source
  /// swapchain images may be destroyed).
  void wait_idle();

 private:
  struct Impl;
  explicit DesktopWindow(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wifixr::sim
