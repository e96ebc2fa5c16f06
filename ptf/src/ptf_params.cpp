// @brief Table-1 PTF mixes and default channel colours.
#include "ptf/ptf_params.hpp"

#include <cmath>
#include <glm/vec3.hpp>

namespace wifixr::ptf {

const char* mix_name(PtfMix mix) {
  switch (mix) {
    case PtfMix::kBase:
      return "base";
    case PtfMix::kSpecular:
      return "specular";
    case PtfMix::kSilhouette:
      return "silhouette";
    case PtfMix::kSpecularSilhouette:
      return "specular+silhouette";
    case PtfMix::kIntersection:
      return "intersection";
    case PtfMix::kAll:
      return "all";
  }
  return "?";
}

void apply_mix(PtfParams& p, PtfMix mix) {
  const bool spec = mix == PtfMix::kSpecular || mix == PtfMix::kSpecularSilhouette || mix == PtfMix::kAll;
  const bool silh = mix == PtfMix::kSilhouette || mix == PtfMix::kSpecularSilhouette || mix == PtfMix::kAll;
  const bool inter = mix == PtfMix::kIntersection || mix == PtfMix::kAll;
  p.specular_on = spec ? 1 : 0;
  p.silhouette_on = silh ? 1 : 0;
  p.intersection_on = inter ? 1 : 0;
}

void set_default_channel_colors(PtfParams& p) {
  for (int c = 0; c < kMaxChannels; ++c) {
    // Hue round the circle over channels 1..14; a simple HSV→RGB at full saturation/value.
    const float h = std::fmod(float(c - 1) / 14.0f + 1.0f, 1.0f) * 6.0f;
    const float x = 1.0f - std::fabs(std::fmod(h, 2.0f) - 1.0f);
    glm::vec3 rgb = h < 1   ? glm::vec3(1, x, 0)
                    : h < 2 ? glm::vec3(x, 1, 0)
                    : h < 3 ? glm::vec3(0, 1, x)
                    : h < 4 ? glm::vec3(0, x, 1)
                    : h < 5 ? glm::vec3(x, 0, 1)
                            : glm::vec3(1, 0, x);
    p.channel_color[c] = glm::vec4(rgb, 1.0f);
  }
}

std::int32_t feature_key(const PtfParams& p) {
  if (p.analytic_mode < 0 || p.analytic_mode > 7 || p.mask_mode < 0 || p.mask_mode > 3) return -1;
  if (p.network_count < 0 || p.network_count > kMaxNetworks) return -1;
  const bool intersection = p.intersection_on != 0;
  std::int32_t shown = 0;
  for (int i = 0; i < p.network_count; ++i) shown |= p.network_shown(i) ? 1 << i : 0;
  return (p.silhouette_on != 0 ? 1 : 0) | (p.specular_on != 0 ? 2 : 0) | (intersection ? 4 : 0) |
         (p.analytic_mode << 3) | (p.mask_mode << 6) |
         (intersection && p.intersection_same_channel != 0 ? 256 : 0) | (p.network_count << 9) |
         (shown << 13);
}

}  // namespace wifixr::ptf
