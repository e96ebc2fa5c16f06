// @brief SpectatorWindow: X11 window, Vulkan swapchain, the left eye's blit and present.
// clang-format off
#include "spectator_window.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "render/gpu_resources.hpp"
#include "render/vk_check.hpp"
#include "xr_vulkan.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>
#include <vulkan/vulkan_xlib.h>
// clang-format on
// Xlib's macros that collide with wifixr's names.
#undef Status
#undef Bool
#undef None

namespace wifixr::app {

bool spectator_wanted(SpectatorMode mode, const char* display, const std::string& runtime_name) {
  if (mode == SpectatorMode::kOff) return false;
  if (mode == SpectatorMode::kMirror) return true;
  const bool has_display = display && *display;
  return has_display && runtime_name.find("wifixr simulator") == std::string::npos;
}

PixelRect letterbox(std::uint32_t source_width, std::uint32_t source_height, std::uint32_t window_width,
                    std::uint32_t window_height) {
  if (!source_width || !source_height || !window_width || !window_height) return {};
  // Scale to the narrower fit; integer maths so 1:1 stays exactly 1:1.
  const std::uint64_t by_width = std::uint64_t(window_width) * source_height;
  const std::uint64_t by_height = std::uint64_t(window_height) * source_width;
  PixelRect r;
  if (by_width <= by_height) {
    r.width = window_width;
    r.height = std::max<std::uint32_t>(1, std::uint32_t(by_width / source_width));
  } else {
    r.height = window_height;
    r.width = std::max<std::uint32_t>(1, std::uint32_t(by_height / source_height));
  }
  r.x = std::int32_t((window_width - r.width) / 2);
  r.y = std::int32_t((window_height - r.height) / 2);
  return r;
}

PixelRect spectator_window_size(std::uint32_t eye_width, std::uint32_t eye_height) {
  const PixelRect fit =
      letterbox(eye_width, eye_height, std::min(eye_width, 1280u), std::min(eye_height, 960u));
  return {0, 0, fit.width, fit.height};
}

struct SpectatorWindow::Impl {
  render::VulkanContext* ctx = nullptr;
  VkDevice device = VK_NULL_HANDLE;
  Display* display = nullptr;
  Window window = 0;
  Atom wm_delete = 0;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkExtent2D extent{};
  std::vector<VkImage> images;
  std::vector<VkSemaphore> ready;     ///< per swapchain image: the frame's blit is done
  std::vector<VkSemaphore> acquired;  ///< per frame slot: the image may be written
  std::uint32_t image = 0, slot = 0;
  bool rebuild = false, is_open = true, screenshot = false;
  std::uint64_t presented = 0;
  std::string message;

  ~Impl();
  bool create_swapchain();
  void destroy_swapchain();
  void close(std::string why);
  void drain_events();
};

namespace {

VkSurfaceFormatKHR choose_format(VkPhysicalDevice physical, VkSurfaceKHR surface) {
  std::uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, formats.data());
  if (formats.empty()) return {VK_FORMAT_UNDEFINED, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
  // An sRGB format: the blit from the sRGB eye then keeps the encoded values.
  for (const auto& f : formats)
    if (f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) return f;
  return formats[0];
}

VkPresentModeKHR choose_present_mode(VkPhysicalDevice physical, VkSurfaceKHR surface) {
  std::uint32_t n = 0;
  vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &n, nullptr);
  std::vector<VkPresentModeKHR> modes(n);
  vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &n, modes.data());
  // The headset's runtime paces the frame loop; the mirror must not add a wait of its own.
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  return VK_PRESENT_MODE_FIFO_KHR;
}

VkSemaphore make_semaphore(VkDevice device) {
  VkSemaphoreCreateInfo ci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device, &ci, nullptr, &s));
  return s;
}

// One colour layer's transition (the eye's layer in a multiview image, or the window's image).
void image_barrier(VkCommandBuffer cmd, VkImage image, std::uint32_t layer, VkImageLayout from,
                   VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  render::transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, from, to, src_stage, src_access, dst_stage,
                           dst_access, 1, 1, layer);
}

}  // namespace

SpectatorWindow::Impl::~Impl() {
  if (device) {
    vkDeviceWaitIdle(device);
    destroy_swapchain();
    for (VkSemaphore s : acquired) vkDestroySemaphore(device, s, nullptr);
    if (surface) vkDestroySurfaceKHR(ctx->instance(), surface, nullptr);
  }
  if (display) {
    if (window) XDestroyWindow(display, window);
    XCloseDisplay(display);
  }
}

