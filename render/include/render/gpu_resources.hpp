/// @brief Move-only RAII owners of Vulkan buffers, images, samplers and generic device handles.
///
/// Each owner keeps an observing pointer to the VulkanContext that created it; the context must
/// outlive it. Destruction is immediate: a resource an in-flight frame may still read is handed
/// to FrameRing::defer (frame_ring.hpp) instead of being dropped.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "render/vk_context.hpp"

namespace wifixr::render {

/// A device handle destroyed with its `vkDestroy*` function. `T` is the handle type.
template <typename T>
class DeviceHandle {
 public:
  using Destroy = void (*)(VkDevice, T, const VkAllocationCallbacks*);
  DeviceHandle() = default;
  DeviceHandle(VkDevice device, T handle, Destroy destroy)
      : device_(device), handle_(handle), destroy_(destroy) {}
  ~DeviceHandle() { reset(); }
  DeviceHandle(DeviceHandle&& o) noexcept { *this = std::move(o); }
  DeviceHandle& operator=(DeviceHandle&& o) noexcept {
    if (this != &o) {
      reset();
      device_ = std::exchange(o.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
      destroy_ = o.destroy_;
    }
    return *this;
  }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;

  [[nodiscard]] T get() const { return handle_; }
  operator T() const { return handle_; }  // NOLINT: handles pass straight to vk* calls
  void reset() {
    if (handle_ != VK_NULL_HANDLE) destroy_(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

/// A buffer with its own dedicated memory. Host-visible buffers stay persistently mapped.
class Buffer {
 public:
  Buffer() = default;
  Buffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory);
  ~Buffer();
  Buffer(Buffer&& o) noexcept;
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  [[nodiscard]] VkBuffer get() const { return buffer_; }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  /// Mapped pointer for host-visible buffers, nullptr otherwise.
  [[nodiscard]] void* mapped() const { return mapped_; }
  /// Copy bytes into a host-visible buffer at `offset` (and flush if not coherent).
  void write(std::span<const std::byte> bytes, VkDeviceSize offset = 0);

 private:
  void release();
  VulkanContext* ctx_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

/// Creates a device-local buffer holding `bytes` (uploaded through a staging buffer, waits).
Buffer make_device_buffer(VulkanContext& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage);

struct ImageDesc {
  VkExtent2D extent{1, 1};
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  std::uint32_t mip_levels = 1;
  std::uint32_t layers = 1;
  bool cube = false;
  /// View type 2D_ARRAY even for one layer (render targets: shaders sample them as arrays).
  bool array_view = false;
};

/// A 2D (array / cube) image with dedicated device-local memory and a view of all mips/layers.
class Image {
 public:
  Image() = default;
  Image(VulkanContext& ctx, const ImageDesc& desc);
  ~Image();
  Image(Image&& o) noexcept;
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  [[nodiscard]] VkImage get() const { return image_; }
  [[nodiscard]] VkImageView view() const { return view_; }
  [[nodiscard]] const ImageDesc& desc() const { return desc_; }
  [[nodiscard]] VkImageAspectFlags aspect() const;

 private:
  void release();
  VulkanContext* ctx_ = nullptr;
  ImageDesc desc_;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
};

/// Uploads tightly packed RGBA8 layers into a sampled image and builds its mip chain by blits
/// (`mipmapped`; otherwise level 0 only: lavapipe's blits cost ~3.5 ms a layer at 128²).
/// `layers` is 1 (2D), 6 (cube, Vulkan face order) or more (array). Leaves it SHADER_READ_ONLY_OPTIMAL.
Image make_texture_rgba8(VulkanContext& ctx, std::uint32_t width, std::uint32_t height,
                         std::span<const std::span<const std::uint8_t>> layers, bool cube, bool srgb = true,
                         bool mipmapped = true);

/// Layout transition barrier (synchronization2) of mips [0, `mips`) and array layers
/// [`base_layer`, `base_layer` + `layers`).
void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, std::uint32_t mips = 1,
                      std::uint32_t layers = 1, std::uint32_t base_layer = 0);

/// Global memory barrier (synchronization2): what `src_stage` wrote with `src_access` is visible
/// to `dst_stage`'s `dst_access`, and those wait for it.
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace wifixr::render
