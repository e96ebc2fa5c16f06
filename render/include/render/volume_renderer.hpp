/// @brief The volume pass: ray-marched WiFi isosurfaces shaded by PTFs, after the scene passes.
///
/// Owns the GPU copies of one ptf::WifiLayers (an RGBA32F texture array packing four networks
/// per layer, plus a per-tile min/max table for empty-space skipping) and a full-screen
/// fragment pipeline that blends (premultiplied "over") into the scene's colour target while
/// sampling the scene depth: buildings occlude the volume.
///
/// Per pixel, the ray starts at the view's own eye (near plane; a camera inside the box is the
/// normal case) and is clipped to the volume box (grid rectangle × [box bottom, box top]), the
/// front clip distance and the scene depth. Three march modes:
///  - `reference`: uniform steps of `step_m` through the whole clipped ray (the paper's method);
///  - `accelerated`: walks a grid of skip tiles and keeps, per tile, only the part of the ray
///    whose height lies in some shown network's possible band heights there (from the tile's
///    per-network [min, max] of F, the iso band and the fall-off k: `[min F − iso − w,
///    max F − iso + w] / k` above ground); scans that at `step_m`, jumping where the tile's slope
///    bound proves no band can be reached, locates each band crossing inside its step (field
///    linear in the step) and integrates across it with an even number of PTF samples about
///    `refine_step_m` apart (docs/VOLUME.md, "The accelerated march");
///  - `floor`: one fetch per network per pixel at the box entry (the cheapest pass that looks
///    at every pixel and network; for benchmarks);
///  - `shells`: the accelerated march, only where the rasterizer finds the ray can meet a band:
///    a pre-pass draws one box per skip tile over the heights a shown network's band can reach
///    there (the walk's tile windows as geometry) into a per-pixel ray interval (first entry,
///    last exit) and a coverage mask; the march runs inside that interval, and pixels no box
///    covers fail the depth test against the mask, so they cost no shading work
///    (docs/VOLUME.md, "Band shells"). Falls back to `accelerated` on a device without blending
///    of RG32F attachments and in the compute variant.
///
/// Layout contract: on entry the target's colour is COLOR_ATTACHMENT_OPTIMAL and depth
/// DEPTH_ATTACHMENT_OPTIMAL (as SceneRenderer::record leaves them); on exit the same.
/// The depth image must have SAMPLED usage.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/background_worker.hpp"
#include "common/result.hpp"
#include "ptf/ptf_compiler.hpp"
#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"
#include "render/frame_ring.hpp"
#include "render/gpu_resources.hpp"
#include "render/pipeline_builder.hpp"
#include "render/render_target.hpp"
#include "render/variant_cache.hpp"
#include "render/view.hpp"
#include "render/vk_context.hpp"

