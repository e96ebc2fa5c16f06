/// @brief The PTF parameter block: one std140 uniform block shared by C++ and GLSL
/// (ptf/glsl/ptf_params.glsl).
///
/// Everything the paper's Fig. 9 panel tunes lives here, named with units. The block is pushed
/// into the frame's uniform arena every frame, so changing any field costs no pipeline rebuild
/// and no texture upload. Flags are int32 (0/1) because std140 has no bool.
///
/// Field model (see docs/VOLUME.md): the field of network i at ENU (x, y, z) is
/// `F_i(x, y) − k · (z − ground_z_m)` with F_i the layer (dBm, bilinear) and k = falloff_db_per_m.
/// Opacities are **per metre of ray**: a segment of length s with PTF opacity a contributes
/// `1 − (1 − a)^s`, so a 1 m uniform march composites the PTF's opacity as is (the paper's method)
/// and finer marches converge to the same image.
///
/// Frames: positions and the light direction are ENU metres (+x east, +y north, +z up).
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec4.hpp>

namespace wifixr::ptf {

inline constexpr int kMaxNetworks = 8;       ///< networks drawn at once (the paper showed up to 6)
inline constexpr int kMaxChannels = 16;      ///< channel colours/enables indexed by channel number 0..15
inline constexpr int kMaxMaskVertices = 16;  ///< mask polygon vertices (ENU metres, two per vec4)
inline constexpr int kUserVec4s = 16;        ///< user-PTF parameter slots (vec4s; see ptf_source.hpp)

/// Section 5 analytic PTFs (one at a time, on top of base/silhouette/specular/intersection).
enum class AnalyticMode : std::int32_t {
  kNone = 0,
  kThreshold = 1,     ///< ground value F_i ≥ threshold_dbm → color_above, else color_below
  kStrongest = 2,     ///< coloured by the enabled network with the highest F there
  kNotStrongest = 3,  ///< shaded color_above (red) only where the network is not the maximum
  kDifference = 4,    ///< network_a's surface coloured by F_a − F_b (color_above: a stronger)
};

enum class MaskMode : std::int32_t {
  kNone = 0,
  kPolygon = 1,     ///< inside mask_polygon_enu_m is shown; outside gets mask_action
  kConfidence = 2,  ///< a network's confidence ≥ mask_confidence_min is shown; below gets mask_action
};

enum class MaskAction : std::int32_t { kHide = 0, kGrey = 1 };

/// One network slot. `color` is linear RGB (a unused).
struct PtfNetwork {
  glm::vec4 color{1.0f};
  std::int32_t enabled = 0;
  std::int32_t channel = 0;  ///< WiFi channel number (1–14 for 2.4 GHz); 0 when unknown
  std::int32_t pad0_ = 0;
  std::int32_t pad1_ = 0;
};
static_assert(sizeof(PtfNetwork) == 32);
static_assert(offsetof(PtfNetwork, enabled) == 16);
static_assert(offsetof(PtfNetwork, channel) == 20);

/// The std140 block. Offsets are asserted below; ptf_params.glsl declares the same members in
/// the same order. Defaults are generic starting values (scenes override them).
struct PtfParams {
  // Isosurface (Fig. 9 "iso value", "width", "opacity").
  float iso_dbm = -70.0f;         ///< band centre
  float iso_width_db = 1.0f;      ///< band half-width: |field − iso| < width is inside
  float base_opacity = 0.6f;      ///< opacity per metre at the band centre (tent to 0 at the edges)
  float falloff_db_per_m = 1.0f;  ///< k: field drop per metre of height, > 0
  // Silhouette (paper Alg. 1): mu = 1 − |dot(view, normal)|.
  std::int32_t silhouette_on = 0;
  float silhouette_term = 0.6f;         ///< colour gain: colour += term · clamp(mu) · (1,1,1)
  float silhouette_band_bottom = 0.3f;  ///< mu clamped to [bottom, top] ...
  float silhouette_band_top = 0.95f;
  float silhouette_alpha_min = 0.0f;  ///< ... and mapped linearly to [alpha_min, alpha_max] added to opacity
  float silhouette_alpha_max = 0.9f;
  // Specular augmentation (paper Alg. 2): spec = max(dot(light, normal), 0)^shininess.
  std::int32_t specular_on = 0;
  float specular_term = 0.8f;  ///< opacity += spec · term (and colour += spec · term)
  float specular_shininess = 24.0f;
  // Intersection (paper Alg. 3).
  std::int32_t intersection_on = 0;
  std::int32_t intersection_same_channel = 0;              ///< count only networks on the same channel
  float intersection_opacity = 0.9f;                       ///< per metre
  glm::vec4 intersection_color{1.0f, 0.05f, 0.05f, 1.0f};  ///< linear RGB
  // March.
  float step_m = 1.0f;  ///< uniform step (the reference mode's and the accelerated mode's coarse step)
  /// Accelerated march: spacing of the PTF samples across a located band crossing (an even
  /// count, 2 … 48 per crossing). Smaller is closer to the converged image and slower.
  float refine_step_m = 0.5f;
  float opacity_stop = 0.98f;  ///< early termination when accumulated opacity reaches this
  float front_clip_m = 0.0f;   ///< nothing nearer than this distance from the eye is drawn
  float box_bottom_m = 0.0f;   ///< volume box heights (ENU z)
  float box_top_m = 60.0f;
  float ground_z_m = 0.0f;  ///< z at which the field equals the layer value
  float fov_y_deg = 60.0f;  ///< the panel's field of view (informational: the View carries the projection)
  glm::vec4 light_dir_enu{0.0f, 0.0f, 1.0f, 0.35f};  ///< xyz: unit vector towards the light; w: ambient share
  // Analytic PTFs (Section 5).
  std::int32_t analytic_mode = 0;  ///< AnalyticMode
  float threshold_dbm = -60.0f;
  std::int32_t network_a = 0;  ///< difference: F_a − F_b
  std::int32_t network_b = 1;
  glm::vec4 color_above{0.95f, 0.1f, 0.08f, 1.0f};
  glm::vec4 color_below{0.1f, 0.3f, 0.95f, 1.0f};
  float difference_range_db = 20.0f;  ///< |F_a − F_b| at which the difference colour saturates
  // Mask.
  std::int32_t mask_mode = 0;    ///< MaskMode
  std::int32_t mask_action = 0;  ///< MaskAction
  float mask_confidence_min = 0.5f;
  std::int32_t mask_vertex_count = 0;
  // Networks and channels.
  std::int32_t network_count = 0;           ///< slots in use (≤ kMaxNetworks)
  std::uint32_t channel_enable_mask = ~0u;  ///< bit c set: networks on channel c are shown
  std::int32_t color_by_channel = 0;  ///< 1: colour from channel_color[channel] instead of the network's
  glm::vec4 mask_polygon_enu_m[kMaxMaskVertices / 2]{};  ///< (x0, y0, x1, y1) per element, ENU metres
  glm::vec4 channel_color[kMaxChannels]{};
  PtfNetwork networks[kMaxNetworks]{};
  glm::vec4 user[kUserVec4s]{};  ///< user PTF parameters (ptf_source.hpp: slots, macros)
  /// Clip plane (ENU metres): the volume is kept where dot(xyz, p) ≥ w and hidden elsewhere, in
  /// every march mode. xyz is a unit normal pointing into the kept side (the slice tab's planes
  /// are vertical: z = 0); all zero (the default) keeps everything.
  glm::vec4 clip_plane_enu{0.0f};

