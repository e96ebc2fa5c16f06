// @brief SceneRenderer: uploads a campus and draws sky, buildings, map and trees per view.
#include "render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <glm/gtc/matrix_inverse.hpp>
#include <vector>

#include "common/panic.hpp"
#include "frame_uniforms.hpp"
#include "map_frag.spv.h"
#include "map_vert.spv.h"
#include "mesh_frag.spv.h"
#include "mesh_vert.spv.h"
#include "render/descriptors.hpp"
#include "render/dynamic_rendering.hpp"
#include "render/pipeline_builder.hpp"
#include "render/vk_check.hpp"
#include "sky_frag.spv.h"
#include "sky_ray_vert.spv.h"
#include "tree_capture_frag.spv.h"
#include "tree_capture_vert.spv.h"
#include "tree_impostor_frag.spv.h"
#include "tree_impostor_vert.spv.h"
#include "tree_vert.spv.h"

namespace wifixr::render {

namespace {
struct TreeInstanceGpu {
  glm::vec4 base_height;
  glm::vec2 crown_yaw;
  std::uint32_t view_mask = 0;  ///< bit i: drawn in view i (this list's form: mesh or card)
  std::uint32_t pad = 0;
};

/// tree_impostor.vert's push constants.
struct ImpostorParams {
  glm::vec4 centre_radius;
  glm::vec4 levels;
};
}  // namespace

struct SceneRenderer::TreeInstanceCpu {
  TreeInstanceGpu gpu;
  glm::vec3 center_enu_m;  ///< bounding sphere
  float radius_m;
};

struct SceneRenderer::Pipelines {
  DeviceHandle<VkPipeline> sky, buildings, map, trees, tree_cards;
};

namespace {

struct MapVertex {
  glm::vec3 position;
  glm::vec2 uv;
};

template <typename T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span(v.data(), v.size()));
}

glm::vec3 sun_direction(double azimuth_deg, double elevation_deg) {
  const double az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
  return glm::normalize(glm::vec3(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)));
}

std::vector<VkVertexInputAttributeDescription> mesh_attributes() {
  return {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(assets::MeshVertex, position)},
          {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(assets::MeshVertex, normal)},
          {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(assets::MeshVertex, color)}};
}

}  // namespace

