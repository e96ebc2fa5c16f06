// @brief Sampler, layout and descriptor-write helpers shared by the passes.
#include "render/descriptors.hpp"

#include "common/panic.hpp"
#include "render/vk_check.hpp"

namespace wifixr::render {

DeviceHandle<VkSampler> make_clamped_sampler(VkDevice device, VkFilter filter, bool mipmapped) {
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = filter;
  sci.mipmapMode = mipmapped ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sci.maxLod = mipmapped ? VK_LOD_CLAMP_NONE : 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(device, &sci, nullptr, &sampler));
  return DeviceHandle<VkSampler>(device, sampler, vkDestroySampler);
}

DeviceHandle<VkDescriptorSetLayout> make_set_layout(VkDevice device,
                                                    std::span<const VkDescriptorSetLayoutBinding> bindings) {
  VkDescriptorSetLayoutCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  ci.bindingCount = static_cast<std::uint32_t>(bindings.size());
  ci.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &ci, nullptr, &layout));
  return DeviceHandle<VkDescriptorSetLayout>(device, layout, vkDestroyDescriptorSetLayout);
}

DeviceHandle<VkPipelineLayout> make_pipeline_layout(VkDevice device, VkDescriptorSetLayout set,
                                                    std::span<const VkPushConstantRange> push) {
  VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = 1;
  ci.pSetLayouts = &set;
  ci.pushConstantRangeCount = static_cast<std::uint32_t>(push.size());
  ci.pPushConstantRanges = push.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &ci, nullptr, &layout));
  return DeviceHandle<VkPipelineLayout>(device, layout, vkDestroyPipelineLayout);
}

VkDescriptorSet allocate_descriptor_set(VkDevice device, VkDescriptorPool pool,
                                        VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(device, &ai, &set));
  return set;
}

VkWriteDescriptorSet& DescriptorWrites::add(std::uint32_t binding, VkDescriptorType type) {
  WIFIXR_ASSERT(count_ < kMaxWrites);
  VkWriteDescriptorSet& w = writes_[count_++];
  w = VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  return w;
}

DescriptorWrites& DescriptorWrites::buffer(std::uint32_t binding, VkDescriptorType type,
                                           const VkDescriptorBufferInfo& info) {
  add(binding, type);
  buffers_[count_ - 1] = info;
  return *this;
}

DescriptorWrites& DescriptorWrites::image(std::uint32_t binding, VkDescriptorType type,
                                          const VkDescriptorImageInfo& info) {
  add(binding, type);
  images_[count_ - 1] = info;
  return *this;
}

void DescriptorWrites::update(VkDevice device) {
  // The info pointers are set here, not in add(), so that a copied or moved object stays valid.
  for (std::size_t i = 0; i < count_; ++i) {
    const bool is_buffer = writes_[i].descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ||
                           writes_[i].descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC ||
                           writes_[i].descriptorType == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER ||
                           writes_[i].descriptorType == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC;
    writes_[i].pBufferInfo = is_buffer ? &buffers_[i] : nullptr;
    writes_[i].pImageInfo = is_buffer ? nullptr : &images_[i];
  }
  vkUpdateDescriptorSets(device, static_cast<std::uint32_t>(count_), writes_.data(), 0, nullptr);
}

}  // namespace wifixr::render
