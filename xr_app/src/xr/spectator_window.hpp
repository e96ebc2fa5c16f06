// @brief The spectator view: a desktop window (X11, $DISPLAY) mirroring the left eye next to a
// headset session, presented through Vulkan WSI on the walkthrough's own device and queue.
//
// Needs VK_KHR_surface + VK_KHR_xlib_surface in the instance and VK_KHR_swapchain in the device
// (create_vulkan_through_runtime's `window_extensions`). Once per frame, after the frame's
// submission and before the eye swapchains are released, present() records and submits a blit
// of the left eye's rendered part (COLOR_ATTACHMENT_OPTIMAL before and after) into the window's
// next image, stretched to the window, and presents it; it never waits for the display
// (mailbox or immediate when offered, else FIFO: then the frame waits for a free image). The
// window is titled "wifixr spectator"; closing it only closes the mirror.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>

#include "common/result.hpp"
#include "render/vk_context.hpp"

namespace wifixr::app {

class SpectatorWindow {
 public:
  /// Opens a `width`×`height` window on $DISPLAY with a swapchain on `ctx`'s device. Errors:
  /// no display, the queue cannot present to it, a failed WSI call.
  static Result<std::unique_ptr<SpectatorWindow>> create(render::VulkanContext& ctx, std::uint32_t width,
                                                         std::uint32_t height);
  ~SpectatorWindow();
  SpectatorWindow(const SpectatorWindow&) = delete;
  SpectatorWindow& operator=(const SpectatorWindow&) = delete;

  /// Mirrors `eye` (array layer `layer`, its [0, extent) part) into the window. A failure
  /// closes the mirror (returns the Error once; later calls do nothing).
  Status present(VkImage eye, std::uint32_t layer, VkExtent2D extent);

 private:
  struct Impl;
  explicit SpectatorWindow(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wifixr::app