  [[nodiscard]] bool network_shown(int i) const {
    if (i < 0 || i >= network_count || networks[i].enabled == 0) return false;
    const int c = networks[i].channel;
    return c < 0 || c >= 32 || ((channel_enable_mask >> c) & 1u) != 0;
  }
};

static_assert(offsetof(PtfParams, iso_dbm) == 0);
static_assert(offsetof(PtfParams, falloff_db_per_m) == 12);
static_assert(offsetof(PtfParams, silhouette_on) == 16);
static_assert(offsetof(PtfParams, silhouette_alpha_max) == 36);
static_assert(offsetof(PtfParams, specular_on) == 40);
static_assert(offsetof(PtfParams, specular_shininess) == 48);
static_assert(offsetof(PtfParams, intersection_on) == 52);
static_assert(offsetof(PtfParams, intersection_opacity) == 60);
static_assert(offsetof(PtfParams, intersection_color) == 64);
static_assert(offsetof(PtfParams, step_m) == 80);
static_assert(offsetof(PtfParams, front_clip_m) == 92);
static_assert(offsetof(PtfParams, box_bottom_m) == 96);
static_assert(offsetof(PtfParams, fov_y_deg) == 108);
static_assert(offsetof(PtfParams, light_dir_enu) == 112);
static_assert(offsetof(PtfParams, analytic_mode) == 128);
static_assert(offsetof(PtfParams, network_b) == 140);
static_assert(offsetof(PtfParams, color_above) == 144);
static_assert(offsetof(PtfParams, color_below) == 160);
static_assert(offsetof(PtfParams, difference_range_db) == 176);
static_assert(offsetof(PtfParams, mask_vertex_count) == 192);
static_assert(offsetof(PtfParams, network_count) == 196);
static_assert(offsetof(PtfParams, color_by_channel) == 204);
static_assert(offsetof(PtfParams, mask_polygon_enu_m) == 208);
static_assert(offsetof(PtfParams, channel_color) == 336);
static_assert(offsetof(PtfParams, networks) == 592);
static_assert(offsetof(PtfParams, user) == 848);
static_assert(offsetof(PtfParams, clip_plane_enu) == 1104);
static_assert(sizeof(PtfParams) == 1120);

/// The paper's Table 1 columns.
enum class PtfMix { kBase, kSpecular, kSilhouette, kSpecularSilhouette, kIntersection, kAll };
inline constexpr PtfMix kAllMixes[] = {PtfMix::kBase,         PtfMix::kSpecular,
                                       PtfMix::kSilhouette,   PtfMix::kSpecularSilhouette,
                                       PtfMix::kIntersection, PtfMix::kAll};
const char* mix_name(PtfMix mix);

/// The built-in PTF's feature switches packed as the shader's PTF_FEATURES specialization
/// constant (ptf.glsl): bit 0 silhouette, 1 specular, 2 intersection, bits 3–5 analytic mode,
/// 6–7 mask mode, bit 8 same-channel intersections only (0 while intersection is off), bits 9–12
/// network_count (the slots the shader's per-network loops run over), bits 13–20 which of those
/// networks are shown (bit 13 + i: network_shown(i)). −1 when a value is out of range: only the
/// generic pipeline (which reads the uniforms) may draw those params.
std::int32_t feature_key(const PtfParams& params);
/// Sets the silhouette/specular/intersection toggles for `mix` (other fields untouched).
void apply_mix(PtfParams& params, PtfMix mix);

/// The default per-channel colours (2.4 GHz channels 1–14 spread round the hue circle).
void set_default_channel_colors(PtfParams& params);

}  // namespace wifixr::ptf