namespace wifixr::render {

/// The shader's MARCH_MODE specialization constant: each mode is its own pipeline, so no mode
/// pays for another's code (lavapipe executes both sides of every branch).
/// kShellsHalf is kShells with one ray per 2×2 pixels (pixel (2i, 2j)'s own ray, depth and shell
/// interval) into an offscreen RGBA16F image; the other pixels take the mean of the two or four
/// rays around them that stop where theirs does, and where that cannot hold (a depth edge with no
/// such ray, rays that differ by more than VolumeOptions::upsample_max_step, the area's last row
/// or column) their own ray is marched at full resolution (docs/VOLUME.md, "Half resolution").
enum class MarchMode : std::int32_t {
  kReference = 0,
  kAccelerated = 1,
  kFloor = 2,
  kShells = 3,
  kShellsHalf = 4,
};
inline constexpr std::size_t kMarchModes = 5;
const char* march_mode_name(MarchMode mode);

/// Whether `eye_enu` (ENU m) lies inside the volume box of `layers` and `params` (the grid's
/// rectangle × [box_bottom_m, box_top_m]): the walking case, where rays start among the bands
/// and march far through them, so kShellsHalf pays; from above the box the view holds more
/// small detail (trees, thin shells) and kShells costs no more.
bool eye_inside_volume_box(glm::vec3 eye_enu, const ptf::WifiLayers& layers, const ptf::PtfParams& params);
/// The shells march for `views` by that rule (the walkthrough's `--volume-resolution auto`):
/// kShellsHalf while any of their eyes is inside the volume box, else kShells.
MarchMode walking_shells_mode(std::span<const View> views, const ptf::WifiLayers& layers,
                              const ptf::PtfParams& params);

/// The "view count" that names kShellsHalf's march of the marked pixels' list (one view per entry,
/// no colour attachment; see VolumeRenderer::record_half_resolution) among the march pipelines.
inline constexpr std::uint32_t kMarkedListViews = 3;
/// One PTF's march pipelines by [mode][view count − 1] (view counts 1, 2 and kMarkedListViews); an
/// empty one is built on first use.
using MarchPipelines = std::array<std::array<DeviceHandle<VkPipeline>, kMarkedListViews>, kMarchModes>;

struct VolumeOptions {
  std::uint32_t tile_cells = 2;  ///< grid cells per skip tile side
  VkFormat color_format = VK_FORMAT_R8G8B8A8_SRGB;
  /// Run the march as a compute pass (8×8 workgroups into an RGBA16F image, then a full-screen
  /// blend) instead of the full-screen fragment pass. Same pixels; kept to measure which is
  /// faster on a driver (on lavapipe the fragment pass is, see docs/VOLUME.md).
  bool compute = false;
  /// Variants of the built-in PTF's pipelines with its feature switches fixed (ptf::feature_key:
  /// silhouette, specular, intersection, analytic and mask mode, the networks shown), so the
  /// driver drops the code of the features that are off. The generic pipeline (reads the switches
  /// from the uniforms, draws any setting, same pixels) draws until the variant for the current
  /// switches exists.
  enum class Variants {
    kOff,         ///< the generic pipeline only
    kBackground,  ///< built on a worker thread when first needed (no frame waits)
    kInFrame,     ///< built inside the record() that first needs one (deterministic; benchmarks)
  };
  Variants variants = Variants::kBackground;
  /// Built variants kept at most; the least recently drawn goes first (once its frames are done).
  std::size_t max_variants = 48;
  /// MarchMode::kShellsHalf: the largest difference (any premultiplied channel, 0..1) between the
  /// rays a pixel is interpolated from; beyond it the pixel is marched itself. (0.02 marked most
  /// pixels of a shaded dome for 0.3 dB more on the goldens' views than 0.1, at 1.2x the time.)
  float upsample_max_step = 0.1f;
  /// MarchMode::kShellsHalf: rays interpolated must stop (at the scene depth) at most this far
  /// from the pixel's own (m): rays a metre apart integrate different lengths of a band near the
  /// ground (0.3 m measured 35 dB on the exterior golden view at 192×144, 0.05 m 38 dB).
  float upsample_max_depth_m = 0.05f;
};

/// The volume fragment shader as user PTFs are spliced into (volume.frag + volume_march.glsl +
/// the ptf GLSL library, embedded at build time). Give it to a ptf::PtfCompiler.
ptf::HostShader volume_ptf_host();

/// A PTF's march pipeline built ahead of its swap (VolumeRenderer::prepare_user_ptf /
/// prepare_builtin_ptf); handed to VolumeRenderer::install_ptf at a frame boundary. Move-only;
/// destroying one that was never installed destroys its pipeline (no frame used it).
class PreparedPtf {
 public:
  /// The user PTF's content key; empty for the built-in PTF.
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  friend class VolumeRenderer;
  /// The mode record() will use (shells, or reference for `@march every_sample`) for one
  /// view, and for two when the renderer had drawn both eyes in one pass.
  MarchPipelines pipelines_;
  PipelineDesc desc_;
  std::shared_ptr<const std::vector<std::uint32_t>> spirv_;  ///< what desc_ points into (null: built-in)
  std::string key_;
  bool every_sample_ = false;
};

/// Layers packed for the volume's images, CPU only (VolumeRenderer::pack_layers, any thread):
/// the field (4 networks per RGBA32F layer: values, then confidence) and the skip-tile table of
/// `tile_cells`-cell tiles. set_layers(frames, PackedLayers) only copies them to the device.
struct PackedLayers {
  ptf::WifiLayers layers;
  std::uint32_t tile_cells = 0;
  std::uint32_t packed_layers = 0;  ///< RGBA layers of values (as many of confidence)
  std::uint32_t tiles_x = 0, tiles_y = 0;
  std::vector<float> field;             ///< nx · ny · 4 texels per layer, 2 · packed_layers layers
  std::vector<std::uint32_t> tiles;     ///< tiles_x · tiles_y · 4 texels per layer, 3 layers (RGBA32UI)
  std::uint32_t gradient_layers = 0;    ///< RGBA16F layers of (dF/dx, dF/dy) pairs: networks 2L, 2L + 1
  std::vector<std::uint16_t> gradient;  ///< (2 nx − 1) · (2 ny − 1) · 4 halves per layer (half-cell grid)
};

class VolumeRenderer {
 public:
  /// Validates `layers` and packs them for a renderer whose VolumeOptions::tile_cells is
  /// `tile_cells` (the CPU half of set_layers: the tile table is most of its time). Thread-safe.
  static Result<PackedLayers> pack_layers(ptf::WifiLayers layers, std::uint32_t tile_cells);