SceneRenderer::SceneRenderer(VulkanContext& ctx, const assets::Scene& scene, VkFormat color_format,
                             VkFormat depth_format)
    : ctx_(ctx), color_format_(color_format), depth_format_(depth_format) {
  VkDevice dev = ctx.device();
  sun_dir_enu_ = sun_direction(scene.manifest.sky.sun_azimuth_deg, scene.manifest.sky.sun_elevation_deg);

  // Geometry.
  const VkBufferUsageFlags vb = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, ib = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  if (!scene.buildings.indices.empty()) {
    building_vertices_ = make_device_buffer(ctx, bytes_of(scene.buildings.vertices), vb);
    building_indices_ = make_device_buffer(ctx, bytes_of(scene.buildings.indices), ib);
    building_index_count_ = static_cast<std::uint32_t>(scene.buildings.indices.size());
  }
  const auto& c = scene.map.corners_enu_m;  // SW, SE, NE, NW; image row 0 is north
  const std::vector<MapVertex> quad = {{c[0], {0, 1}}, {c[1], {1, 1}}, {c[2], {1, 0}},
                                       {c[0], {0, 1}}, {c[2], {1, 0}}, {c[3], {0, 0}}};
  map_vertices_ = make_device_buffer(ctx, bytes_of(quad), vb);
  std::array<std::span<const std::uint8_t>, 1> map_layers = {std::span(scene.map.image.pixels)};
  map_texture_ = make_texture_rgba8(ctx, scene.map.image.width, scene.map.image.height, map_layers, false);

  if (!scene.tree_model.indices.empty() && !scene.trees.empty()) {
    const assets::Mesh& full = scene.tree_model;
    tree_vertices_ = make_device_buffer(ctx, bytes_of(full.vertices), vb);
    tree_indices_ = make_device_buffer(ctx, bytes_of(full.indices), ib);
    tree_index_count_ = static_cast<std::uint32_t>(full.indices.size());
    // Bounding sphere of each instance: the model's bounds scaled (crown, crown, height), about
    // the z axis (the yaw turns the xy part).
    const glm::vec3 bmin = full.bounds.min, bmax = full.bounds.max;
    const glm::vec2 xy_reach = glm::max(glm::abs(glm::vec2(bmin)), glm::abs(glm::vec2(bmax)));
    trees_.reserve(scene.trees.size());
    for (const auto& t : scene.trees) {
      const float r_xy = glm::length(xy_reach) * t.crown_m, half_z = 0.5f * (bmax.z - bmin.z) * t.height_m;
      trees_.push_back({{glm::vec4(t.base_enu_m, t.height_m), glm::vec2(t.crown_m, t.yaw_rad)},
                        t.base_enu_m + glm::vec3(0.0f, 0.0f, 0.5f * (bmin.z + bmax.z) * t.height_m),
                        std::sqrt(r_xy * r_xy + half_z * half_z)});
    }
  }

  // Sky cubemap (a 1×1 placeholder keeps the descriptor set complete when none is named).
  if (scene.sky_cubemap) {
    const auto& faces = *scene.sky_cubemap;
    std::array<std::span<const std::uint8_t>, 6> layers;
    for (int i = 0; i < 6; ++i) layers[i] = std::span(faces[i].pixels);
    sky_cube_ = make_texture_rgba8(ctx, faces[0].width, faces[0].height, layers, true);
    has_cubemap_ = true;
  } else {
    const std::vector<std::uint8_t> texel = {0, 0, 0, 255};
    std::array<std::span<const std::uint8_t>, 6> layers;
    layers.fill(std::span(texel));
    sky_cube_ = make_texture_rgba8(ctx, 1, 1, layers, true);
  }

  sampler_ = make_clamped_sampler(dev, VK_FILTER_LINEAR, /*mipmapped=*/true);
  // The cards read the captures' finest level only: at any size they then sample the capture at
  // pixel centres, as the rasterizer samples the mesh (coarser mips grew and blurred distant trees).
  card_sampler_ = make_clamped_sampler(dev, VK_FILTER_LINEAR);
  if (!trees_.empty()) {
    capture_tree_model(scene.tree_model);
  } else {  // 1×1 placeholders (2 layers: array views) keep the descriptor set complete
    const std::vector<std::uint8_t> texel = {0, 0, 0, 0};
    const std::array<std::span<const std::uint8_t>, 2> layers = {std::span(texel), std::span(texel)};
    tree_albedo_ = make_texture_rgba8(ctx, 1, 1, layers, false);
    tree_normal_ = make_texture_rgba8(ctx, 1, 1, layers, false, false);
  }

  // Descriptors: 0 = per-view uniforms (dynamic offset), 1 = map, 2 = sky cube, 3 / 4 = the tree
  // captures' albedo / normal; push constants: the cards' ImpostorParams.
  const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkDescriptorSetLayoutBinding bindings[] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, both, nullptr},
      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  set_layout_ = make_set_layout(dev, bindings);
  const VkPushConstantRange push = {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(ImpostorParams)};
  pipeline_layout_ = make_pipeline_layout(dev, set_layout_.get(), std::span(&push, 1));

  pipelines_ = build_pipelines(0);
}

