// @brief FrameRing: fences, per-frame uniform arenas and deferred deletion.
#include "render/frame_ring.hpp"

#include <iterator>

#include "common/panic.hpp"
#include "render/descriptors.hpp"
#include "render/vk_check.hpp"

namespace wifixr::render {

FrameRing::FrameRing(VulkanContext& ctx, std::uint32_t frames_in_flight, VkDeviceSize uniform_bytes_per_frame)
    : ctx_(ctx), uniform_capacity_(uniform_bytes_per_frame) {
  WIFIXR_ASSERT(frames_in_flight >= 1);
  uniform_align_ = std::max<VkDeviceSize>(16, ctx.properties().limits.minUniformBufferOffsetAlignment);
  slots_.resize(frames_in_flight);
  for (auto& slot : slots_) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.command_pool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &slot.cmd));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence fence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(ctx.device(), &fci, nullptr, &fence));
    slot.fence = DeviceHandle<VkFence>(ctx.device(), fence, vkDestroyFence);
    slot.uniforms = Buffer(ctx, uniform_bytes_per_frame, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 64},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 64},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 256},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 64},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 64}};
    VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pci.maxSets = 64;
    pci.poolSizeCount = static_cast<std::uint32_t>(std::size(sizes));
    pci.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(ctx.device(), &pci, nullptr, &pool));
    slot.descriptors = DeviceHandle<VkDescriptorPool>(ctx.device(), pool, vkDestroyDescriptorPool);
  }
}

FrameRing::~FrameRing() {
  vkDeviceWaitIdle(ctx_.device());
  for (auto& slot : slots_) {
    for (auto& d : slot.deletions) d();
    slot.deletions.clear();
    vkFreeCommandBuffers(ctx_.device(), ctx_.command_pool(), 1, &slot.cmd);
  }
}

FrameRing::Frame& FrameRing::begin() {
  WIFIXR_ASSERT(!recording_);
  const auto slot_index = static_cast<std::uint32_t>(current_.number % slots_.size());
  Slot& slot = slots_[slot_index];
  VkFence fence = slot.fence.get();
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(ctx_.device(), 1, &fence));
  for (auto& d : slot.deletions) d();
  slot.deletions.clear();
  slot.uniform_used = 0;
  VK_CHECK(vkResetDescriptorPool(ctx_.device(), slot.descriptors.get(), 0));
  VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(slot.cmd, &bi));
  current_.cmd = slot.cmd;
  current_.slot = slot_index;
  ++current_.number;
  recording_ = true;
  return current_;
}

std::uint32_t FrameRing::push_uniforms(std::span<const std::byte> bytes) {
  WIFIXR_ASSERT(recording_);
  Slot& slot = slots_[current_.slot];
  const VkDeviceSize offset = (slot.uniform_used + uniform_align_ - 1) / uniform_align_ * uniform_align_;
  if (offset + bytes.size() > uniform_capacity_) WIFIXR_PANIC("FrameRing uniform arena exhausted");
  slot.uniforms.write(bytes, offset);
  slot.uniform_used = offset + bytes.size();
  return static_cast<std::uint32_t>(offset);
}

VkDescriptorSet FrameRing::allocate_descriptor_set(VkDescriptorSetLayout layout) {
  WIFIXR_ASSERT(recording_);
  return render::allocate_descriptor_set(ctx_.device(), slots_[current_.slot].descriptors.get(), layout);
}

void FrameRing::submit(std::span<const VkSemaphoreSubmitInfo> waits,
                       std::span<const VkSemaphoreSubmitInfo> signals) {
  WIFIXR_ASSERT(recording_);
  Slot& slot = slots_[current_.slot];
  VK_CHECK(vkEndCommandBuffer(slot.cmd));
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = slot.cmd;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.waitSemaphoreInfoCount = static_cast<std::uint32_t>(waits.size());
  si.pWaitSemaphoreInfos = waits.data();
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  si.signalSemaphoreInfoCount = static_cast<std::uint32_t>(signals.size());
  si.pSignalSemaphoreInfos = signals.data();
  recording_ = false;
  VK_CHECK(vkQueueSubmit2(ctx_.queue(), 1, &si, slot.fence.get()));
}

void FrameRing::defer(std::function<void()> destroy) {
  // The slot submitted most recently (or being recorded) is the last to finish among frames
  // that could still use the resource, so its fence covers all of them.
  const std::uint32_t slot = current_.number == 0 ? 0 : current_.slot;
  slots_[slot].deletions.push_back(std::move(destroy));
}

void FrameRing::wait_all() {
  std::vector<VkFence> fences;
  for (auto& s : slots_) fences.push_back(s.fence.get());
  VK_CHECK(vkWaitForFences(ctx_.device(), static_cast<std::uint32_t>(fences.size()), fences.data(), VK_TRUE,
                           UINT64_MAX));
}

}  // namespace wifixr::render