  /// Validates and uploads `layers` (blocking). `ctx` is observed and must outlive the renderer.
  static Result<std::unique_ptr<VolumeRenderer>> create(VulkanContext& ctx, const ptf::WifiLayers& layers,
                                                        const VolumeOptions& options = {});
  ~VolumeRenderer();
  VolumeRenderer(const VolumeRenderer&) = delete;
  VolumeRenderer& operator=(const VolumeRenderer&) = delete;

  /// Records the volume pass into `frames.current().cmd` after the scene passes. `params` is
  /// copied into this frame's uniform arena (no upload, no rebuild). Params must have passed
  /// ptf::validate_params for these layers (a contract; checked by `check`).
  void record(FrameRing& frames, const View& view, const RenderTargetRef& target,
              const ptf::PtfParams& params, MarchMode mode = MarchMode::kShells);
  /// Multiview: both eyes (`views.size()` = `target.layers`, 1 or 2) in one pass; view i reads
  /// depth layer i and takes its rays and view-dependent PTF terms from `views[i]`'s own eye.
  void record(FrameRing& frames, std::span<const View> views, const RenderTargetRef& target,
              const ptf::PtfParams& params, MarchMode mode = MarchMode::kShells);

  /// Swaps the march's PTF for a user PTF compiled against volume_ptf_host(), from the next
  /// record() on. Builds the pipeline now; the old pipeline is handed to `frames.defer`, so
  /// frames in flight finish with it and it is destroyed once they have completed (no frame is
  /// dropped, nothing leaks). A PTF declaring `@march every_sample` makes record() use the
  /// reference march whatever mode it is asked for. On failure the current PTF stays.
  /// Fragment pass only: refused when VolumeOptions::compute is set.
  Status set_user_ptf(FrameRing& frames, const ptf::CompiledPtf& compiled);
  /// Back to the built-in PTF (same deferred destruction).
  void use_builtin_ptf(FrameRing& frames);

