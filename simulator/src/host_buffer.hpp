/// @brief Host-visible buffers that image copies land in (the captures, the window's screenshot),
/// and the colour texels they hold as 8-bit RGB.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vk_fns.hpp"

namespace wifixr::sim {

/// A mapped buffer of `size` bytes; empty (all null) when not made. Owned by the caller, who
/// releases it with destroy_host_buffer.
struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
  bool coherent = false;
};

/// Makes `b` (host-cached memory when there is some, else any host-visible), mapped whole. False
/// with `error` naming `what` ("a capture buffer", "the screenshot"); `b` is then empty.
bool create_host_buffer(const VkFns& vk, VkDeviceSize size, const std::string& what, HostBuffer& b,
                        std::string& error);
void destroy_host_buffer(const VkFns& vk, HostBuffer& b);
/// Makes the device's writes visible to the host (a no-op for coherent memory); after the copy's
/// fence.
void invalidate_host_buffer(const VkFns& vk, const HostBuffer& b);

/// `n` RGBA8 or BGRA8 texels (`format`) as RGB triplets (alpha dropped).
std::vector<unsigned char> rgb_from_texels(const unsigned char* texels, std::size_t n, VkFormat format);

}  // namespace wifixr::sim
