// @brief EyeSwapchains: format and stereo choice, creation, acquire/release, projection views.
#include "xr_swapchains.hpp"

#include <algorithm>
#include <iostream>
#include <limits>

#include "frame_budget.hpp"
#include "xr_check.hpp"
#include "xr_vulkan.hpp"

namespace wifixr::app {
namespace {

Result<Swapchain> make_swapchain(XrSession session, render::VulkanContext& ctx, VkFormat format,
                                 VkExtent2D extent, XrSwapchainUsageFlags usage, std::uint32_t layers) {
  Swapchain sc;
  sc.format = format;
  sc.extent = extent;
  sc.layers = layers;
  XrSwapchainCreateInfo ci{XR_TYPE_SWAPCHAIN_CREATE_INFO};
  ci.usageFlags = usage;
  ci.format = format;
  ci.sampleCount = 1;
  ci.width = extent.width;
  ci.height = extent.height;
  ci.faceCount = 1;
  ci.arraySize = layers;
  ci.mipCount = 1;
  XR_TRY(xrCreateSwapchain(session, &ci, sc.handle.receive()));
  std::uint32_t n = 0;
  XR_TRY(xrEnumerateSwapchainImages(sc.handle.get(), 0, &n, nullptr));
  std::vector<XrSwapchainImageVulkan2KHR> images(n, {XR_TYPE_SWAPCHAIN_IMAGE_VULKAN2_KHR});
  XR_TRY(xrEnumerateSwapchainImages(sc.handle.get(), n, &n,
                                    reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())));
  const VkImageAspectFlags aspect =
      format == VK_FORMAT_D32_SFLOAT ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  for (auto& img : images) {
    sc.images.push_back(img.image);
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.image = img.image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;  // what render::RenderTargetRef expects
    vci.format = format;
    vci.subresourceRange = {aspect, 0, 1, 0, layers};
    VkImageView view = VK_NULL_HANDLE;
    XR_VK_TRY(vkCreateImageView(ctx.device(), &vci, nullptr, &view));
    sc.views.emplace_back(ctx.device(), view, vkDestroyImageView);
  }
  return sc;
}

}  // namespace

Result<EyeSwapchains> EyeSwapchains::create(XrSession session, render::VulkanContext& ctx,
                                            const std::vector<XrViewConfigurationView>& views,
                                            StereoPath stereo, bool print_progress) {
  std::uint32_t n = 0;
  XR_TRY(xrEnumerateSwapchainFormats(session, 0, &n, nullptr));
  std::vector<std::int64_t> formats(n);
  XR_TRY(xrEnumerateSwapchainFormats(session, n, &n, formats.data()));
  auto offered = [&](VkFormat f) { return std::find(formats.begin(), formats.end(), f) != formats.end(); };
  EyeSwapchains eyes;
  for (VkFormat f : {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_SRGB})
    if (eyes.color_format_ == VK_FORMAT_UNDEFINED && offered(f)) eyes.color_format_ = f;
  if (eyes.color_format_ == VK_FORMAT_UNDEFINED)
    return xr_fail("the runtime offers no sRGB RGBA/BGRA swapchain format");

  const bool same_size = views.size() == 2 &&
                         views[0].recommendedImageRectWidth == views[1].recommendedImageRectWidth &&
                         views[0].recommendedImageRectHeight == views[1].recommendedImageRectHeight;
  if (stereo == StereoPath::kMultiview && !same_size)
    return xr_fail("multiview stereo needs two views of one size; this runtime's views differ");
  const bool reliable = render::multiview_reliable(ctx);
  eyes.multiview_ =
      stereo == StereoPath::kMultiview || (stereo == StereoPath::kAutomatic && same_size && reliable);
  if (print_progress) {
    std::cout << "Stereo: " << (eyes.multiview_ ? "multiview" : "per-view");
    if (!reliable)
      std::cout << (eyes.multiview_ ? " (this driver mis-renders clipped primitives in multiview passes)"
                                    : " (this driver's multiview is unreliable)");
    std::cout << "\n";
  }
  WIFIXR_TRY(eyes.create_all(session, ctx, views, offered(VK_FORMAT_D32_SFLOAT)));
  return eyes;
}