std::unique_ptr<SceneRenderer::Pipelines> SceneRenderer::build_pipelines(std::uint32_t view_mask) const {
  VkDevice dev = ctx_.device();
  auto p = std::make_unique<Pipelines>();
  PipelineDesc sky;
  sky.vertex = WIFIXR_SHADER(spv_sky_ray_vert);
  sky.fragment = WIFIXR_SHADER(spv_sky_frag);
  sky.layout = pipeline_layout_.get();
  sky.color_format = color_format_;
  sky.depth_format = depth_format_;
  sky.view_mask = view_mask;
  sky.cull = VK_CULL_MODE_NONE;
  // Drawn after the opaque passes, only where their depth is still the clear value (the quad lies at
  // depth 0, reversed Z's infinity): the early depth test skips every covered pixel, and the pixels
  // are those of a sky drawn first and painted over.
  sky.depth_test = true;
  sky.depth_write = false;
  sky.depth_compare = VK_COMPARE_OP_EQUAL;
  sky.fragment_constants = {has_cubemap_ ? 1 : 0};
  p->sky = build_graphics_pipeline(dev, sky);
  sky.fragment_constants.clear();

  PipelineDesc mesh = sky;
  mesh.vertex = WIFIXR_SHADER(spv_mesh_vert);
  mesh.fragment = WIFIXR_SHADER(spv_mesh_frag);
  mesh.cull = VK_CULL_MODE_BACK_BIT;
  mesh.depth_test = true;
  mesh.depth_write = true;
  mesh.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  mesh.bindings = {{0, sizeof(assets::MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  mesh.attributes = mesh_attributes();
  p->buildings = build_graphics_pipeline(dev, mesh);

  const std::vector<VkVertexInputAttributeDescription> instance_attributes = {
      {3, 1, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(TreeInstanceGpu, base_height)},
      {4, 1, VK_FORMAT_R32G32_SFLOAT, offsetof(TreeInstanceGpu, crown_yaw)},
      {5, 1, VK_FORMAT_R32_UINT, offsetof(TreeInstanceGpu, view_mask)}};
  PipelineDesc trees = mesh;
  trees.vertex = WIFIXR_SHADER(spv_tree_vert);
  trees.bindings.push_back({1, sizeof(TreeInstanceGpu), VK_VERTEX_INPUT_RATE_INSTANCE});
  trees.attributes.insert(trees.attributes.end(), instance_attributes.begin(), instance_attributes.end());
  p->trees = build_graphics_pipeline(dev, trees);

  PipelineDesc cards = mesh;
  cards.vertex = WIFIXR_SHADER(spv_tree_impostor_vert);
  cards.fragment = WIFIXR_SHADER(spv_tree_impostor_frag);
  cards.cull = VK_CULL_MODE_NONE;
  cards.bindings = {{1, sizeof(TreeInstanceGpu), VK_VERTEX_INPUT_RATE_INSTANCE}};
  cards.attributes = instance_attributes;
  p->tree_cards = build_graphics_pipeline(dev, cards);

  PipelineDesc map = mesh;
  map.vertex = WIFIXR_SHADER(spv_map_vert);
  map.fragment = WIFIXR_SHADER(spv_map_frag);
  map.cull = VK_CULL_MODE_NONE;  // visible from below too (a planner flying under ground level)
  map.bindings = {{0, sizeof(MapVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  map.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MapVertex, position)},
                    {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(MapVertex, uv)}};
  p->map = build_graphics_pipeline(dev, map);
  return p;
}

SceneRenderer::~SceneRenderer() {
  vkDeviceWaitIdle(ctx_.device());
}

VkDescriptorSet SceneRenderer::write_descriptor_set(FrameRing& frames) {
  VkDescriptorSet set = frames.allocate_descriptor_set(set_layout_.get());
  DescriptorWrites(set)
      .buffer(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
              {frames.uniform_buffer(frames.current().slot), 0, sizeof(FrameUniforms)})
      .image(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             {sampler_.get(), map_texture_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})
      .image(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             {sampler_.get(), sky_cube_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})
      .image(3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             {card_sampler_.get(), tree_albedo_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})
      .image(4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             {card_sampler_.get(), tree_normal_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL})
      .update(ctx_.device());
  return set;
}

void SceneRenderer::record(FrameRing& frames, const View& view, const RenderTargetRef& target,
                           const ScenePasses& passes) {
  record(frames, std::span(&view, 1), target, passes);
}

void SceneRenderer::record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
                           const ScenePasses& passes) {
  WIFIXR_ASSERT(!views.empty() && views.size() <= kMaxPassViews && views.size() == target.layers);
  WIFIXR_ASSERT(target.extent.width > 0 && target.extent.height > 0 && target.area_inside_images());
  VkCommandBuffer cmd = frames.current().cmd;
  stats_ = {};
  const bool multiview = views.size() > 1;
  if (multiview && !multiview_pipelines_) multiview_pipelines_ = build_pipelines((1u << views.size()) - 1);
  const Pipelines& pipes = multiview ? *multiview_pipelines_ : *pipelines_;

  FrameUniforms u{};
  for (std::size_t i = 0; i < views.size(); ++i) {
    u.views[i].view_proj = views[i].proj * views[i].T_view_enu;
    u.views[i].inv_view_proj = glm::inverse(u.views[i].view_proj);
    u.views[i].eye_enu = glm::vec4(views[i].eye_enu_m, views[i].near_m);
  }
  u.sun_dir = glm::vec4(sun_dir_enu_, 1.0f);
  u.sun_color = glm::vec4(1.0f, 0.93f, 0.82f, 1.0f);
  u.sky_zenith = glm::vec4(0.16f, 0.33f, 0.72f, 1.0f);
  u.sky_horizon = glm::vec4(0.66f, 0.76f, 0.90f, 1.0f);
  u.ground_color = glm::vec4(0.28f, 0.26f, 0.22f, 1.0f);
  u.params = glm::vec4(has_cubemap_ ? 1.0f : 0.0f, 4000.0f, 0.0f, 0.0f);
  const std::uint32_t offset = frames.push_uniforms(std::as_bytes(std::span(&u, 1)));
  VkDescriptorSet set = write_descriptor_set(frames);

  transition_image(cmd, target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   1, target.layers);
  transition_image(
      cmd, target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
      VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, 0,
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, 1,
      target.layers);

  VkClearValue black{}, far{};
  black.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  far.depthStencil = {0.0f, 0};  // reversed Z: 0 is infinitely far
  const auto color = cleared_attachment(target.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, black);
  const auto depth = cleared_attachment(target.depth_view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far);
  begin_rendering(cmd, target.extent, color, &depth, multiview ? (1u << views.size()) - 1 : 0);
  set_viewport_and_scissor(cmd, target.extent);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &set, 1,
                          &offset);

  const VkDeviceSize zero = 0;
  if (passes.buildings && building_index_count_ > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.buildings.get());
    VkBuffer vbuf = building_vertices_.get();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vbuf, &zero);
    vkCmdBindIndexBuffer(cmd, building_indices_.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, building_index_count_, 1, 0, 0, 0);
    stats_.draws++;
    stats_.triangles += building_index_count_ / 3;
  }
  if (passes.map) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.map.get());
    VkBuffer vbuf = map_vertices_.get();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vbuf, &zero);
    vkCmdDraw(cmd, 6, 1, 0, 0);
    stats_.draws++;
    stats_.triangles += 2;
  }
  if (passes.trees && !trees_.empty()) record_trees(frames, cmd, views, target.extent.height, pipes);
  // The sky last, where nothing else was drawn (its pipeline's depth test); the paper's order, sky
  // first, gives the same pixels at the cost of shading every pixel once more.
  if (passes.sky) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.sky.get());
    vkCmdDraw(cmd, 6, 1, 0, 0);  // full-screen quad
    stats_.draws++;
    stats_.triangles += 1;
  }
  vkCmdEndRendering(cmd);
}

