// @brief SpectatorWindow: X11 window, WSI swapchain, per-frame blit of the left eye.
#include "spectator_window.hpp"

#include <algorithm>
#include <vector>

// Xlib last: its macros (Status, None, Bool) clash with ours.
#include <X11/Xlib.h>
#include <vulkan/vulkan_xlib.h>
#undef Status
#undef None
#undef Bool

namespace wifixr::app {

namespace {
constexpr int kFrames = 2;
Error wsi_fail(const char* what, VkResult r) {
  return fail("spectator", std::string(what) + " failed (VkResult " + std::to_string(int(r)) + ")");
}
}  // namespace

struct SpectatorWindow::Impl {
  render::VulkanContext* ctx = nullptr;
  Display* display = nullptr;
  Window window = 0;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkExtent2D extent{}, requested{};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> present_ready;  ///< per swapchain image
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd[kFrames]{};
  VkFence fence[kFrames]{};
  VkSemaphore acquired[kFrames]{};
  int frame = 0;
  bool broken = false;

  ~Impl() {
    const VkDevice dev = ctx->device();
    vkDeviceWaitIdle(dev);
    for (int i = 0; i < kFrames; ++i) {
      if (fence[i]) vkDestroyFence(dev, fence[i], nullptr);
      if (acquired[i]) vkDestroySemaphore(dev, acquired[i], nullptr);
    }
    for (VkSemaphore s : present_ready) vkDestroySemaphore(dev, s, nullptr);
    if (pool) vkDestroyCommandPool(dev, pool, nullptr);
    if (swapchain) vkDestroySwapchainKHR(dev, swapchain, nullptr);
    if (surface) vkDestroySurfaceKHR(ctx->instance(), surface, nullptr);
    if (window) XDestroyWindow(display, window);
    if (display) XCloseDisplay(display);
  }
  wifixr::Status open_window(std::uint32_t width, std::uint32_t height);
  wifixr::Status create_swapchain();
  wifixr::Status create_sync();
  wifixr::Status recreate_swapchain();
  void record_blit(VkCommandBuffer c, VkImage eye, std::uint32_t layer, VkExtent2D eye_extent,
                   VkImage dst) const;
};

wifixr::Status SpectatorWindow::Impl::open_window(std::uint32_t width, std::uint32_t height) {
  display = XOpenDisplay(nullptr);
  if (!display) return fail("spectator", "cannot open the X display (is DISPLAY set?)");
  const int screen = DefaultScreen(display);
  window = XCreateSimpleWindow(display, RootWindow(display, screen), 0, 0, width, height, 0,
                               BlackPixel(display, screen), BlackPixel(display, screen));
  XStoreName(display, window, "wifixr spectator");
  XSelectInput(display, window, StructureNotifyMask);
  XMapWindow(display, window);
  XEvent ev;
  XIfEvent(
      display, &ev, [](Display*, XEvent* e, XPointer) -> int { return e->type == MapNotify; }, nullptr);
  VkXlibSurfaceCreateInfoKHR sci{VK_STRUCTURE_TYPE_XLIB_SURFACE_CREATE_INFO_KHR};
  sci.dpy = display;
  sci.window = window;
  if (VkResult r = vkCreateXlibSurfaceKHR(ctx->instance(), &sci, nullptr, &surface); r != VK_SUCCESS)
    return wsi_fail("vkCreateXlibSurfaceKHR", r);
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(ctx->physical_device(), ctx->queue_family(), surface, &supported);
  if (!supported) return fail("spectator", "the walkthrough's queue cannot present to the window");
  return Ok{};
}

wifixr::Status SpectatorWindow::Impl::create_swapchain() {
  const VkPhysicalDevice pd = ctx->physical_device();
  VkSurfaceCapabilitiesKHR caps{};
  vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps);
  std::uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data());
  if (formats.empty()) return fail("spectator", "the window offers no surface format");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const auto& f : formats)
    if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) chosen = f;
  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, nullptr);
  std::vector<VkPresentModeKHR> modes(n);
  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &n, modes.data());
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  for (VkPresentModeKHR m : modes)
    if (m == VK_PRESENT_MODE_MAILBOX_KHR ||
        (m == VK_PRESENT_MODE_IMMEDIATE_KHR && mode == VK_PRESENT_MODE_FIFO_KHR))
      mode = m;
  extent = caps.currentExtent.width == UINT32_MAX ? requested : caps.currentExtent;
  std::uint32_t count = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface;
  ci.minImageCount = count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha =
      (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = mode;
  ci.clipped = VK_TRUE;
  if (VkResult r = vkCreateSwapchainKHR(ctx->device(), &ci, nullptr, &swapchain); r != VK_SUCCESS)
    return wsi_fail("vkCreateSwapchainKHR", r);
  vkGetSwapchainImagesKHR(ctx->device(), swapchain, &n, nullptr);
  images.resize(n);
  vkGetSwapchainImagesKHR(ctx->device(), swapchain, &n, images.data());
  return Ok{};
}