void SpectatorWindow::Impl::destroy_swapchain() {
  for (VkSemaphore s : ready) vkDestroySemaphore(device, s, nullptr);
  ready.clear();
  images.clear();
  if (swapchain) vkDestroySwapchainKHR(device, swapchain, nullptr);
  swapchain = VK_NULL_HANDLE;
}

void SpectatorWindow::Impl::close(std::string why) {
  if (!is_open) return;
  is_open = false;
  message = std::move(why);
}

bool SpectatorWindow::Impl::create_swapchain() {
  VkSurfaceCapabilitiesKHR caps{};
  if (vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx->physical_device(), surface, &caps) != VK_SUCCESS) {
    close("the surface cannot be queried");
    return false;
  }
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    close("the surface does not take transfer writes");
    return false;
  }
  extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    XWindowAttributes attrs{};
    XGetWindowAttributes(display, window, &attrs);
    extent = {std::uint32_t(attrs.width), std::uint32_t(attrs.height)};
  }
  if (!extent.width || !extent.height) return false;  // minimised: try again next frame
  const VkSurfaceFormatKHR chosen = choose_format(ctx->physical_device(), surface);
  if (chosen.format == VK_FORMAT_UNDEFINED) {
    close("the surface offers no formats");
    return false;
  }
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = surface;
  ci.minImageCount = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount) ci.minImageCount = std::min(ci.minImageCount, caps.maxImageCount);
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
  ci.presentMode = choose_present_mode(ctx->physical_device(), surface);
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = swapchain;
  VkSwapchainKHR made = VK_NULL_HANDLE;
  const VkResult r = vkCreateSwapchainKHR(device, &ci, nullptr, &made);
  vkDeviceWaitIdle(device);  // the old swapchain's images may still be read by a present
  destroy_swapchain();
  if (r != VK_SUCCESS) {
    close("vkCreateSwapchainKHR failed: " + render::vk_result_name(r));
    return false;
  }
  swapchain = made;
  std::uint32_t n = 0;
  vkGetSwapchainImagesKHR(device, swapchain, &n, nullptr);
  images.resize(n);
  vkGetSwapchainImagesKHR(device, swapchain, &n, images.data());
  for (std::uint32_t i = 0; i < n; ++i) ready.push_back(make_semaphore(device));
  rebuild = false;
  return true;
}

void SpectatorWindow::Impl::drain_events() {
  while (XPending(display)) {
    XEvent ev;
    XNextEvent(display, &ev);
    if (ev.type == ClientMessage && Atom(ev.xclient.data.l[0]) == wm_delete)
      close("closed by the user; the session goes on");
    else if (ev.type == KeyPress && XLookupKeysym(&ev.xkey, 0) == XK_F12)
      screenshot = true;
    else if (ev.type == ConfigureNotify && (std::uint32_t(ev.xconfigure.width) != extent.width ||
                                            std::uint32_t(ev.xconfigure.height) != extent.height))
      rebuild = true;
  }
}

SpectatorWindow::SpectatorWindow(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SpectatorWindow::~SpectatorWindow() = default;

Result<std::unique_ptr<SpectatorWindow>> SpectatorWindow::open(render::VulkanContext& ctx,
                                                               std::uint32_t eye_width,
                                                               std::uint32_t eye_height,
                                                               std::uint32_t frames_in_flight) {
  auto impl = std::make_unique<Impl>();
  impl->ctx = &ctx;
  impl->display = XOpenDisplay(nullptr);
  if (!impl->display) return fail("spectator window", "cannot open the X display (is DISPLAY set?)");
  Display* d = impl->display;
  const int screen = DefaultScreen(d);
  const PixelRect size = spectator_window_size(eye_width, eye_height);
  impl->window =
      XCreateSimpleWindow(d, RootWindow(d, screen), 0, 0, std::max(1u, size.width), std::max(1u, size.height),
                          0, BlackPixel(d, screen), BlackPixel(d, screen));
  XStoreName(d, impl->window, "wifixr spectator");
  XSelectInput(d, impl->window, StructureNotifyMask | KeyPressMask);
  impl->wm_delete = XInternAtom(d, "WM_DELETE_WINDOW", 0);
  XSetWMProtocols(d, impl->window, &impl->wm_delete, 1);
  XMapWindow(d, impl->window);
  XEvent ev;
  XIfEvent(
      d, &ev, [](Display*, XEvent* e, XPointer) -> int { return e->type == MapNotify; }, nullptr);

  VkXlibSurfaceCreateInfoKHR sci{VK_STRUCTURE_TYPE_XLIB_SURFACE_CREATE_INFO_KHR};
  sci.dpy = d;
  sci.window = impl->window;
  if (const VkResult r = vkCreateXlibSurfaceKHR(ctx.instance(), &sci, nullptr, &impl->surface);
      r != VK_SUCCESS)
    return fail("spectator window", "vkCreateXlibSurfaceKHR failed: " + render::vk_result_name(r));
  impl->device = ctx.device();  // from here on the destructor releases Vulkan objects
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(), impl->surface, &supported);
  if (!supported) return fail("spectator window", "the session's queue family cannot present to the window");
  for (std::uint32_t i = 0; i < frames_in_flight; ++i) impl->acquired.push_back(make_semaphore(impl->device));
  if (!impl->create_swapchain())
    return fail("spectator window", impl->message.empty() ? "no swapchain" : impl->message);
  return std::unique_ptr<SpectatorWindow>(new SpectatorWindow(std::move(impl)));
}

