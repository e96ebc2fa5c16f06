// @brief Buffer/Image allocation with dedicated memory, uploads and mip generation.
#include "render/gpu_resources.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/panic.hpp"
#include "render/vk_check.hpp"

namespace wifixr::render {

Buffer::Buffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory)
    : ctx_(&ctx), size_(size) {
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = std::max<VkDeviceSize>(size, 4);
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(ctx.device(), &bci, nullptr, &buffer_));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer_, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, memory);
  try {
    VK_CHECK(vkAllocateMemory(ctx.device(), &mai, nullptr, &memory_));
    VK_CHECK(vkBindBufferMemory(ctx.device(), buffer_, memory_, 0));
    if (memory & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
      VK_CHECK(vkMapMemory(ctx.device(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
  } catch (...) {
    release();
    throw;
  }
}

Buffer::~Buffer() {
  release();
}
Buffer::Buffer(Buffer&& o) noexcept {
  *this = std::move(o);
}
Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(o.size_, 0);
    mapped_ = std::exchange(o.mapped_, nullptr);
  }
  return *this;
}

void Buffer::release() {
  if (!ctx_) return;
  if (buffer_) vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
  if (memory_) vkFreeMemory(ctx_->device(), memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

void Buffer::write(std::span<const std::byte> bytes, VkDeviceSize offset) {
  WIFIXR_ASSERT(mapped_ != nullptr && offset + bytes.size() <= size_);
  std::memcpy(static_cast<std::byte*>(mapped_) + offset, bytes.data(), bytes.size());
  // Memory is chosen HOST_COHERENT by every caller, so no flush is needed.
}

Buffer make_device_buffer(VulkanContext& ctx, std::span<const std::byte> bytes, VkBufferUsageFlags usage) {
  Buffer staging(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  staging.write(bytes);
  Buffer out(ctx, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, 0, bytes.size()};
    vkCmdCopyBuffer(cmd, staging.get(), out.get(), 1, &copy);
  });
  return out;
}

Image::Image(VulkanContext& ctx, const ImageDesc& desc) : ctx_(&ctx), desc_(desc) {
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.flags = desc.cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = desc.format;
  ici.extent = {desc.extent.width, desc.extent.height, 1};
  ici.mipLevels = desc.mip_levels;
  ici.arrayLayers = desc.layers;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = desc.usage;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(ctx.device(), &ici, nullptr, &image_));
  try {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), image_, &req);
    VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkAllocateMemory(ctx.device(), &mai, nullptr, &memory_));
    VK_CHECK(vkBindImageMemory(ctx.device(), image_, memory_, 0));
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.image = image_;
    vci.viewType = desc.cube ? VK_IMAGE_VIEW_TYPE_CUBE
                             : (desc.layers > 1 || desc.array_view ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                                                   : VK_IMAGE_VIEW_TYPE_2D);
    vci.format = desc.format;
    vci.subresourceRange = {aspect(), 0, desc.mip_levels, 0, desc.layers};
    VK_CHECK(vkCreateImageView(ctx.device(), &vci, nullptr, &view_));
  } catch (...) {
    release();
    throw;
  }
}

VkImageAspectFlags Image::aspect() const {
  switch (desc_.format) {
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM:
      return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return VK_IMAGE_ASPECT_DEPTH_BIT;  // views of depth-stencil images used for depth only
    default:
      return VK_IMAGE_ASPECT_COLOR_BIT;
  }
}

Image::~Image() {
  release();
}
Image::Image(Image&& o) noexcept {
  *this = std::move(o);
}
Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    desc_ = o.desc_;
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
  }
  return *this;
}

void Image::release() {
  if (!ctx_) return;
  if (view_) vkDestroyImageView(ctx_->device(), view_, nullptr);
  if (image_) vkDestroyImage(ctx_->device(), image_, nullptr);
  if (memory_) vkFreeMemory(ctx_->device(), memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, std::uint32_t mips,
                      std::uint32_t layers, std::uint32_t base_layer) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = src_stage;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stage;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mips, base_layer, layers};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = src_stage;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stage;
  b.dstAccessMask = dst_access;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

Image make_texture_rgba8(VulkanContext& ctx, std::uint32_t width, std::uint32_t height,
                         std::span<const std::span<const std::uint8_t>> layers, bool cube, bool srgb,
                         bool mipmapped) {
  const auto layer_count = static_cast<std::uint32_t>(layers.size());
  WIFIXR_ASSERT(layer_count >= 1 && (!cube || layer_count == 6));
  const VkDeviceSize layer_bytes = VkDeviceSize{width} * height * 4;
  std::uint32_t mips = 1;
  while (mipmapped && (std::max(width, height) >> mips) > 0) ++mips;

  ImageDesc desc;
  desc.extent = {width, height};
  desc.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  desc.mip_levels = mips;
  desc.layers = layer_count;
  desc.cube = cube;
  Image image(ctx, desc);

  Buffer staging(ctx, layer_bytes * layer_count, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  for (std::uint32_t l = 0; l < layer_count; ++l) {
    WIFIXR_ASSERT(layers[l].size() == layer_bytes);
    staging.write(std::as_bytes(layers[l]), layer_bytes * l);
  }

  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    transition_image(cmd, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, mips, layer_count);
    std::vector<VkBufferImageCopy> copies(layer_count);
    for (std::uint32_t l = 0; l < layer_count; ++l) {
      copies[l].bufferOffset = layer_bytes * l;
      copies[l].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, l, 1};
      copies[l].imageExtent = {width, height, 1};
    }
    vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, layer_count,
                           copies.data());
    // Each level: previous level TRANSFER_DST → TRANSFER_SRC, blit down, then to SHADER_READ.
    auto level_barrier = [&](std::uint32_t level, VkImageLayout from, VkImageLayout to,
                             VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
      VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
      b.srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
      b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT;
      b.dstStageMask = dst_stage;
      b.dstAccessMask = dst_access;
      b.oldLayout = from;
      b.newLayout = to;
      b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      b.image = image.get();
      b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, layer_count};
      VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
      dep.imageMemoryBarrierCount = 1;
      dep.pImageMemoryBarriers = &b;
      vkCmdPipelineBarrier2(cmd, &dep);
    };
    auto w = static_cast<std::int32_t>(width);
    auto h = static_cast<std::int32_t>(height);
    for (std::uint32_t level = 1; level < mips; ++level) {
      level_barrier(level - 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      VkImageBlit blit{};
      blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, layer_count};
      blit.srcOffsets[1] = {w, h, 1};
      const std::int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
      blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, layer_count};
      blit.dstOffsets[1] = {nw, nh, 1};
      vkCmdBlitImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.get(),
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
      level_barrier(level - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
      w = nw;
      h = nh;
    }
    level_barrier(mips - 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  return image;
}

}  // namespace wifixr::render