  /// The two halves of set_user_ptf / use_builtin_ptf, so the pipeline build (hundreds of ms on
  /// lavapipe) can run on a worker thread while frames go on. prepare_* only builds (Vulkan
  /// pipeline creation needs no external synchronisation here: no pipeline cache) and reads
  /// nothing record() changes, so it may run on any thread concurrently with record(); the
  /// renderer must outlive the call. install_ptf (render thread, between frames) swaps it in,
  /// the old pipelines through `frames.defer`.
  [[nodiscard]] Result<PreparedPtf> prepare_user_ptf(const ptf::CompiledPtf& compiled) const;
  [[nodiscard]] Result<PreparedPtf> prepare_builtin_ptf() const;
  void install_ptf(FrameRing& frames, PreparedPtf prepared);
  /// Content key of the user PTF in use; empty for the built-in.
  [[nodiscard]] const std::string& user_ptf_key() const { return user_key_; }

  /// Replaces the uploaded layers (a what-if result, say; any grid, 1..kMaxNetworks networks)
  /// from the next record() on. Call after frames.begin(), before this frame's record(): the
  /// copies are recorded into the frame's command buffer (no wait on frames in flight); the old
  /// images and the staging buffers go to `frames.defer`. Params recorded afterwards must be
  /// valid for the new layers (ptf::bind_networks). On failure the old layers stay.
  Status set_layers(FrameRing& frames, const ptf::WifiLayers& layers);
  /// The same for layers packed ahead (pack_layers, e.g. on a worker): only the device copies
  /// remain. Packed for another tile size, they are packed again here.
  Status set_layers(FrameRing& frames, PackedLayers packed);
  [[nodiscard]] const VolumeOptions& options() const { return options_; }

  /// ptf::validate_params against the uploaded layers.
  [[nodiscard]] Status check(const ptf::PtfParams& params) const;

  [[nodiscard]] const ptf::WifiLayers& layers() const { return layers_; }
  /// The field image the march samples (RGBA32F array: packed_layers() layers of values, four
  /// networks each, then as many of confidence; SHADER_READ_ONLY_OPTIMAL), for passes that show
  /// the same field (SliceRenderer). Bind it per frame: set_layers replaces it.
  [[nodiscard]] VkImageView field_view() const { return field_.view(); }
  [[nodiscard]] std::uint32_t packed_layers() const { return packed_layers_; }

  /// Whether the built-in PTF's feature variant for `params` in `mode` for `views` views is built
  /// (record() then draws with it).
  [[nodiscard]] bool feature_variant_ready(const ptf::PtfParams& params, MarchMode mode,
                                           std::uint32_t views = 1);
  /// Blocks until the variant builds started so far are done (tests, benchmarks).
  void wait_for_variants();
  /// Feature variants built and kept now (at most VolumeOptions::max_variants).
  [[nodiscard]] std::size_t variant_count();