bool SpectatorWindow::begin_frame(std::uint32_t slot) {
  Impl& w = *impl_;
  if (!w.is_open) return false;
  w.drain_events();
  if (!w.is_open) return false;
  if ((w.rebuild || !w.swapchain) && !w.create_swapchain()) return false;
  w.slot = slot % std::uint32_t(w.acquired.size());
  const VkResult r =
      vkAcquireNextImageKHR(w.device, w.swapchain, UINT64_MAX, w.acquired[w.slot], VK_NULL_HANDLE, &w.image);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    w.rebuild = true;
    return false;
  }
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
    w.close("vkAcquireNextImageKHR failed: " + render::vk_result_name(r));
    return false;
  }
  if (r == VK_SUBOPTIMAL_KHR) w.rebuild = true;  // draw this one, rebuild before the next
  return true;
}

void SpectatorWindow::record_mirror(VkCommandBuffer cmd, VkImage eye, std::uint32_t layer,
                                    std::uint32_t width, std::uint32_t height) {
  Impl& w = *impl_;
  const VkImage dst = w.images[w.image];
  image_barrier(cmd, dst, 0, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT);
  image_barrier(cmd, eye, layer, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT);
  const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
  const VkImageSubresourceRange whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &whole);
  image_barrier(cmd, dst, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const PixelRect to = letterbox(width, height, w.extent.width, w.extent.height);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
  blit.srcOffsets[1] = {std::int32_t(width), std::int32_t(height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[0] = {to.x, to.y, 0};
  blit.dstOffsets[1] = {to.x + std::int32_t(to.width), to.y + std::int32_t(to.height), 1};
  const bool same_size = to.width == width && to.height == height;
  vkCmdBlitImage(cmd, eye, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &blit, same_size ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
  image_barrier(cmd, eye, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  image_barrier(cmd, dst, 0, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE,
                VK_ACCESS_2_NONE);
}

VkSemaphoreSubmitInfo SpectatorWindow::wait_info() const {
  VkSemaphoreSubmitInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  s.semaphore = impl_->acquired[impl_->slot];
  s.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  return s;
}

VkSemaphoreSubmitInfo SpectatorWindow::signal_info() const {
  VkSemaphoreSubmitInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  s.semaphore = impl_->ready[impl_->image];
  s.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  return s;
}

void SpectatorWindow::present() {
  Impl& w = *impl_;
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &w.ready[w.image];
  pi.swapchainCount = 1;
  pi.pSwapchains = &w.swapchain;
  pi.pImageIndices = &w.image;
  const VkResult r = vkQueuePresentKHR(w.ctx->queue(), &pi);
  if (r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR) ++w.presented;
  if (r == VK_SUBOPTIMAL_KHR || r == VK_ERROR_OUT_OF_DATE_KHR)
    w.rebuild = true;
  else if (r != VK_SUCCESS)
    w.close("vkQueuePresentKHR failed: " + render::vk_result_name(r));
}

bool SpectatorWindow::is_open() const {
  return impl_->is_open;
}
bool SpectatorWindow::take_screenshot_request() {
  return std::exchange(impl_->screenshot, false);
}
const std::string& SpectatorWindow::message() const {
  return impl_->message;
}
std::uint64_t SpectatorWindow::frames_presented() const {
  return impl_->presented;
}
std::uint64_t SpectatorWindow::native_window() const {
  return std::uint64_t(impl_->window);
}

}  // namespace wifixr::app
