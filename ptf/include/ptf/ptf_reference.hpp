/// @brief CPU reference (GLM) of the GLSL PTF library (ptf/glsl/ptf.glsl) and of the reference ray march.
///
/// Same maths, same order of operations as the shaders, in single precision, so tests can
/// check the GPU against it and check the PTFs themselves at known inputs.
#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "ptf/ptf_params.hpp"
#include "ptf/wifi_layers.hpp"

namespace wifixr::ptf {

/// The inputs every PTF is written against (mirrors `PtfSample` in ptf.glsl).
struct PtfSample {
  glm::vec3 position_enu_m{0.0f};
  glm::vec3 view_dir{0.0f, 0.0f, -1.0f};           ///< unit, from *this view's* eye to the sample
  glm::vec3 light_dir{0.0f, 0.0f, 1.0f};           ///< unit, towards the light
  std::array<float, kMaxNetworks> value_dbm{};     ///< field: F_i − k (z − ground)
  std::array<float, kMaxNetworks> ground_dbm{};    ///< F_i(x, y), the layer beneath the sample
  std::array<glm::vec3, kMaxNetworks> gradient{};  ///< field gradient, dB/m (z = −k)
  std::array<float, kMaxNetworks> confidence{};    ///< 0..1 (1 when the bake gave none)
  float mask = 1.0f;                               ///< 1 inside the mask polygon (or no polygon), 0 outside
};

/// Colour (linear RGB, not premultiplied) and opacity per metre.
struct PtfOutput {
  glm::vec3 color{0.0f};
  float opacity = 0.0f;
};

/// |field − iso| < width for a shown network.
bool in_band(const PtfParams& p, const PtfSample& s, int network);

/// Silhouette opacity and colour terms for one unit normal (Alg. 1); `mu_out` gets 1 − |v·n|.
/// Returned: x = opacity added (before band weighting), y = colour gain added (grey).
glm::vec2 silhouette_terms(const PtfParams& p, const glm::vec3& view_dir, const glm::vec3& normal,
                           float* mu_out = nullptr);

/// Specular term spec = max(dot(light, n), 0)^shininess (Alg. 2), before the μ_spec gain.
float specular_term(const PtfParams& p, const glm::vec3& light_dir, const glm::vec3& normal);

/// True when the sample is inside the bands of ≥ 2 shown networks (same channel only when
/// intersection_same_channel); `weight_out` gets the smallest band weight of the best pair.
bool intersection_hit(const PtfParams& p, const PtfSample& s, float* weight_out = nullptr);

/// The full built-in PTF: base + optional silhouette, specular, intersection, analytic, mask.
PtfOutput evaluate(const PtfParams& p, const PtfSample& s);

/// Point-in-polygon (even-odd) against the params' mask polygon, ENU metres.
bool inside_mask_polygon(const PtfParams& p, float x, float y);

/// Builds the PTF inputs at ENU `pos` from the layers (bilinear F, central-difference
/// gradient with half a cell, confidence), as the shader does.
PtfSample make_sample(const PtfParams& p, const WifiLayers& layers, const glm::vec3& pos,
                      const glm::vec3& eye, const glm::vec3& light_dir);

/// A CPU reference ray march of one view (the GPU's *reference* mode): premultiplied RGBA
/// (linear) per pixel, row 0 at the top. `inv_view_proj` maps Vulkan clip space to ENU; rays
/// start at the near plane (depth 1, reversed Z) and stop at the box, the front clip, or
/// `scene_depth` (reversed-Z depth per pixel, may be empty for none) and `opacity_stop`.
struct CpuView {
  glm::mat4 inv_view_proj{1.0f};
  glm::vec3 eye_enu_m{0.0f};
  glm::vec3 forward_enu{0.0f, 1.0f, 0.0f};
  float near_m = 0.1f;
};
std::vector<glm::vec4> cpu_reference_march(const PtfParams& p, const WifiLayers& layers, const CpuView& view,
                                           std::uint32_t width, std::uint32_t height,
                                           const std::vector<float>& scene_depth = {});

}  // namespace wifixr::ptf
