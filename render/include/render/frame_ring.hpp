/// @brief Frames in flight: per-frame command buffer, fence, transient uniforms and deletion queue.
///
/// `begin()` waits until the slot's previous submission has finished, then runs the deletions
/// deferred in that slot and rewinds its uniform arena and descriptor pool. Anything an in-flight frame may
/// still read (a replaced pipeline, a resized target) goes to `defer()` rather than being destroyed.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "render/gpu_resources.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

class FrameRing {
 public:
  /// `uniform_bytes_per_frame`: capacity of each frame's host-visible uniform arena.
  explicit FrameRing(VulkanContext& ctx, std::uint32_t frames_in_flight = 2,
                     VkDeviceSize uniform_bytes_per_frame = 64 * 1024);
  ~FrameRing();  ///< waits for every frame, then runs every deferred deletion
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  struct Frame {
    VkCommandBuffer cmd = VK_NULL_HANDLE;  ///< recording between begin() and submit()
    std::uint32_t slot = 0;
    std::uint64_t number = 0;  ///< frames begun so far, 1-based
  };

  /// Waits for this slot's fence, runs its deletions, begins its command buffer.
  Frame& begin();

  /// Copies `bytes` into the current frame's uniform arena; returns the offset to bind with
  /// (aligned to minUniformBufferOffsetAlignment). Valid until the slot comes round again.
  [[nodiscard]] std::uint32_t push_uniforms(std::span<const std::byte> bytes);
  [[nodiscard]] VkBuffer uniform_buffer(std::uint32_t slot) const { return slots_[slot].uniforms.get(); }
  [[nodiscard]] VkDeviceSize uniform_capacity() const { return uniform_capacity_; }

  /// A descriptor set from the current frame's transient pool (reset when the slot comes round
  /// again), so per-frame descriptors never outlive the buffers and images they name.
  [[nodiscard]] VkDescriptorSet allocate_descriptor_set(VkDescriptorSetLayout layout);

  /// Ends and submits the current frame's command buffer with its fence.
  void submit(std::span<const VkSemaphoreSubmitInfo> waits = {},
              std::span<const VkSemaphoreSubmitInfo> signals = {});

  /// Runs `destroy` once every frame submitted so far has completed.
  void defer(std::function<void()> destroy);

  /// Waits until every submitted frame has completed (does not run deletions).
  void wait_all();

  [[nodiscard]] std::uint32_t frames_in_flight() const { return static_cast<std::uint32_t>(slots_.size()); }
  [[nodiscard]] const Frame& current() const { return current_; }

 private:
  struct Slot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    DeviceHandle<VkFence> fence;
    Buffer uniforms;
    DeviceHandle<VkDescriptorPool> descriptors;
    VkDeviceSize uniform_used = 0;
    std::vector<std::function<void()>> deletions;
  };
  VulkanContext& ctx_;
  std::vector<Slot> slots_;
  VkDeviceSize uniform_capacity_ = 0;
  VkDeviceSize uniform_align_ = 256;
  Frame current_;
  bool recording_ = false;
};

}  // namespace wifixr::render
