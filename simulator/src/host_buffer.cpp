// @brief HostBuffer: create, destroy, invalidate; colour texels to RGB.
#include "host_buffer.hpp"

#include <cstdint>

namespace wifixr::sim {

bool create_host_buffer(const VkFns& vk, VkDeviceSize size, const std::string& what, HostBuffer& b,
                        std::string& error) {
  destroy_host_buffer(vk, b);
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = size;
  bi.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (vk.vkCreateBuffer(vk.device, &bi, nullptr, &b.buffer) != VK_SUCCESS) {
    b.buffer = VK_NULL_HANDLE;
    error = "vkCreateBuffer failed for " + what;
    return false;
  }
  VkMemoryRequirements req{};
  vk.vkGetBufferMemoryRequirements(vk.device, b.buffer, &req);
  const VkMemoryPropertyFlags cached =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
  uint32_t type = find_memory_type(vk, req.memoryTypeBits, cached);
  if (type == UINT32_MAX)
    type = find_memory_type(vk, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = type;
  if (type == UINT32_MAX || vk.vkAllocateMemory(vk.device, &ai, nullptr, &b.memory) != VK_SUCCESS ||
      vk.vkBindBufferMemory(vk.device, b.buffer, b.memory, 0) != VK_SUCCESS ||
      vk.vkMapMemory(vk.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped) != VK_SUCCESS) {
    destroy_host_buffer(vk, b);
    error = "cannot allocate host-visible memory for " + what;
    return false;
  }
  VkPhysicalDeviceMemoryProperties mp{};
  vk.vkGetPhysicalDeviceMemoryProperties(vk.physical_device, &mp);
  b.coherent = (mp.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  b.size = size;
  return true;
}

void destroy_host_buffer(const VkFns& vk, HostBuffer& b) {
  if (b.mapped) vk.vkUnmapMemory(vk.device, b.memory);
  if (b.buffer) vk.vkDestroyBuffer(vk.device, b.buffer, nullptr);
  if (b.memory) vk.vkFreeMemory(vk.device, b.memory, nullptr);
  b = HostBuffer{};
}

void invalidate_host_buffer(const VkFns& vk, const HostBuffer& b) {
  if (b.coherent || !b.memory) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = b.memory;
  range.size = VK_WHOLE_SIZE;
  vk.vkInvalidateMappedMemoryRanges(vk.device, 1, &range);
}

std::vector<unsigned char> rgb_from_texels(const unsigned char* src, std::size_t n, VkFormat format) {
  const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
  std::vector<unsigned char> rgb(n * 3);
  for (std::size_t p = 0; p < n; ++p) {
    rgb[p * 3 + 0] = src[p * 4 + (bgra ? 2 : 0)];
    rgb[p * 3 + 1] = src[p * 4 + 1];
    rgb[p * 3 + 2] = src[p * 4 + (bgra ? 0 : 2)];
  }
  return rgb;
}

}  // namespace wifixr::sim
