/// @brief The paper's scene passes (Fig. 1 a–d): sky, buildings, map quad, instanced trees.
///
/// Owns the GPU copies of one assets::Scene and the pipelines that draw it. `record` draws one
/// view, or both eyes in one pass with VK_KHR_multiview (a 2-layer target, layer i = view i),
/// into a RenderTargetRef: colour cleared, depth cleared to 0 (reversed Z), then buildings, map
/// and trees (near ones as the mesh, distant ones as impostor cards: TreeLod), and the sky last, only where
/// their depth is still 0 (the pixels of the paper's order, sky first, without shading the covered ones). The
/// depth image is left holding the scene depth for the volume pass. Single-view and multiview passes run the
/// same shaders (each view's matrices indexed by gl_ViewIndex), so they give the same pixels.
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
  std::uint32_t tree_instances = 0;  ///< drawn in at least one view (after culling)
  std::uint32_t tree_meshes = 0;     ///< drawn as the mesh in at least one view
  std::uint32_t tree_cards = 0;      ///< drawn as an impostor card in at least one view
};

/// Level of detail of the trees. A tree whose height on screen (its height in metres times the
/// view's focal length in pixels, over the distance in metres from the eye to its bounding
/// sphere's centre) is below `switch_px` in a view, and which stands farther than
/// `min_distance_heights` of its own heights from the eye, is drawn there as an impostor card: one quad
/// facing that view's eye, covering the outline of the model's bounding cylinder, textured with a
/// capture of the tree model (albedo, normal and depth, rendered once when the renderer is built,
/// at kTreeCaptureLevels elevations), alpha-tested, lit by the mesh's lighting (lighting.glsl:
/// sun, ambient, haze) and written at the captured surface's depth. Each view decides for itself
/// (each eye of a stereo pair, in the multiview and the per-view path alike, so both give the
/// same pixels). The captures take the model as symmetric about its vertical axis (the generated
/// tree is; an asymmetric model shows its side seen from +x at every azimuth).
/// Why: lavapipe draws the mesh's triangles on one thread (vertex shading, setup, binning), and
/// that cost hardly depends on the size on screen; a card is 2 triangles and costs by its pixels.
struct TreeLod {
  bool enabled = true;
  /// Pixels of tree height below which a view draws the card. At 48 the card differs from the
  /// mesh at the switch in at most ~6% of the tree's pixels by more than 32 levels (silhouette
  /// steps), a mean of ≤ 6 levels (test_scene_goldens.cpp, TreeCardMatchesTheMeshAtTheSwitch).
  float switch_px = 48.0f;
  /// Nearer than this many of its heights a tree stays the mesh whatever its size on screen: a
  /// flat card cannot show the perspective of a near tree (its front nearer than its outline), and
  /// on a small target (a 192² test eye) 48 px of tree stand under 2 heights away.
  float min_distance_heights = 6.0f;
};
/// Captures of the tree model: kTreeCaptureLevels elevations in the model's unscaled frame (an
/// instance's crown/height ratio changes the elevation its eye sees), from kTreeCaptureFirstDeg
/// in steps of kTreeCaptureStepDeg; each kTreeCapturePx² texels over the bounding cylinder's
/// outline. The cards sample only the finest level: at every size they then take the capture's
/// texel under each pixel centre, as the rasterizer takes the mesh's (mipmaps grew distant trees).
inline constexpr std::uint32_t kTreeCaptureLevels = 17;
inline constexpr float kTreeCaptureFirstDeg = -30.0f;
inline constexpr float kTreeCaptureStepDeg = 7.5f;
inline constexpr std::uint32_t kTreeCapturePx = 128;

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
  /// Impostor cards for distant trees (TreeLod; on by default, off draws every tree as the mesh).
  void set_tree_lod(const TreeLod& lod) { tree_lod_ = lod; }
  [[nodiscard]] const TreeLod& tree_lod() const { return tree_lod_; }

 private:
  struct Pipelines;
  std::unique_ptr<Pipelines> build_pipelines(std::uint32_t view_mask) const;
  VkDescriptorSet write_descriptor_set(FrameRing& frames);
  /// Culls the trees against `views`, chooses mesh or card per view (each instance carries a view
  /// mask) and draws both lists from one instance buffer per call. `height_px`: the target's.
  void record_trees(FrameRing& frames, VkCommandBuffer cmd, std::span<const View> views,
                    std::uint32_t height_px, const Pipelines& pipes);
  /// Renders the tree model's captures (albedo and normal) into tree_albedo_ / tree_normal_.
  void capture_tree_model(const assets::Mesh& model);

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
  TreeLod tree_lod_;
  Image tree_albedo_;  ///< kTreeCaptureLevels layers (sRGB albedo), coverage in alpha
  Image tree_normal_;  ///< kTreeCaptureLevels layers (UNORM: 0.5 + 0.5 normal.xy, depth), coverage in alpha
  glm::vec4 tree_capture_centre_radius_{0.0f, 0.0f, 0.5f, 0.5f};  ///< model units: bounding cylinder
  float tree_capture_half_z_ = 0.5f;                              ///< its half-height (model units)
  DeviceHandle<VkSampler> card_sampler_;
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
