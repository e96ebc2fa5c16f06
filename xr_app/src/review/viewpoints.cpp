// @brief Viewpoints: save, restore, describe.
#include "review/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/trigonometric.hpp>
#include <iterator>

namespace wifixr::app {

Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers) {
  Viewpoint vp{stage, walking, params, {}};
  for (const auto& n : layers.networks) vp.networks.push_back(n.name);
  return vp;
}

ptf::PtfParams restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                               const ptf::WifiLayers& layers) {
  bool same =
      vp.networks.size() == layers.networks.size() && vp.params.network_count == current.network_count;
  for (std::size_t i = 0; same && i < vp.networks.size(); ++i)
    same = vp.networks[i] == layers.networks[i].name;
  if (same) return vp.params;
  ptf::PtfParams out = vp.params;
  out.network_count = current.network_count;
  std::copy(std::begin(current.networks), std::end(current.networks), std::begin(out.networks));
  out.channel_enable_mask = current.channel_enable_mask;
  out.network_a = current.network_a;
  out.network_b = current.network_b;
  return out;
}

std::string viewpoint_summary(const Viewpoint& vp) {
  int shown = 0;
  for (int i = 0; i < vp.params.network_count; ++i) shown += vp.params.network_shown(i) ? 1 : 0;
  // Yaw turns the stage counter-clockwise about +z; its forward (north at 0) gives the heading.
  const double heading = std::fmod(360.0 - glm::degrees(double(vp.stage.yaw_rad)) + 720.0, 360.0);
  char text[160];
  std::snprintf(text, sizeof text, "E %.1f N %.1f, heading %.0f deg, %s1:%.0f, %d of %d networks",
                vp.stage.origin_enu_m.x, vp.stage.origin_enu_m.y, heading, vp.walking ? "tabletop " : "",
                double(vp.stage.scale), shown, vp.params.network_count);
  return text;
}

bool Viewpoints::remove(std::size_t index) {
  if (index >= list_.size()) return false;
  list_.erase(list_.begin() + std::ptrdiff_t(index));
  return true;
}

}  // namespace wifixr::app