 private:
  VolumeRenderer(VulkanContext& ctx, const PackedLayers& packed, const VolumeOptions& options);
  /// Builds field_, tiles_ and gradient_ (and their counts) from `packed`: a blocking upload when
  /// `cmd` is null, else recorded into `cmd` with the staging buffers appended to `staging`.
  void upload(const PackedLayers& packed, VkCommandBuffer cmd = VK_NULL_HANDLE,
              std::vector<std::shared_ptr<Buffer>>* staging = nullptr);
  /// A descriptor set of `layout` for this frame, from pool_, freed once the frame completes.
  VkDescriptorSet frame_set(FrameRing& frames, VkDescriptorSetLayout layout);
  /// The band shells' per-view images of `extent` (the target's image size) × `views` layers (made
  /// again when either changes).
  struct ShellTargets;
  /// `slot` 0: the target's resolution, 1: the half-resolution march's.
  std::shared_ptr<ShellTargets> shell_targets(FrameRing& frames, VkExtent2D extent, std::uint32_t views,
                                              std::size_t slot = 0);
  /// The shell boxes for `params` (one per skip tile where a shown network's band can lie: ENU
  /// min and max corners, vec4 each), rebuilt on the CPU from the tile bounds when the band, the
  /// fall-off, the box or the shown set changed; the old buffer goes to `frames.defer`.
  struct ShellBoxes {
    std::shared_ptr<Buffer> buffer;  ///< host-visible vertex buffer; null when there are none
    std::uint32_t count = 0;
    std::array<float, 6> band{};  ///< iso, width, k, ground, box bottom, box top it was built for
    std::uint32_t shown = 0;      ///< bit i: network i shown
    bool valid = false;
  };
  const ShellBoxes& shell_boxes(FrameRing& frames, const ptf::PtfParams& params);
  /// Records the shell pre-pass of every view into the shell targets' [0, extent) pixels (left
  /// sampled / tested).
  /// sampled / tested), with `viewport` instead of the extent's when given (the half-resolution
  /// path's, shifted so that texel (i, j) samples the ray of pixel (2i, 2j)).
  void record_shell_prepass(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::uint32_t> offsets,
                            const ShellTargets& shells, const ShellBoxes& boxes, std::uint32_t views,
                            VkExtent2D extent, const VkViewport* viewport = nullptr);
  /// Records the half-resolution shells march of `views` into `target` (MarchMode::kShellsHalf):
  /// pre-pass and march at half size, the refinement mask, the full-size march of the marked
  /// pixels, and the upsampling blend over the scene. The scene depth must be sampled already.
  /// `near_m`: the views' near plane (reversed Z). Uniform offsets: the view block with pixel
  /// pitch 2, the one with pitch 1 over the half-size intervals (mode.w = 1), and the PTF block.
  struct HalfTargets;
  void record_half_resolution(FrameRing& frames, const RenderTargetRef& target, const ptf::PtfParams& params,
                              std::uint32_t views, float near_m, std::uint32_t low_view_offset,
                              std::uint32_t marked_view_offset, std::uint32_t ptf_offset);
  /// The march's descriptor set for this frame (frame_set), with this frame's uniform buffer;
  /// `marked_image` (GENERAL layout) and `marked_list`: kShellsHalf's list march (else placeholders).
  VkDescriptorSet frame_descriptor_set(FrameRing& frames, VkImageView depth_view, VkImageView shell_view,
                                       VkImageView marked_image = VK_NULL_HANDLE,
                                       VkBuffer marked_list = VK_NULL_HANDLE);
  /// kShellsHalf's upsampling (with the refinement mask) and its blend over the scene, for 1 or 2
  /// views (built on first use).
  VkPipeline refine_mask_pipeline(std::uint32_t views);
  VkPipeline half_composite_pipeline(std::uint32_t views);
  /// The full-screen blending pipeline for 1 or 2 views: the march in `mode` (built on first use;
  /// the feature variant for `params` when there is one), or the compute variant's composite.
  VkPipeline blend_pipeline(FrameRing& frames, MarchMode mode, std::uint32_t views,
                            const ptf::PtfParams& params);
  /// The built-in PTF's feature variant for (key, mode, views), or null while it is not built
  /// (starting its build: on the worker, or now with Variants::kInFrame). Starting one when
  /// max_variants are kept hands the least recently drawn to `frames` to destroy.
  VkPipeline feature_variant(FrameRing& frames, std::int32_t key, MarchMode mode, std::uint32_t views);
  /// The compute variant's march in `mode` (built on first use).
  VkPipeline compute_pipeline(MarchMode mode);

