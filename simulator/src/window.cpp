// @brief Desktop window: X11 window + Vulkan swapchain on the application's device, keyboard/mouse.
// X11 headers first: vk_fns.hpp (through window.hpp) undefines Xlib's macro names afterwards.
// clang-format off
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include "window.hpp"
#include "window_screenshot.hpp"
// clang-format on

#include <algorithm>
#include <ctime>
#include <iostream>
#include <memory>
#include <set>
#include <utility>
#include <vector>

namespace wifixr::sim {

struct DesktopWindow::Impl {
  const VkFns* vk = nullptr;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  WindowEyes eyes_shown = WindowEyes::kBoth;
  Display* display = nullptr;
  Window window = 0;
  Atom wm_delete = 0;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> present_ready;  // per swapchain image
  VkCommandPool pool = VK_NULL_HANDLE;
  static constexpr int kFrames = 2;
  VkCommandBuffer cmd[kFrames]{};
  VkFence fence[kFrames]{};
  VkSemaphore acquired[kFrames]{};
  int frame = 0;
  // Input.
  std::set<KeySym> held;
  bool dragging = false;
  int last_x = 0, last_y = 0;
  float dx = 0, dy = 0;
  bool cycle = false, quit = false;
  // F12 screenshots.
  bool screenshot_wanted = false, can_screenshot = false;
  std::string screenshot_dir;
  std::unique_ptr<WindowScreenshot> screenshot;

