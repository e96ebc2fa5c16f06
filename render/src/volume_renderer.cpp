// @brief VolumeRenderer: layer upload (packed RGBA32F array + tile min/max) and the full-screen march pass.
#include "render/volume_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include "render/pipeline_builder.hpp"
#include "render/vk_check.hpp"
#include "sky_vert.spv.h"
#include "volume_comp.spv.h"
#include "volume_composite_frag.spv.h"
#include "volume_frag.spv.h"

namespace wifixr::render {
namespace {

// Mirrors `VolumeView` in shaders/include/volume_march.glsl (std140).
struct VolumeViewGpu {
  glm::mat4 inv_view_proj;
  glm::vec4 eye_enu;
  glm::vec4 forward_enu;
  glm::vec4 grid;
  glm::ivec4 grid_size;
  glm::ivec4 mode;
  glm::vec4 extent;
  glm::ivec4 tiles_coarse;
};
static_assert(offsetof(VolumeViewGpu, eye_enu) == 64);
static_assert(offsetof(VolumeViewGpu, grid_size) == 112);
static_assert(offsetof(VolumeViewGpu, extent) == 144);
static_assert(sizeof(VolumeViewGpu) == 176);

constexpr VkFormat kFieldFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// Uploads tightly packed RGBA32F layers into a sampled 2D array image (blocking).
Image upload_rgba32f_array(VulkanContext& ctx, std::uint32_t w, std::uint32_t h, std::uint32_t layers,
                           const std::vector<float>& texels) {
  ImageDesc d;
  d.extent = {w, h};
  d.format = kFieldFormat;
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  d.layers = layers;
  Image image(ctx, d);
  const auto bytes = std::as_bytes(std::span(texels));
  Buffer staging(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  staging.write(bytes);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    transition_image(cmd, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, 1, layers);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
    copy.imageExtent = {w, h, 1};
    vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    transition_image(cmd, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 1, layers);
  });
  return image;
}

DeviceHandle<VkSampler> make_sampler(VkDevice dev, VkFilter filter) {
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = sci.minFilter = filter;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkSampler s = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(dev, &sci, nullptr, &s));
  return DeviceHandle<VkSampler>(dev, s, vkDestroySampler);
}

}  // namespace

const char* march_mode_name(MarchMode mode) {
  switch (mode) {
    case MarchMode::reference: return "reference";
    case MarchMode::accelerated: return "accelerated";
    case MarchMode::floor: return "floor";
  }
  return "?";
}

Result<std::unique_ptr<VolumeRenderer>> VolumeRenderer::create(VulkanContext& ctx, const ptf::WifiLayers& layers,
                                                                const VolumeOptions& options) {
  if (auto s = ptf::validate_layers(layers); !s.ok()) return s.error();
  if (options.tile_cells == 0 || options.coarse_factor == 0)
    return fail("volume", "tile sizes must be at least one cell");
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), kFieldFormat, &fp);
  if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
    return fail("volume", "the device cannot filter RGBA32F textures linearly");
  try {
    return std::unique_ptr<VolumeRenderer>(new VolumeRenderer(ctx, layers, options));
  } catch (const VulkanError& e) {
    return fail("volume", e.what());
  }
}

