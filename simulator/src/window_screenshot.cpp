// @brief The window's screenshot: swapchain image → host buffer → PNG.
#include "window_screenshot.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "capture.hpp"

namespace wifixr::sim {

std::string window_screenshot_name(std::time_t when, const XrPosef& head) {
  std::tm tm{};
  localtime_r(&when, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y%m%d-%H%M%S", &tm);
  // Yaw of the head's forward (−z) about +y: atan2 of its horizontal part.
  const XrQuaternionf& q = head.orientation;
  const float fx = -2.0f * (q.x * q.z + q.w * q.y), fz = -(1.0f - 2.0f * (q.x * q.x + q.y * q.y));
  double yaw = std::atan2(-fx, -fz) * 180.0 / M_PI;
  if (yaw < 0.0) yaw += 360.0;
  char name[160];
  std::snprintf(name, sizeof name, "wifixr-sim-%s-x%.1fy%.1fz%.1f-yaw%d.png", date, head.position.x,
                head.position.y, head.position.z, int(std::lround(yaw)) % 360);
  return name;
}

WindowScreenshot::~WindowScreenshot() {
  destroy_host_buffer(vk_, buffer_);
}

bool WindowScreenshot::record(VkCommandBuffer cmd, VkImage image, VkFormat format, VkExtent2D extent,
                              std::string& error) {
  format_ = format;
  extent_ = extent;
  if (!create_host_buffer(vk_, VkDeviceSize(extent.width) * extent.height * 4, "the screenshot", buffer_,
                          error))
    return false;

  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  b.image = image;
  b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  vk_.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                           0, nullptr, 1, &b);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {extent.width, extent.height, 1};
  vk_.vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.buffer, 1, &copy);
  VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vk_.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0,
                           nullptr, 0, nullptr);
  return true;
}

bool WindowScreenshot::write(const std::string& path, std::string& error) {
  if (!buffer_.mapped) {
    error = "no screenshot was recorded";
    return false;
  }
  invalidate_host_buffer(vk_, buffer_);
  const bool srgb = format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_R8G8B8A8_SRGB;
  const std::vector<unsigned char> rgb =
      rgb_from_texels(static_cast<const unsigned char*>(buffer_.mapped),
                      std::size_t(extent_.width) * extent_.height, format_);
  destroy_host_buffer(vk_, buffer_);
  if (!write_rgb_png(path, rgb, extent_.width, extent_.height, srgb, 1)) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace wifixr::sim
