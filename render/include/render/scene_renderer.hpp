/// @brief The paper's scene passes (Fig. 1 a–d): sky, buildings, map quad, instanced trees.
///
/// Owns the GPU copies of one assets::Scene and the pipelines that draw it. `record` draws one
/// view, or both eyes in one pass with VK_KHR_multiview (a 2-layer target, layer i = view i),
/// into a RenderTargetRef: colour cleared, depth cleared to 0 (reversed Z), then buildings, map
/// and trees, and the sky last, only where their depth is still 0 (the pixels of the paper's
/// order, sky first, without shading the covered ones). The depth image is left holding the
/// scene depth for the volume pass.
/// Single-view and multiview passes run the same shaders (each view's matrices indexed by
/// gl_ViewIndex), so they give the same pixels.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <span>

#include "assets/scene/scene.hpp"
#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

/// Which passes to draw (the golden tests render each alone).
struct ScenePasses {
  bool sky = true;
  bool buildings = true;
  bool map = true;
  bool trees = true;
};

/// Draw-call statistics of the last `record`, for tests and benchmarks.
struct SceneStats {
  std::uint32_t draws = 0;
  std::uint64_t triangles = 0;
  std::uint32_t tree_instances = 0;  ///< drawn (after culling)
};

class SceneRenderer {
 public:
  /// Uploads `scene` (blocking) and builds pipelines for the given attachment formats.
  /// `ctx` is observed and must outlive the renderer; `scene` is not referenced afterwards.
  SceneRenderer(VulkanContext& ctx, const assets::Scene& scene,
                VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB,
                VkFormat depth_format = VK_FORMAT_D32_SFLOAT);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Records the passes into `frames.current().cmd` (between FrameRing::begin and submit).
  void record(FrameRing& frames, const View& view, const RenderTargetRef& target,
              const ScenePasses& passes = {});
  /// Multiview: `views.size()` (1 or 2) views into a target with as many layers, in one pass.
  void record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
              const ScenePasses& passes = {});

  [[nodiscard]] const SceneStats& last_stats() const { return stats_; }
  /// Trees whose bounding sphere lies outside every view's frustum are not drawn (on by default;
  /// off draws every tree, the baseline benchmarks compare with). No pixel changes either way.
  void set_tree_culling(bool on) { cull_trees_ = on; }

 private:
  struct Pipelines;
  std::unique_ptr<Pipelines> build_pipelines(std::uint32_t view_mask) const;
  VkDescriptorSet write_descriptor_set(FrameRing& frames);
  /// Culls the trees against `views` and draws the rest (one instance buffer per call).
  void record_trees(FrameRing& frames, VkCommandBuffer cmd, std::span<const View> views, VkPipeline pipeline);

  VulkanContext& ctx_;
  VkFormat color_format_;
  VkFormat depth_format_;
  glm::vec3 sun_dir_enu_{0.0f, 0.0f, 1.0f};
  bool has_cubemap_ = false;

  Buffer building_vertices_, building_indices_;
  std::uint32_t building_index_count_ = 0;
  Buffer map_vertices_;
  Image map_texture_;
  Buffer tree_vertices_, tree_indices_;
  std::uint32_t tree_index_count_ = 0;
  struct TreeInstanceCpu;
  std::vector<TreeInstanceCpu> trees_;  ///< every instance with its bounding sphere (ENU m)
  bool cull_trees_ = true;
  Image sky_cube_;
  DeviceHandle<VkSampler> sampler_;

  DeviceHandle<VkDescriptorSetLayout> set_layout_;
  DeviceHandle<VkPipelineLayout> pipeline_layout_;
  std::unique_ptr<Pipelines> pipelines_;            ///< single view
  std::unique_ptr<Pipelines> multiview_pipelines_;  ///< both eyes (view mask 0b11), built on first use
  SceneStats stats_;
};

/// Convenience for one-off headless frames: begin a frame, record, submit, wait.
void render_once(FrameRing& frames, SceneRenderer& renderer, const View& view, const RenderTargetRef& target,
                 const ScenePasses& passes = {});

}  // namespace wifixr::render