  bool create_swapchain(std::string& error);
  /// After an F12 press: records the copy of `dst` (left TRANSFER_SRC_OPTIMAL); true if recorded.
  bool record_screenshot(VkCommandBuffer c, VkImage dst) {
    const bool wanted = std::exchange(screenshot_wanted, false);
    if (!wanted || !can_screenshot) return false;
    std::string error;
    if (screenshot->record(c, dst, format, extent, error)) return true;
    std::cerr << "wifixr simulator: screenshot: " << error << std::endl;
    return false;
  }
  /// Waits for frame slot `f`'s commands, then writes the recorded screenshot.
  void write_screenshot(int f, const XrPosef& head_stage) {
    vk->vkWaitForFences(vk->device, 1, &fence[f], VK_TRUE, UINT64_MAX);
    const std::string path = screenshot_dir + "/" + window_screenshot_name(std::time(nullptr), head_stage);
    std::string error;
    if (screenshot->write(path, error))
      std::cerr << "wifixr simulator: screenshot " << path << std::endl;
    else
      std::cerr << "wifixr simulator: screenshot: " << error << std::endl;
  }
  void destroy_swapchain();
  ~Impl();
};

DesktopWindow::DesktopWindow(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DesktopWindow::~DesktopWindow() = default;

DesktopWindow::Impl::~Impl() {
  if (vk && vk->device) {
    if (queue) vk->vkQueueWaitIdle(queue);
    for (int i = 0; i < kFrames; ++i) {
      if (fence[i]) vk->vkDestroyFence(vk->device, fence[i], nullptr);
      if (acquired[i]) vk->vkDestroySemaphore(vk->device, acquired[i], nullptr);
    }
    if (pool) vk->vkDestroyCommandPool(vk->device, pool, nullptr);
    destroy_swapchain();
    if (surface) vk->vkDestroySurfaceKHR(vk->instance, surface, nullptr);
  }
  if (display) {
    if (window) XDestroyWindow(display, window);
    XCloseDisplay(display);
  }
}

void DesktopWindow::Impl::destroy_swapchain() {
  for (VkSemaphore s : present_ready) vk->vkDestroySemaphore(vk->device, s, nullptr);
  present_ready.clear();
  if (swapchain) vk->vkDestroySwapchainKHR(vk->device, swapchain, nullptr);
  swapchain = VK_NULL_HANDLE;
  images.clear();
}

bool DesktopWindow::Impl::create_swapchain(std::string& error) {
  VkSurfaceCapabilitiesKHR caps{};
  if (vk->vkGetPhysicalDeviceSurfaceCapabilitiesKHR(vk->physical_device, surface, &caps) != VK_SUCCESS) {
    error = "cannot query the surface";
    return false;
  }
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    error = "the surface does not accept transfer writes";
    return false;
  }
  uint32_t n = 0;
  vk->vkGetPhysicalDeviceSurfaceFormatsKHR(vk->physical_device, surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vk->vkGetPhysicalDeviceSurfaceFormatsKHR(vk->physical_device, surface, &n, formats.data());
  if (formats.empty()) {
    error = "the surface offers no formats";
    return false;
  }
  VkSurfaceFormatKHR chosen = formats[0];
  for (const auto& f : formats)
    if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) {
      chosen = f;
      break;
    }
  uint32_t pm_n = 0;
  vk->vkGetPhysicalDeviceSurfacePresentModesKHR(vk->physical_device, surface, &pm_n, nullptr);
  std::vector<VkPresentModeKHR> modes(pm_n);
  vk->vkGetPhysicalDeviceSurfacePresentModesKHR(vk->physical_device, surface, &pm_n, modes.data());
  // The runtime paces frames itself; don't let presentation add its own wait.
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  for (VkPresentModeKHR m : modes)
    if (m == VK_PRESENT_MODE_MAILBOX_KHR ||
        (m == VK_PRESENT_MODE_IMMEDIATE_KHR && mode == VK_PRESENT_MODE_FIFO_KHR))
      mode = m;
  extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    XWindowAttributes attrs{};
    XGetWindowAttributes(display, window, &attrs);
    extent = {uint32_t(attrs.width), uint32_t(attrs.height)};
  }
  uint32_t count = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount) count = std::min(count, caps.maxImageCount);
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface;
  ci.minImageCount = count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  can_screenshot = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | (can_screenshot ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha =
      (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = mode;
  ci.clipped = VK_TRUE;
  if (vk->vkCreateSwapchainKHR(vk->device, &ci, nullptr, &swapchain) != VK_SUCCESS) {
    error = "vkCreateSwapchainKHR failed";
    return false;
  }
  format = chosen.format;
  uint32_t img_n = 0;
  vk->vkGetSwapchainImagesKHR(vk->device, swapchain, &img_n, nullptr);
  images.resize(img_n);
  vk->vkGetSwapchainImagesKHR(vk->device, swapchain, &img_n, images.data());
  present_ready.resize(img_n);
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (auto& s : present_ready) vk->vkCreateSemaphore(vk->device, &si, nullptr, &s);
  return true;
}

std::unique_ptr<DesktopWindow> DesktopWindow::create(const VkFns& vk, VkQueue queue, uint32_t queue_family,
                                                     const SimConfig& config, std::string& error) {
  auto impl = std::make_unique<Impl>();
  impl->vk = &vk;
  impl->queue = queue;
  impl->queue_family = queue_family;
  impl->eyes_shown = config.window_eyes;
  impl->screenshot_dir = config.screenshot_dir.empty() ? "." : config.screenshot_dir;
  impl->screenshot = std::make_unique<WindowScreenshot>(vk);
  impl->display = XOpenDisplay(nullptr);
  if (!impl->display) {
    error = "cannot open the X display (is DISPLAY set?)";
    return nullptr;
  }
  Display* d = impl->display;
  int screen = DefaultScreen(d);
  impl->window =
      XCreateSimpleWindow(d, RootWindow(d, screen), 0, 0, config.window_width_px, config.window_height_px, 0,
                          BlackPixel(d, screen), BlackPixel(d, screen));
  XStoreName(d, impl->window, "wifixr simulator");
  XSelectInput(d, impl->window,
               KeyPressMask | KeyReleaseMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask |
                   StructureNotifyMask);
  impl->wm_delete = XInternAtom(d, "WM_DELETE_WINDOW", 0);
  XSetWMProtocols(d, impl->window, &impl->wm_delete, 1);
  XMapWindow(d, impl->window);
  XEvent ev;
  XIfEvent(
      d, &ev, [](Display*, XEvent* e, XPointer) -> int { return e->type == MapNotify; }, nullptr);

  VkXlibSurfaceCreateInfoKHR sci{VK_STRUCTURE_TYPE_XLIB_SURFACE_CREATE_INFO_KHR};
  sci.dpy = d;
  sci.window = impl->window;
  if (vk.vkCreateXlibSurfaceKHR(vk.instance, &sci, nullptr, &impl->surface) != VK_SUCCESS) {
    error = "vkCreateXlibSurfaceKHR failed";
    return nullptr;
  }
  VkBool32 supported = VK_FALSE;
  vk.vkGetPhysicalDeviceSurfaceSupportKHR(vk.physical_device, queue_family, impl->surface, &supported);
  if (!supported) {
    error = "the application's queue family cannot present to the window";
    return nullptr;
  }
  if (!impl->create_swapchain(error)) return nullptr;
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = queue_family;
  if (vk.vkCreateCommandPool(vk.device, &pi, nullptr, &impl->pool) != VK_SUCCESS) {
    error = "vkCreateCommandPool failed";
    return nullptr;
  }
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = impl->pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = Impl::kFrames;
  vk.vkAllocateCommandBuffers(vk.device, &ai, impl->cmd);
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (int i = 0; i < Impl::kFrames; ++i) {
    vk.vkCreateFence(vk.device, &fi, nullptr, &impl->fence[i]);
    vk.vkCreateSemaphore(vk.device, &si, nullptr, &impl->acquired[i]);
  }
  return std::unique_ptr<DesktopWindow>(new DesktopWindow(std::move(impl)));
}

WindowInput DesktopWindow::poll() {
  Impl& w = *impl_;
  // A round trip first: every event the server queued for us before now is then in our queue,
  // so input sent just before a frame is applied in that frame (deterministic scripted tests).
  XSync(w.display, 0);
  while (XPending(w.display)) {
    XEvent ev;
    XNextEvent(w.display, &ev);
    switch (ev.type) {
      case KeyPress:
      case KeyRelease: {
        KeySym k = XLookupKeysym(&ev.xkey, 0);
        if (ev.type == KeyPress) {
          w.held.insert(k);
          if (k == XK_Tab) w.cycle = true;
          if (k == XK_Escape) w.quit = true;
          if (k == XK_F12) w.screenshot_wanted = true;
        } else {
          w.held.erase(k);
        }
        break;
      }
      case ButtonPress:
        if (ev.xbutton.button == Button1) {
          w.dragging = true;
          w.last_x = ev.xbutton.x;
          w.last_y = ev.xbutton.y;
        }
        break;
      case ButtonRelease:
        if (ev.xbutton.button == Button1) w.dragging = false;
        break;
      case MotionNotify:
        if (w.dragging) {
          w.dx += float(ev.xmotion.x - w.last_x);
          w.dy += float(ev.xmotion.y - w.last_y);
        }
        w.last_x = ev.xmotion.x;
        w.last_y = ev.xmotion.y;
        break;
      case ClientMessage:
        if (Atom(ev.xclient.data.l[0]) == w.wm_delete) w.quit = true;
        break;
      default:
        break;
    }
  }
  auto down = [&](KeySym k) { return w.held.count(k) != 0; };
  auto axis = [&](KeySym neg, KeySym pos) { return float(down(pos)) - float(down(neg)); };
  WindowInput in;
  in.move_right = axis(XK_a, XK_d);
  in.move_up = axis(XK_q, XK_e);
  in.move_back = axis(XK_w, XK_s);
  in.mouse_dx = w.dx;
  in.mouse_dy = w.dy;
  in.cycle_mouse_target = w.cycle;
  in.quit = w.quit;
  HandInput& l = in.hands[0];
  l.trigger = down(XK_f) ? 1.0f : 0.0f;
  l.select = down(XK_f);
  l.squeeze = down(XK_g) ? 1.0f : 0.0f;
  l.menu = down(XK_r);
  l.x = down(XK_x);
  l.y = down(XK_c);
  l.stick = {axis(XK_j, XK_l), axis(XK_k, XK_i)};
  HandInput& r = in.hands[1];
  r.trigger = down(XK_space) ? 1.0f : 0.0f;
  r.select = down(XK_space);
  r.squeeze = down(XK_h) ? 1.0f : 0.0f;
  r.a = down(XK_b);
  r.b = down(XK_n);
  r.stick = {axis(XK_Left, XK_Right), axis(XK_Down, XK_Up)};
  w.dx = w.dy = 0;
  w.cycle = false;
  return in;
}

void DesktopWindow::wait_idle() {
  Impl& w = *impl_;
  w.vk->vkWaitForFences(w.vk->device, Impl::kFrames, w.fence, VK_TRUE, UINT64_MAX);
}

bool DesktopWindow::present(const std::array<EyeImage, 2>& eyes, const XrPosef& head_stage,
                            std::string& error) {
  Impl& w = *impl_;
  const VkFns& vk = *w.vk;
  const int f = w.frame;
  w.frame = (w.frame + 1) % Impl::kFrames;
  vk.vkWaitForFences(vk.device, 1, &w.fence[f], VK_TRUE, UINT64_MAX);
  uint32_t index = 0;
  VkResult r =
      vk.vkAcquireNextImageKHR(vk.device, w.swapchain, UINT64_MAX, w.acquired[f], VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    vk.vkQueueWaitIdle(w.queue);
    w.destroy_swapchain();
    return w.create_swapchain(error);  // this frame is skipped
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
    error = "vkAcquireNextImageKHR failed";
    return false;
  }
  vk.vkResetFences(vk.device, 1, &w.fence[f]);
  VkCommandBuffer cmd = w.cmd[f];
  vk.vkResetCommandBuffer(cmd, 0);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk.vkBeginCommandBuffer(cmd, &bi);
  VkImage dst = w.images[index];
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  b.image = dst;
  b.srcAccessMask = 0;
  b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                          0, nullptr, 1, &b);
  VkClearColorValue black{};
  black.float32[3] = 1.0f;
  VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vk.vkCmdClearColorImage(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
  VkMemoryBarrier clear_done{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  clear_done.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  clear_done.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1,
                          &clear_done, 0, nullptr, 0, nullptr);
  const int32_t W = int32_t(w.extent.width), H = int32_t(w.extent.height);
  for (int e = 0; e < 2; ++e) {
    const EyeImage& eye = eyes[e];
    if (!eye.image) continue;
    int32_t x0 = 0, x1 = W;
    if (w.eyes_shown == WindowEyes::kBoth) {
      x0 = e == 0 ? 0 : W / 2;
      x1 = e == 0 ? W / 2 : W;
    } else if ((w.eyes_shown == WindowEyes::kLeft) != (e == 0)) {
      continue;
    }
    VkImageMemoryBarrier src{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    src.srcQueueFamilyIndex = src.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    src.image = eye.image;
    src.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, eye.array_layer, 1};
    src.srcAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    src.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    src.oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    src.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                            nullptr, 0, nullptr, 1, &src);
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, eye.array_layer, 1};
    blit.srcOffsets[0] = {eye.x, eye.y, 0};
    blit.srcOffsets[1] = {eye.x + eye.width, eye.y + eye.height, 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    blit.dstOffsets[0] = {x0, 0, 0};
    blit.dstOffsets[1] = {x1, H, 1};
    VkFormatProperties fp{};
    vk.vkGetPhysicalDeviceFormatProperties(vk.physical_device, eye.format, &fp);
    VkFilter filter = (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT)
                          ? VK_FILTER_LINEAR
                          : VK_FILTER_NEAREST;
    vk.vkCmdBlitImage(cmd, eye.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, filter);
    VkImageMemoryBarrier back = src;
    back.srcAccessMask = 0;
    back.dstAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    back.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    back.newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0,
                            nullptr, 0, nullptr, 1, &back);
  }
  const bool shot = w.record_screenshot(cmd, dst);
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = 0;
  b.oldLayout = shot ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  b.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0,
                          nullptr, 0, nullptr, 1, &b);
  vk.vkEndCommandBuffer(cmd);
  VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.waitSemaphoreCount = 1;
  si.pWaitSemaphores = &w.acquired[f];
  si.pWaitDstStageMask = &wait_stage;
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  si.signalSemaphoreCount = 1;
  si.pSignalSemaphores = &w.present_ready[index];
  if (vk.vkQueueSubmit(w.queue, 1, &si, w.fence[f]) != VK_SUCCESS) {
    error = "vkQueueSubmit failed";
    return false;
  }
  if (shot) w.write_screenshot(f, head_stage);
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &w.present_ready[index];
  pi.swapchainCount = 1;
  pi.pSwapchains = &w.swapchain;
  pi.pImageIndices = &index;
  r = vk.vkQueuePresentKHR(w.queue, &pi);
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR) {
    error = "vkQueuePresentKHR failed";
    return false;
  }
  XFlush(w.display);
  return true;
}

}  // namespace wifixr::sim