Status EyeSwapchains::create_all(XrSession session, render::VulkanContext& ctx,
                                 const std::vector<XrViewConfigurationView>& views, bool depth_swapchain) {
  const std::size_t swapchains = multiview_ ? 1 : views.size();
  const std::uint32_t layers = multiview_ ? 2 : 1;
  constexpr XrSwapchainUsageFlags color_usage = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT |
                                                XR_SWAPCHAIN_USAGE_SAMPLED_BIT |
                                                XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT;
  constexpr XrSwapchainUsageFlags depth_usage =
      XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_SAMPLED_BIT;
  for (std::size_t i = 0; i < swapchains; ++i) {
    const VkExtent2D extent{views[i].recommendedImageRectWidth, views[i].recommendedImageRectHeight};
    auto color = make_swapchain(session, ctx, color_format_, extent, color_usage, layers);
    WIFIXR_TRY(color);
    color_.push_back(std::move(color).value());
    if (depth_swapchain) {
      auto depth = make_swapchain(session, ctx, VK_FORMAT_D32_SFLOAT, extent, depth_usage, layers);
      WIFIXR_TRY(depth);
      depth_.push_back(std::move(depth).value());
    } else {
      render::ImageDesc d;
      d.extent = extent;
      d.format = VK_FORMAT_D32_SFLOAT;
      d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
      d.layers = layers;
      d.array_view = true;
      own_depth_.emplace_back(ctx, d);
    }
  }
  color_index_.assign(swapchains, 0);
  depth_index_.assign(swapchains, 0);
  return Ok{};
}

Status EyeSwapchains::acquire() {
  XrSwapchainImageWaitInfo wait{XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO};
  wait.timeout = XR_INFINITE_DURATION;
  for (std::size_t s = 0; s < color_.size(); ++s) {
    XR_TRY(xrAcquireSwapchainImage(color_[s].handle.get(), nullptr, &color_index_[s]));
    XR_TRY(xrWaitSwapchainImage(color_[s].handle.get(), &wait));
    if (!depth_.empty()) {
      XR_TRY(xrAcquireSwapchainImage(depth_[s].handle.get(), nullptr, &depth_index_[s]));
      XR_TRY(xrWaitSwapchainImage(depth_[s].handle.get(), &wait));
    }
  }
  return Ok{};
}

render::RenderTargetRef EyeSwapchains::target(std::size_t s, float render_scale) const {
  render::RenderTargetRef target;
  target.color = color_[s].images[color_index_[s]];
  target.color_view = color_[s].views[color_index_[s]].get();
  target.color_format = color_format_;
  if (!depth_.empty()) {
    target.depth = depth_[s].images[depth_index_[s]];
    target.depth_view = depth_[s].views[depth_index_[s]].get();
  } else {
    target.depth = own_depth_[s].get();
    target.depth_view = own_depth_[s].view();
  }
  target.extent = scaled_extent(color_[s].extent, render_scale);
  target.image_extent = color_[s].extent;
  target.layers = color_[s].layers;
  return target;
}

void EyeSwapchains::hand_back_depth(VkCommandBuffer cmd, const render::RenderTargetRef& target) const {
  if (depth_.empty()) return;
  // OpenXR hands depth swapchain images back in DEPTH_STENCIL_ATTACHMENT_OPTIMAL.
  render::transition_image(
      cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
      VK_ACCESS_2_MEMORY_READ_BIT, 1, target.layers);
}

Status EyeSwapchains::release() {
  XrSwapchainImageReleaseInfo ri{XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO};
  for (std::size_t s = 0; s < color_.size(); ++s) {
    XR_TRY(xrReleaseSwapchainImage(color_[s].handle.get(), &ri));
    if (!depth_.empty()) XR_TRY(xrReleaseSwapchainImage(depth_[s].handle.get(), &ri));
  }
  return Ok{};
}

void EyeSwapchains::projection_views(const std::vector<XrView>& views, float render_scale, bool depth_layer,
                                     float near_m, std::vector<XrCompositionLayerProjectionView>& proj_views,
                                     std::vector<XrCompositionLayerDepthInfoKHR>& depth_infos) const {
  const std::size_t n = views.size();
  proj_views.assign(n, {XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW});
  depth_infos.assign(n, {XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR});
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = multiview_ ? 0 : i;
    const auto layer = static_cast<std::uint32_t>(multiview_ ? i : 0);
    auto& pv = proj_views[i];
    pv.pose = views[i].pose;
    pv.fov = views[i].fov;
    pv.subImage.swapchain = color_[s].handle.get();
    pv.subImage.imageArrayIndex = layer;
    // The part the passes drew (the render area from the top-left corner), not the whole image.
    const VkExtent2D drawn = scaled_extent(color_[s].extent, render_scale);
    pv.subImage.imageRect = {{0, 0}, {std::int32_t(drawn.width), std::int32_t(drawn.height)}};
    if (depth_layer && !depth_.empty()) {
      auto& di = depth_infos[i];
      di.subImage.swapchain = depth_[s].handle.get();
      di.subImage.imageArrayIndex = layer;
      di.subImage.imageRect = pv.subImage.imageRect;
      di.minDepth = 0.0f;
      di.maxDepth = 1.0f;
      di.nearZ = std::numeric_limits<float>::infinity();
      di.farZ = near_m;
      pv.next = &di;
    }
  }
}

}  // namespace wifixr::app