wifixr::Status SpectatorWindow::Impl::create_sync() {
  const VkDevice dev = ctx->device();
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = ctx->queue_family();
  if (VkResult r = vkCreateCommandPool(dev, &pi, nullptr, &pool); r != VK_SUCCESS)
    return wsi_fail("vkCreateCommandPool", r);
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = kFrames;
  vkAllocateCommandBuffers(dev, &ai, cmd);
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (int i = 0; i < kFrames; ++i) {
    vkCreateFence(dev, &fi, nullptr, &fence[i]);
    vkCreateSemaphore(dev, &si, nullptr, &acquired[i]);
  }
  present_ready.resize(images.size());
  for (VkSemaphore& s : present_ready) vkCreateSemaphore(dev, &si, nullptr, &s);
  return Ok{};
}

// After the window was resized: a new swapchain (and its per-image semaphores) at the new size.
wifixr::Status SpectatorWindow::Impl::recreate_swapchain() {
  const VkDevice dev = ctx->device();
  vkDeviceWaitIdle(dev);
  for (VkSemaphore sem : present_ready) vkDestroySemaphore(dev, sem, nullptr);
  present_ready.clear();
  vkDestroySwapchainKHR(dev, swapchain, nullptr);
  swapchain = VK_NULL_HANDLE;
  WIFIXR_TRY(create_swapchain());
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  present_ready.resize(images.size());
  for (VkSemaphore& sem : present_ready) vkCreateSemaphore(dev, &si, nullptr, &sem);
  return Ok{};
}

void SpectatorWindow::Impl::record_blit(VkCommandBuffer c, VkImage eye, std::uint32_t layer,
                                        VkExtent2D eye_extent, VkImage dst) const {
  auto barrier = [&](VkImage image, std::uint32_t base_layer, VkImageLayout from, VkImageLayout to,
                     VkAccessFlags src_access, VkAccessFlags dst_access, VkPipelineStageFlags src_stage,
                     VkPipelineStageFlags dst_stage) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, base_layer, 1};
    b.oldLayout = from;
    b.newLayout = to;
    b.srcAccessMask = src_access;
    b.dstAccessMask = dst_access;
    vkCmdPipelineBarrier(c, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
  };
  barrier(dst, 0, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
          VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  barrier(eye, layer, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
          VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
  blit.srcOffsets[1] = {std::int32_t(eye_extent.width), std::int32_t(eye_extent.height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {std::int32_t(extent.width), std::int32_t(extent.height), 1};
  vkCmdBlitImage(c, eye, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &blit, VK_FILTER_LINEAR);
  barrier(eye, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
          VK_ACCESS_TRANSFER_READ_BIT,
          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT,
          VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT);
  barrier(dst, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
          VK_ACCESS_TRANSFER_WRITE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

SpectatorWindow::SpectatorWindow(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SpectatorWindow::~SpectatorWindow() = default;

Result<std::unique_ptr<SpectatorWindow>> SpectatorWindow::create(render::VulkanContext& ctx,
                                                                 std::uint32_t width, std::uint32_t height) {
  auto impl = std::make_unique<Impl>();
  impl->ctx = &ctx;
  impl->requested = {width, height};
  WIFIXR_TRY(impl->open_window(width, height));
  WIFIXR_TRY(impl->create_swapchain());
  WIFIXR_TRY(impl->create_sync());
  return std::unique_ptr<SpectatorWindow>(new SpectatorWindow(std::move(impl)));
}

wifixr::Status SpectatorWindow::present(VkImage eye, std::uint32_t layer, VkExtent2D eye_extent) {
  Impl& w = *impl_;
  if (w.broken) return Ok{};
  const VkDevice dev = w.ctx->device();
  const int f = w.frame;
  w.frame = (w.frame + 1) % kFrames;
  vkWaitForFences(dev, 1, &w.fence[f], VK_TRUE, UINT64_MAX);
  std::uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(dev, w.swapchain, UINT64_MAX, w.acquired[f], VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {  // resized: a new swapchain, this frame is not mirrored
    if (auto again = w.recreate_swapchain(); !again.ok()) {
      w.broken = true;
      return again;
    }
    return Ok{};
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
    w.broken = true;  // gone: the mirror stops (the walkthrough goes on)
    return wsi_fail("vkAcquireNextImageKHR", r);
  }
  vkResetFences(dev, 1, &w.fence[f]);
  VkCommandBuffer c = w.cmd[f];
  vkResetCommandBuffer(c, 0);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(c, &bi);
  w.record_blit(c, eye, layer, eye_extent, w.images[index]);
  vkEndCommandBuffer(c);
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &w.acquired[f];
  si.pWaitDstStageMask = &wait_stage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &c;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &w.present_ready[index];
  if (r = vkQueueSubmit(w.ctx->queue(), 1, &si, w.fence[f]); r != VK_SUCCESS) {
    w.broken = true;
    return wsi_fail("vkQueueSubmit", r);
  }
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &w.present_ready[index];
  pi.swapchainCount = 1;
  pi.pSwapchains = &w.swapchain;
  pi.pImageIndices = &index;
  r = vkQueuePresentKHR(w.ctx->queue(), &pi);
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR) {
    w.broken = true;
    return wsi_fail("vkQueuePresentKHR", r);
  }
  XFlush(w.display);
  return Ok{};
}

}  // namespace wifixr::app