void SceneRenderer::record_trees(FrameRing& frames, VkCommandBuffer cmd, std::span<const View> views,
                                 std::uint32_t height_px, const Pipelines& pipes) {
  // Frustum planes (Gribb–Hartmann) of each view: left, right, bottom, top and the near plane;
  // reversed Z with an infinite far plane has no far plane to test.
  std::vector<std::array<glm::vec4, 5>> frusta;
  std::vector<float> focal_px;  // pixels per metre at 1 m along the view's vertical
  for (const View& v : views) {
    const glm::mat4 m = glm::transpose(v.proj * v.T_view_enu);  // rows of the view-projection
    std::array<glm::vec4, 5> planes = {m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] - m[2]};
    for (auto& p : planes) p /= glm::length(glm::vec3(p));
    frusta.push_back(planes);
    focal_px.push_back(0.5f * float(height_px) * std::abs(v.proj[1][1]));
  }
  std::vector<TreeInstanceGpu> meshes, cards;
  for (const TreeInstanceCpu& t : trees_) {
    std::uint32_t mesh_mask = 0, card_mask = 0;
    for (std::size_t v = 0; v < frusta.size(); ++v) {
      bool inside = true;
      for (const glm::vec4& p : frusta[v])
        inside = inside && glm::dot(glm::vec3(p), t.center_enu_m) + p.w >= -t.radius_m;
      if (cull_trees_ && !inside) continue;
      const float dist = glm::length(t.center_enu_m - views[v].eye_enu_m);
      const float height_m = t.gpu.base_height.w;
      const bool card = tree_lod_.enabled && dist > tree_lod_.min_distance_heights * height_m &&
                        height_m * focal_px[v] < tree_lod_.switch_px * dist;
      (card ? card_mask : mesh_mask) |= 1u << v;
    }
    if (mesh_mask != 0) meshes.push_back(t.gpu), meshes.back().view_mask = mesh_mask;
    if (card_mask != 0) cards.push_back(t.gpu), cards.back().view_mask = card_mask;
    stats_.tree_instances += (mesh_mask | card_mask) != 0 ? 1 : 0;
  }
  stats_.tree_meshes = std::uint32_t(meshes.size());
  stats_.tree_cards = std::uint32_t(cards.size());
  if (meshes.empty() && cards.empty()) return;
  // This record's instances (a per-view path records twice into one frame), meshes then cards:
  // its own buffer, kept until the frame has completed.
  const VkDeviceSize mesh_bytes = meshes.size() * sizeof(TreeInstanceGpu);
  auto buffer = std::make_shared<Buffer>(
      ctx_, mesh_bytes + cards.size() * sizeof(TreeInstanceGpu), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (!meshes.empty()) buffer->write(bytes_of(meshes));
  if (!cards.empty()) buffer->write(bytes_of(cards), mesh_bytes);
  frames.defer([buffer] {});
  if (!meshes.empty()) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.trees.get());
    VkBuffer vbufs[] = {tree_vertices_.get(), buffer->get()};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, vbufs, offsets);
    vkCmdBindIndexBuffer(cmd, tree_indices_.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, tree_index_count_, stats_.tree_meshes, 0, 0, 0);
    stats_.draws++;
    stats_.triangles += std::uint64_t{tree_index_count_ / 3} * stats_.tree_meshes;
  }
  if (!cards.empty()) {
    const ImpostorParams params = {tree_capture_centre_radius_,
                                   glm::vec4(float(kTreeCaptureLevels), glm::radians(kTreeCaptureFirstDeg),
                                             glm::radians(kTreeCaptureStepDeg), tree_capture_half_z_)};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.tree_cards.get());
    vkCmdPushConstants(cmd, pipeline_layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof params, &params);
    VkBuffer vbuf = buffer->get();
    vkCmdBindVertexBuffers(cmd, 1, 1, &vbuf, &mesh_bytes);
    vkCmdDraw(cmd, 6, stats_.tree_cards, 0, 0);
    stats_.draws++;
    stats_.triangles += 2ull * stats_.tree_cards;
  }
}

