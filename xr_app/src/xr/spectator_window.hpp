// @brief SpectatorWindow: a desktop window beside a headset session that mirrors the left eye, so
// people in the room (or a video call) see what the planner sees.
//
// An X11 window ("wifixr spectator", $DISPLAY) with a Vulkan swapchain on the session's device and
// queue. Each frame the walkthrough blits the drawn part of the left eye's swapchain image into the
// window's next image, letterboxed to keep the eye's aspect (bars black), inside the frame's own
// command buffer and submission, then presents it. The window never paces the headset: it presents
// with MAILBOX or IMMEDIATE when the surface offers one (FIFO, the fallback, may wait for the
// desktop's refresh). F12 in the window asks for a screenshot. Closing the window ends the mirror,
// not the session. A resize rebuilds the
// swapchain. Every failure after opening (lost surface, out-of-date swapchain that cannot be
// rebuilt) closes the mirror with a message; the session goes on.
//
// Needs the instance extensions VK_KHR_surface + VK_KHR_xlib_surface and the device extension
// VK_KHR_swapchain (create_vulkan_through_runtime enables them when asked), and eye swapchains
// with TRANSFER_SRC usage. Frame thread only.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "render/vk_context.hpp"
#include "xr_program.hpp"

namespace wifixr::app {

/// The decision of `mode` for a runtime named `runtime_name` with `display` ($DISPLAY, null or
/// empty when unset).
bool spectator_wanted(SpectatorMode mode, const char* display, const std::string& runtime_name);

/// A rectangle in window pixels.
struct PixelRect {
  std::int32_t x = 0, y = 0;
  std::uint32_t width = 0, height = 0;
};

/// Where a `source` image goes in a `window`: as large as fits, aspect kept, centred.
PixelRect letterbox(std::uint32_t source_width, std::uint32_t source_height, std::uint32_t window_width,
                    std::uint32_t window_height);

/// The window size for mirroring an eye of `eye_width`×`eye_height`: the eye's aspect, at most
/// 1280×960, never larger than the eye.
PixelRect spectator_window_size(std::uint32_t eye_width, std::uint32_t eye_height);

class SpectatorWindow {
 public:
  /// Opens the window (sized by spectator_window_size) and its swapchain on `ctx`'s device and
  /// queue; `frames_in_flight` is the FrameRing's. Errors: no X display, no surface support on the
  /// queue family, no swapchain.
  static Result<std::unique_ptr<SpectatorWindow>> open(render::VulkanContext& ctx, std::uint32_t eye_width,
                                                       std::uint32_t eye_height,
                                                       std::uint32_t frames_in_flight);
  ~SpectatorWindow();
  SpectatorWindow(const SpectatorWindow&) = delete;
  SpectatorWindow& operator=(const SpectatorWindow&) = delete;

  /// Drains the window's events and acquires its next image for the frame in FrameRing slot
  /// `slot`; false when nothing is to be drawn this frame (closed, minimised, being rebuilt).
  bool begin_frame(std::uint32_t slot);
  /// Records into `cmd` the blit of layer `layer` of `eye` (COLOR_ATTACHMENT_OPTIMAL, left in that
  /// layout), its top-left `width`×`height` pixels, into the acquired image; only after a true
  /// begin_frame.
  void record_mirror(VkCommandBuffer cmd, VkImage eye, std::uint32_t layer, std::uint32_t width,
                     std::uint32_t height);
  /// What the frame's submission waits for (the acquire) and signals (ready to present).
  [[nodiscard]] VkSemaphoreSubmitInfo wait_info() const;
  [[nodiscard]] VkSemaphoreSubmitInfo signal_info() const;
  /// Presents the acquired image (after the submission).
  void present();

  /// False once the user closed the window or it failed; `message()` then says why.
  [[nodiscard]] bool is_open() const;
  /// True once after F12 was pressed in the window (the walkthrough then takes a screenshot of
  /// the left eye, as the Comfort tab's button does).
  bool take_screenshot_request();
  [[nodiscard]] const std::string& message() const;
  [[nodiscard]] std::uint64_t frames_presented() const;
  [[nodiscard]] std::uint64_t native_window() const;  ///< the X11 Window id (tests find it)

  struct Impl;

 private:
  explicit SpectatorWindow(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wifixr::app
