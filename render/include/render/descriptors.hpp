/// @brief Samplers, descriptor set layouts, pipeline layouts and descriptor writes, without the
/// Vulkan create-info boilerplate every pass repeated.
///
/// Every function returns an owner (DeviceHandle) of what it created; VK_CHECK failures throw.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <span>

#include "render/gpu_resources.hpp"

namespace wifixr::render {

/// A sampler clamping to the edge in u, v and w, filtering with `filter`. `mipmapped`: trilinear
/// over every level; otherwise level 0 only.
DeviceHandle<VkSampler> make_clamped_sampler(VkDevice device, VkFilter filter, bool mipmapped = false);

/// A set layout with exactly `bindings` (one per entry, in the given order).
DeviceHandle<VkDescriptorSetLayout> make_set_layout(VkDevice device,
                                                    std::span<const VkDescriptorSetLayoutBinding> bindings);

/// A pipeline layout over the one set layout `set` and the push constant ranges `push`.
DeviceHandle<VkPipelineLayout> make_pipeline_layout(VkDevice device, VkDescriptorSetLayout set,
                                                    std::span<const VkPushConstantRange> push = {});

/// One set of `layout` from `pool` (the caller frees it, or resets the pool).
VkDescriptorSet allocate_descriptor_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

/// Writes into one descriptor set, one descriptor per binding, applied together by update().
/// The infos are copied in, so temporaries may be passed; at most kMaxWrites writes.
class DescriptorWrites {
 public:
  static constexpr std::size_t kMaxWrites = 10;
  explicit DescriptorWrites(VkDescriptorSet set) : set_(set) {}
  DescriptorWrites& buffer(std::uint32_t binding, VkDescriptorType type, const VkDescriptorBufferInfo& info);
  DescriptorWrites& image(std::uint32_t binding, VkDescriptorType type, const VkDescriptorImageInfo& info);
  /// vkUpdateDescriptorSets with every write added so far.
  void update(VkDevice device);

 private:
  VkWriteDescriptorSet& add(std::uint32_t binding, VkDescriptorType type);
  VkDescriptorSet set_;
  std::array<VkWriteDescriptorSet, kMaxWrites> writes_{};
  std::array<VkDescriptorBufferInfo, kMaxWrites> buffers_{};
  std::array<VkDescriptorImageInfo, kMaxWrites> images_{};
  std::size_t count_ = 0;
};

}  // namespace wifixr::render