  VulkanContext& ctx_;
  ptf::WifiLayers layers_;
  VolumeOptions options_;
  std::uint32_t packed_layers_ = 1;
  std::uint32_t tiles_x_ = 1, tiles_y_ = 1;  ///< skip tiles
  Image field_;  ///< RGBA32F array: [0, packed) values, [packed, 2·packed) confidence
  /// RGBA32UI array, one texel per skip tile: per-network half (min, max) of F (layers 0–1) and
  /// the slope bound (layer 2); for all networks, so enabling or disabling one needs no upload.
  Image tiles_;
  /// RGBA16F array on the half-cell grid: per network (dF/dx, dF/dy), dB per metre, two networks
  /// a layer (PackedLayers::gradient).
  Image gradient_;
  DeviceHandle<VkSampler> linear_, nearest_;
  DeviceHandle<VkDescriptorSetLayout> set_layout_;
  /// Shared with the FrameRing deletions that free this renderer's per-frame sets, so a ring
  /// that finishes after the renderer is gone still frees into a live pool.
  std::shared_ptr<DeviceHandle<VkDescriptorPool>> pool_;
  DeviceHandle<VkPipelineLayout> layout_;
  MarchPipelines march_;  ///< fragment march of the PTF in use (unused when options_.compute)
  /// Builds `desc` (and its multiview copy when multiview has been used) into a PreparedPtf.
  Result<PreparedPtf> prepare(const PipelineDesc& desc,
                              std::shared_ptr<const std::vector<std::uint32_t>> spirv, std::string key,
                              bool every_sample, const std::string& where) const;
  std::atomic<bool> multiview_used_{false};  ///< a multiview pass was recorded (prepare builds that copy too)
  std::shared_ptr<const std::vector<std::uint32_t>> user_spirv_;
  std::string user_key_;       ///< user PTF in march_ (empty: built-in)
  bool every_sample_ = false;  ///< user PTF declared `@march every_sample`
  // Band shells: the pre-pass pipeline (one view per draw), this size's targets, and a 1×1
  // interval image that keeps binding 7 complete in the other modes.
  bool shells_supported_ = false;
  DeviceHandle<VkPipelineLayout>
      shell_layout_;  ///< set 0 as the march's, plus the view index (push constant)
  DeviceHandle<VkPipeline> shell_prepass_;
  Buffer shell_indices_;  ///< the 36 indices of a box's 12 triangles
  /// Per skip tile and network (tile-major, `tile_networks_` a tile): the tile table's (min, max)
  /// of F, as the shader unpacks them.
  std::vector<glm::vec2> tile_bounds_;
  std::uint32_t tile_networks_ = 0;
  ShellBoxes shell_boxes_;
  std::array<std::shared_ptr<ShellTargets>, 2> shells_;  ///< by shell_targets' slot
  // MarchMode::kShellsHalf: the upsampling with its refinement mask and the blend of the result
  // (by view count − 1, built on first use), and the images between the passes.
  DeviceHandle<VkDescriptorSetLayout> upsample_set_layout_;
  DeviceHandle<VkPipelineLayout> upsample_layout_;
  std::array<DeviceHandle<VkPipeline>, 2> refine_mask_, half_composite_;
  std::shared_ptr<HalfTargets> half_targets_;
  Image shell_placeholder_;
  // Keep bindings 6 (storage image) and 8 (the marked pixels' list) of the march's set complete
  // where the pass writes no list.
  Image storage_placeholder_;
  Buffer list_placeholder_;
  // The blend of an RGBA16F volume image over the scene (the compute variant's, kShellsHalf's);
  // the compute variant's image.
  DeviceHandle<VkDescriptorSetLayout> composite_set_layout_;
  DeviceHandle<VkPipelineLayout> composite_layout_;
  std::array<DeviceHandle<VkPipeline>, kMarchModes> compute_march_;
  std::array<DeviceHandle<VkPipeline>, 2> composite_;  ///< by view count − 1
  std::shared_ptr<Image> scratch_;
  /// The blending pipeline's description without mode and view mask (the march's, or the
  /// composite's), from which the missing variants are built.
  PipelineDesc blend_pass_;
  /// Feature variants of the built-in PTF by (feature key, mode, views): built, building or
  /// failed (kept, not retried, until evicted). Entries stay valid for the built-in PTF across
  /// PTF swaps; guarded by the mutex.
  using VariantKey = std::tuple<std::int32_t, MarchMode, std::uint32_t>;
  std::mutex variants_mutex_;
  VariantCache<VariantKey, DeviceHandle<VkPipeline>> variants_;
  std::unique_ptr<BackgroundWorker> variant_worker_;  ///< last: joined before the rest goes
};

}  // namespace wifixr::render