void SceneRenderer::capture_tree_model(const assets::Mesh& model) {
  VkDevice dev = ctx_.device();
  const glm::vec3 bmin = model.bounds.min, bmax = model.bounds.max, centre = 0.5f * (bmin + bmax);
  float radius_xy = 0.0f;
  for (const auto& v : model.vertices)
    radius_xy = std::max(radius_xy, glm::length(glm::vec2(v.position - centre)));
  tree_capture_centre_radius_ = glm::vec4(centre, radius_xy);
  tree_capture_half_z_ = 0.5f * (bmax.z - bmin.z);
  constexpr std::uint32_t n = kTreeCapturePx, levels = kTreeCaptureLevels;
  // Every capture side by side in one target (a viewport each), one pass per mode.
  OffscreenTarget target(ctx_, {n * levels, n});
  struct CapturePush {
    glm::vec4 centre_radius, towards_camera;
    std::int32_t mode, pad[3];
  };
  constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  const VkPushConstantRange push = {kStages, 0, sizeof(CapturePush)};
  const auto no_set = make_set_layout(dev, {});
  const auto layout = make_pipeline_layout(dev, no_set.get(), std::span(&push, 1));
  PipelineDesc desc;
  desc.vertex = WIFIXR_SHADER(spv_tree_capture_vert);
  desc.fragment = WIFIXR_SHADER(spv_tree_capture_frag);
  desc.layout = layout.get();
  desc.bindings = {{0, sizeof(assets::MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.attributes = mesh_attributes();
  const auto pipeline = build_graphics_pipeline(dev, desc);
  std::array<std::vector<std::uint8_t>, 2> images;
  for (int mode = 0; mode < 2; ++mode) {
    const RenderTargetRef ref = target.ref();
    ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
      transition_image(
          cmd, ref.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
      transition_image(
          cmd, ref.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, 0,
          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
      VkClearValue clear{}, far{};
      clear.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // coverage 0 outside the tree
      far.depthStencil = {0.0f, 0};
      const auto color = cleared_attachment(ref.color_view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, clear);
      const auto depth = cleared_attachment(ref.depth_view, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, far);
      begin_rendering(cmd, ref.extent, color, &depth);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
      const VkDeviceSize zero = 0;
      VkBuffer vbuf = tree_vertices_.get();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vbuf, &zero);
      vkCmdBindIndexBuffer(cmd, tree_indices_.get(), 0, VK_INDEX_TYPE_UINT32);
      for (std::uint32_t k = 0; k < levels; ++k) {
        const float el = glm::radians(kTreeCaptureFirstDeg + kTreeCaptureStepDeg * float(k));
        const CapturePush pc = {tree_capture_centre_radius_,
                                glm::vec4(std::cos(el), 0.0f, std::sin(el), tree_capture_half_z_),
                                mode,
                                {}};
        const VkViewport viewport = {float(k * n), 0.0f, float(n), float(n), 0.0f, 1.0f};
        const VkRect2D scissor = {{std::int32_t(k * n), 0}, {n, n}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdPushConstants(cmd, layout.get(), kStages, 0, sizeof pc, &pc);
        vkCmdDrawIndexed(cmd, tree_index_count_, 1, 0, 0, 0);
      }
      vkCmdEndRendering(cmd);
    });
    images[mode] = target.read_color().pixels;
  }
  // One layer per capture. Texels hold coverage-weighted values (the clear is 0): a bilinear read
  // at the outline, divided by its coverage, mixes covered texels only. No mips (the cards read
  // level 0 only).
  std::array<std::vector<std::vector<std::uint8_t>>, 2> layers;
  std::array<std::vector<std::span<const std::uint8_t>>, 2> spans;
  for (int mode = 0; mode < 2; ++mode) {
    for (std::uint32_t k = 0; k < levels; ++k) {
      auto& layer = layers[mode].emplace_back(std::size_t{n} * n * 4);
      for (std::uint32_t y = 0; y < n; ++y)
        std::copy_n(&images[mode][(std::size_t{y} * n * levels + std::size_t{k} * n) * 4], n * 4,
                    &layer[std::size_t{y} * n * 4]);
    }
    for (const auto& layer : layers[mode]) spans[mode].emplace_back(layer);
  }
  tree_albedo_ = make_texture_rgba8(ctx_, n, n, spans[0], false, /*srgb=*/true, /*mipmapped=*/false);
  tree_normal_ = make_texture_rgba8(ctx_, n, n, spans[1], false, /*srgb=*/false, /*mipmapped=*/false);
}

void render_once(FrameRing& frames, SceneRenderer& renderer, const View& view, const RenderTargetRef& target,
                 const ScenePasses& passes) {
  frames.begin();
  renderer.record(frames, view, target, passes);
  frames.submit();
  frames.wait_all();
}

}  // namespace wifixr::render