VolumeRenderer::VolumeRenderer(VulkanContext& ctx, const ptf::WifiLayers& layers, const VolumeOptions& options)
    : ctx_(ctx), layers_(layers), options_(options) {
  VkDevice dev = ctx.device();
  const std::uint32_t nx = layers.nx, ny = layers.ny, n = std::uint32_t(layers.networks.size());
  packed_layers_ = (n + 3) / 4;
  const std::size_t plane = std::size_t(nx) * ny;

  // Field: network i in layer i / 4, component i % 4; confidence after the values.
  std::vector<float> field(plane * 4 * packed_layers_ * 2, 0.0f);
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto& net = layers.networks[i];
    float* values = field.data() + plane * 4 * (i / 4);
    float* conf = field.data() + plane * 4 * (packed_layers_ + i / 4);
    for (std::size_t k = 0; k < plane; ++k) {
      values[k * 4 + i % 4] = net.values_dbm[k];
      conf[k * 4 + i % 4] = net.confidence.empty() ? 1.0f : net.confidence[k];
    }
  }
  field_ = upload_rgba32f_array(ctx, nx, ny, packed_layers_ * 2, field);

  // Two-level tiles over the nodes a bilinear lookup inside the tile can touch (its corner nodes
  // inclusive). One array of the fine size; coarse levels use its top-left part. Per level
  // (kTileLayersPerLevel layers): min F of networks 0–3, max F of 0–3, min F of 4–7, max F of 4–7
  // (per network, so any enabled set gets tight bounds without an upload), then (max |dF/dx|,
  // max |dF/dy|) over all networks (dB per metre).
  const std::uint32_t T = options.tile_cells, C = options.tile_cells * options.coarse_factor;
  tiles_x_ = std::max(1u, (nx - 1 + T - 1) / T);
  tiles_y_ = std::max(1u, (ny - 1 + T - 1) / T);
  coarse_x_ = std::max(1u, (nx - 1 + C - 1) / C);
  coarse_y_ = std::max(1u, (ny - 1 + C - 1) / C);
  constexpr std::uint32_t kTileLayersPerLevel = 5;
  const std::size_t tplane = std::size_t(tiles_x_) * tiles_y_;
  std::vector<float> tiles(tplane * 4 * kTileLayersPerLevel * 2, 0.0f);
  const auto fill_level = [&](std::uint32_t cells, std::uint32_t cx, std::uint32_t cy, std::uint32_t level) {
    float* out = tiles.data() + tplane * 4 * kTileLayersPerLevel * level;
    for (std::uint32_t ty = 0; ty < cy; ++ty)
      for (std::uint32_t tx = 0; tx < cx; ++tx) {
        const std::size_t t = std::size_t(ty) * tiles_x_ + tx;
        float gx = 0.0f, gy = 0.0f;
        const std::uint32_t j1 = std::min((ty + 1) * cells, ny - 1), k1 = std::min((tx + 1) * cells, nx - 1);
        for (std::uint32_t i = 0; i < ptf::kMaxNetworks; ++i) {
          float lo = 0.0f, hi = 0.0f;  // unused slots: never shown
          if (i < n) {
            const auto& v = layers.networks[i].values_dbm;
            lo = 1e30f;
            hi = -1e30f;
            for (std::uint32_t j = ty * cells; j <= j1; ++j)
              for (std::uint32_t k = tx * cells; k <= k1; ++k) {
                const float f = v[std::size_t(j) * nx + k];
                lo = std::min(lo, f);
                hi = std::max(hi, f);
                // Bilinear cells: |dF/dx| is at most the largest x-edge difference / cell (likewise y).
                if (k < k1) gx = std::max(gx, std::fabs(v[std::size_t(j) * nx + k + 1] - f));
                if (j < j1) gy = std::max(gy, std::fabs(v[std::size_t(j + 1) * nx + k] - f));
              }
          }
          const std::uint32_t pair = i / 4;  // layers 2·pair (min) and 2·pair + 1 (max)
          out[tplane * 4 * (2 * pair) + t * 4 + i % 4] = lo;
          out[tplane * 4 * (2 * pair + 1) + t * 4 + i % 4] = hi;
        }
        out[tplane * 4 * 4 + t * 4 + 0] = gx / layers.cell_m;
        out[tplane * 4 * 4 + t * 4 + 1] = gy / layers.cell_m;
      }
  };
  fill_level(T, tiles_x_, tiles_y_, 0);
  fill_level(C, coarse_x_, coarse_y_, 1);
  tiles_ = upload_rgba32f_array(ctx, tiles_x_, tiles_y_, kTileLayersPerLevel * 2, tiles);

  linear_ = make_sampler(dev, VK_FILTER_LINEAR);
  nearest_ = make_sampler(dev, VK_FILTER_NEAREST);

  const VkShaderStageFlags frag = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  const VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, frag, nullptr},
      {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, frag, nullptr},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, frag, nullptr},
      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, frag, nullptr},
      {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, frag, nullptr},
      {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo lci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  lci.bindingCount = options.compute ? 6 : 5;
  lci.pBindings = bindings;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &lci, nullptr, &set_layout));
  set_layout_ = DeviceHandle<VkDescriptorSetLayout>(dev, set_layout, vkDestroyDescriptorSetLayout);

  constexpr std::uint32_t kMaxSets = 256;  // sets alive at once: views × frames in flight
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 2 * kMaxSets},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4 * kMaxSets},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kMaxSets}};
  VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pci.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pci.maxSets = 2 * kMaxSets;
  pci.poolSizeCount = 3;
  pci.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(dev, &pci, nullptr, &pool));
  pool_ = std::make_shared<DeviceHandle<VkDescriptorPool>>(dev, pool, vkDestroyDescriptorPool);

  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &set_layout;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(dev, &plci, nullptr, &layout));
  layout_ = DeviceHandle<VkPipelineLayout>(dev, layout, vkDestroyPipelineLayout);

  PipelineDesc pd;
  pd.vertex = WIFIXR_SHADER(spv_sky_vert);
  pd.fragment = WIFIXR_SHADER(spv_volume_frag);
  pd.layout = layout;
  pd.color_format = options.color_format;
  pd.depth_format = VK_FORMAT_UNDEFINED;
  pd.cull = VK_CULL_MODE_NONE;
  pd.depth_test = false;
  pd.depth_write = false;
  pd.alpha_blend = true;
  if (!options.compute) {
    pipeline_ = build_graphics_pipeline(dev, pd);
    return;
  }
  VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  smci.codeSize = sizeof(spv_volume_comp);
  smci.pCode = spv_volume_comp;
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(dev, &smci, nullptr, &module));
  DeviceHandle<VkShaderModule> module_owner(dev, module, vkDestroyShaderModule);
  VkComputePipelineCreateInfo cpci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cpci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
                "main", nullptr};
  cpci.layout = layout;
  VkPipeline compute = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &cpci, nullptr, &compute));
  pipeline_ = DeviceHandle<VkPipeline>(dev, compute, vkDestroyPipeline);

  const VkDescriptorSetLayoutBinding cb{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                        nullptr};
  VkDescriptorSetLayoutCreateInfo clci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  clci.bindingCount = 1;
  clci.pBindings = &cb;
  VkDescriptorSetLayout composite_set = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &clci, nullptr, &composite_set));
  composite_set_layout_ = DeviceHandle<VkDescriptorSetLayout>(dev, composite_set, vkDestroyDescriptorSetLayout);
  VkPipelineLayoutCreateInfo cplci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  cplci.setLayoutCount = 1;
  cplci.pSetLayouts = &composite_set;
  VkPipelineLayout composite_layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(dev, &cplci, nullptr, &composite_layout));
  composite_layout_ = DeviceHandle<VkPipelineLayout>(dev, composite_layout, vkDestroyPipelineLayout);
  pd.fragment = WIFIXR_SHADER(spv_volume_composite_frag);
  pd.layout = composite_layout;
  composite_ = build_graphics_pipeline(dev, pd);
}

