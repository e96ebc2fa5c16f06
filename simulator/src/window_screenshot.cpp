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
  release();
}

void WindowScreenshot::release() {
  if (buffer_) vk_.vkDestroyBuffer(vk_.device, buffer_, nullptr);
  if (memory_) vk_.vkFreeMemory(vk_.device, memory_, nullptr);
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

bool WindowScreenshot::record(VkCommandBuffer cmd, VkImage image, VkFormat format, VkExtent2D extent,
                              std::string& error) {
  release();
  format_ = format;
  extent_ = extent;
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = VkDeviceSize(extent.width) * extent.height * 4;
  bi.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkMemoryRequirements req{};
  uint32_t type = UINT32_MAX;
  if (vk_.vkCreateBuffer(vk_.device, &bi, nullptr, &buffer_) == VK_SUCCESS) {
    vk_.vkGetBufferMemoryRequirements(vk_.device, buffer_, &req);
    type = find_memory_type(vk_, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
  }
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  if (!buffer_ || type == UINT32_MAX ||
      vk_.vkAllocateMemory(vk_.device, &ai, nullptr, &memory_) != VK_SUCCESS ||
      vk_.vkBindBufferMemory(vk_.device, buffer_, memory_, 0) != VK_SUCCESS ||
      vk_.vkMapMemory(vk_.device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_) != VK_SUCCESS) {
    release();
    error = "cannot allocate host-visible memory for the screenshot";
    return false;
  }
  VkPhysicalDeviceMemoryProperties mp{};
  vk_.vkGetPhysicalDeviceMemoryProperties(vk_.physical_device, &mp);
  coherent_ = (mp.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;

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
  vk_.vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_, 1, &copy);
  VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vk_.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0,
                           nullptr, 0, nullptr);
  return true;
}

bool WindowScreenshot::write(const std::string& path, std::string& error) {
  if (!mapped_) {
    error = "no screenshot was recorded";
    return false;
  }
  if (!coherent_) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_;
    range.size = VK_WHOLE_SIZE;
    vk_.vkInvalidateMappedMemoryRanges(vk_.device, 1, &range);
  }
  const bool bgra = format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_B8G8R8A8_UNORM;
  const bool srgb = format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_R8G8B8A8_SRGB;
  const size_t n = size_t(extent_.width) * extent_.height;
  const auto* src = static_cast<const unsigned char*>(mapped_);
  std::vector<unsigned char> rgb(n * 3);
  for (size_t p = 0; p < n; ++p) {
    rgb[p * 3 + 0] = src[p * 4 + (bgra ? 2 : 0)];
    rgb[p * 3 + 1] = src[p * 4 + 1];
    rgb[p * 3 + 2] = src[p * 4 + (bgra ? 0 : 2)];
  }
  release();
  if (!write_rgb_png(path, rgb, extent_.width, extent_.height, srgb, 1)) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace wifixr::sim
