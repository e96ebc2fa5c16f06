// @brief OffscreenTarget allocation and image readback.
#include "render/render_target.hpp"

#include <cstring>

#include "common/panic.hpp"

namespace wifixr::render {

OffscreenTarget::OffscreenTarget(VulkanContext& ctx, VkExtent2D extent, std::uint32_t layers)
    : ctx_(ctx), extent_(extent), layers_(layers) {
  ImageDesc c;
  c.extent = extent;
  c.layers = layers;
  c.array_view = true;
  c.format = VK_FORMAT_R8G8B8A8_SRGB;
  c.usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  color_ = Image(ctx, c);
  ImageDesc d;
  d.extent = extent;
  d.layers = layers;
  d.array_view = true;
  d.format = VK_FORMAT_D32_SFLOAT;
  d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
            VK_IMAGE_USAGE_SAMPLED_BIT;
  depth_ = Image(ctx, d);
}

RenderTargetRef OffscreenTarget::ref() const {
  return RenderTargetRef{color_.get(), color_.view(), color_.desc().format,
                         depth_.get(), depth_.view(), depth_.desc().format,
                         extent_,      layers_,       extent_};
}

void record_layer_readback(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, std::uint32_t layer,
                           std::uint32_t layer_count, VkExtent2D extent, VkImageLayout layout,
                           VkPipelineStageFlags2 stage, VkAccessFlags2 access, VkBuffer buffer) {
  transition_image(cmd, image, aspect, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access,
                   VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, 1, layer_count);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {aspect, 0, layer, 1};
  copy.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &copy);
  transition_image(cmd, image, aspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout,
                   VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, stage, access, 1,
                   layer_count);
  memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

namespace {

// Copies one layer of a single-mip image in `layout` to a host buffer (the image goes back to `layout`).
Buffer read_image(VulkanContext& ctx, const Image& image, std::uint32_t layer, VkImageLayout layout,
                  VkDeviceSize bytes, VkPipelineStageFlags2 stage, VkAccessFlags2 access) {
  WIFIXR_ASSERT(layer < image.desc().layers);
  const std::uint32_t layers = image.desc().layers;
  Buffer buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    record_layer_readback(cmd, image.get(), image.aspect(), layer, layers, image.desc().extent, layout, stage,
                          access, buffer.get());
  });
  return buffer;
}

}  // namespace

assets::Rgba8Image OffscreenTarget::read_color(std::uint32_t layer) {
  const VkDeviceSize bytes = VkDeviceSize{extent_.width} * extent_.height * 4;
  Buffer buffer =
      read_image(ctx_, color_, layer, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, bytes,
                 VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  assets::Rgba8Image out;
  out.width = extent_.width;
  out.height = extent_.height;
  out.pixels.resize(bytes);
  std::memcpy(out.pixels.data(), buffer.mapped(), bytes);
  return out;
}

std::vector<float> OffscreenTarget::read_depth(std::uint32_t layer) {
  const VkDeviceSize count = VkDeviceSize{extent_.width} * extent_.height;
  Buffer buffer =
      read_image(ctx_, depth_, layer, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, count * sizeof(float),
                 VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  std::vector<float> out(count);
  std::memcpy(out.data(), buffer.mapped(), count * sizeof(float));
  return out;
}

}  // namespace wifixr::render