VolumeRenderer::~VolumeRenderer() { vkDeviceWaitIdle(ctx_.device()); }

Status VolumeRenderer::check(const ptf::PtfParams& params) const { return ptf::validate_params(params, layers_); }

VkDescriptorSet VolumeRenderer::descriptor_set_for(VkBuffer uniforms, VkImageView depth_view) {
  // A fresh set per record, freed once its frame completes: caching by handle is unsafe because a
  // destroyed target's (or ring's) handle value can be reused by the next one.
  VkDescriptorSetLayout layout = set_layout_.get();
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_->get();
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(ctx_.device(), &ai, &set));
  const VkDescriptorBufferInfo view_ubo{uniforms, 0, sizeof(VolumeViewGpu)};
  const VkDescriptorBufferInfo ptf_ubo{uniforms, 0, sizeof(ptf::PtfParams)};
  const VkDescriptorImageInfo field{linear_.get(), field_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorImageInfo tiles{nearest_.get(), tiles_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorImageInfo depth{nearest_.get(), depth_view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w[5]{};
  for (std::uint32_t i = 0; i < 5; ++i) {
    w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w[i].dstSet = set;
    w[i].dstBinding = i;
    w[i].descriptorCount = 1;
    w[i].descriptorType = i < 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  }
  w[0].pBufferInfo = &view_ubo;
  w[1].pBufferInfo = &ptf_ubo;
  w[2].pImageInfo = &field;
  w[3].pImageInfo = &tiles;
  w[4].pImageInfo = &depth;
  vkUpdateDescriptorSets(ctx_.device(), 5, w, 0, nullptr);
  return set;
}

void VolumeRenderer::record(FrameRing& frames, const View& view, const RenderTargetRef& target,
                            const ptf::PtfParams& params, MarchMode mode) {
  VkCommandBuffer cmd = frames.current().cmd;
  VolumeViewGpu v{};
  v.inv_view_proj = glm::inverse(view.proj * view.T_view_enu);
  v.eye_enu = glm::vec4(view.eye_enu_m, view.near_m);
  // Forward (−z of view space) in ENU: the third row of the rotation, negated.
  const glm::mat3 R(view.T_view_enu);
  v.forward_enu = glm::vec4(-glm::vec3(R[0][2], R[1][2], R[2][2]), 0.0f);
  v.grid = glm::vec4(layers_.origin_enu_m, layers_.cell_m, layers_.cell_m * float(options_.tile_cells));
  v.grid_size = glm::ivec4(int(layers_.nx), int(layers_.ny), int(tiles_x_), int(tiles_y_));
  v.mode = glm::ivec4(int(mode), int(packed_layers_), 400000, int(options_.coarse_factor));
  v.extent = glm::vec4(float(target.extent.width), float(target.extent.height), 0.0f, 0.0f);
  v.tiles_coarse = glm::ivec4(int(coarse_x_), int(coarse_y_), 0, 0);
  const std::uint32_t view_offset = frames.push_uniforms(std::as_bytes(std::span(&v, 1)));
  const std::uint32_t ptf_offset = frames.push_uniforms(std::as_bytes(std::span(&params, 1)));
  VkDescriptorSet set = descriptor_set_for(frames.uniform_buffer(frames.current().slot), target.depth_view);
  frames.defer([pool = pool_, dev = ctx_.device(), set]() mutable { vkFreeDescriptorSets(dev, pool->get(), 1, &set); });

  const VkPipelineStageFlags2 march_stage =
      options_.compute ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT : VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  transition_image(cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, march_stage, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  // The scene passes' colour writes must land before we blend over them.
  VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  mb.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  mb.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  mb.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  mb.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &mb;
  vkCmdPipelineBarrier2(cmd, &dep);
  const std::uint32_t offsets[] = {view_offset, ptf_offset};

  VkDescriptorSet composite_set = VK_NULL_HANDLE;
  if (options_.compute) {
    if (!scratch_ || scratch_->desc().extent.width != target.extent.width ||
        scratch_->desc().extent.height != target.extent.height) {
      frames.defer([old = std::move(scratch_)] {});  // an in-flight frame may still write it
      ImageDesc d;
      d.extent = target.extent;
      d.format = VK_FORMAT_R16G16B16A16_SFLOAT;
      d.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
      scratch_ = std::make_shared<Image>(ctx_, d);
    }
    frames.defer([keep = scratch_] {});
    const VkDescriptorImageInfo storage{VK_NULL_HANDLE, scratch_->view(), VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.dstBinding = 5;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    w.pImageInfo = &storage;
    vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
    VkDescriptorSetLayout cl = composite_set_layout_.get();
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_->get();
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &cl;
    VK_CHECK(vkAllocateDescriptorSets(ctx_.device(), &ai, &composite_set));
    frames.defer([pool = pool_, dev = ctx_.device(), composite_set]() mutable {
      vkFreeDescriptorSets(dev, pool->get(), 1, &composite_set);
    });
    const VkDescriptorImageInfo sampled{nearest_.get(), scratch_->view(), VK_IMAGE_LAYOUT_GENERAL};
    w.dstSet = composite_set;
    w.dstBinding = 0;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &sampled;
    vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);

    transition_image(cmd, scratch_->get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 2, offsets);
    vkCmdDispatch(cmd, (target.extent.width + 7) / 8, (target.extent.height + 7) / 8, 1);
    transition_image(cmd, scratch_->get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  }

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = target.color_view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, target.extent};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  vkCmdBeginRendering(cmd, &ri);
  const VkViewport viewport{0.0f, 0.0f, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, target.extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  if (options_.compute) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, composite_layout_.get(), 0, 1, &composite_set, 0,
                            nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, composite_.get());
  } else {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 2, offsets);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  }
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);

  transition_image(cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, march_stage,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
}

}  // namespace wifixr::render
