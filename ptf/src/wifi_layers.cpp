// @brief WifiLayers sampling and the checks on layers and PTF settings.
#include "ptf/wifi_layers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wifixr::ptf {
namespace {

float bilinear(const std::vector<float>& v, std::uint32_t nx, std::uint32_t ny, glm::vec2 origin, float cell,
               glm::vec2 p) {
  const float gx = std::clamp((p.x - origin.x) / cell, 0.0f, float(nx - 1));
  const float gy = std::clamp((p.y - origin.y) / cell, 0.0f, float(ny - 1));
  const auto i0 = std::min(std::uint32_t(gx), nx - 2), j0 = std::min(std::uint32_t(gy), ny - 2);
  const float fx = gx - float(i0), fy = gy - float(j0);
  const auto at = [&](std::uint32_t i, std::uint32_t j) { return v[std::size_t(j) * nx + i]; };
  const float a = at(i0, j0) + (at(i0 + 1, j0) - at(i0, j0)) * fx;
  const float b = at(i0, j0 + 1) + (at(i0 + 1, j0 + 1) - at(i0, j0 + 1)) * fx;
  return a + (b - a) * fy;
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

float WifiLayers::sample(std::size_t network, glm::vec2 p) const {
  return bilinear(networks[network].values_dbm, nx, ny, origin_enu_m, cell_m, p);
}

float WifiLayers::sample_confidence(std::size_t network, glm::vec2 p) const {
  const auto& c = networks[network].confidence;
  return c.empty() ? 1.0f : bilinear(c, nx, ny, origin_enu_m, cell_m, p);
}

Status validate_layers(const WifiLayers& l) {
  if (l.nx < 2 || l.ny < 2)
    return fail("layers", "grid must have at least 2x2 nodes, got " + num(l.nx) + "x" + num(l.ny));
  if (!(l.cell_m > 0.0f) || !std::isfinite(l.cell_m))
    return fail("layers", "cell size must be > 0 m, got " + num(l.cell_m));
  if (l.networks.empty()) return fail("layers", "no networks");
  if (l.networks.size() > std::size_t(kMaxNetworks))
    return fail("layers", num(double(l.networks.size())) + " networks, but at most " + num(kMaxNetworks) +
                              " can be drawn at once; select fewer networks");
  const std::size_t n = std::size_t(l.nx) * l.ny;
  for (const auto& net : l.networks) {
    const std::string where = "layers: network '" + net.name + "'";
    if (net.values_dbm.size() != n)
      return fail(where,
                  "has " + num(double(net.values_dbm.size())) + " values, grid needs " + num(double(n)));
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(net.values_dbm[k]))
        return fail(where, "value at node (" + num(double(k % l.nx)) + ", " + num(double(k / l.nx)) +
                               ") is not finite");
    if (!net.confidence.empty()) {
      if (net.confidence.size() != n) return fail(where, "confidence has the wrong size");
      for (float c : net.confidence)
        if (!(c >= 0.0f && c <= 1.0f)) return fail(where, "confidence outside [0, 1]: " + num(c));
    }
  }
  return Ok{};
}

Status check_covers(const WifiLayers& l, glm::vec2 lo, glm::vec2 hi, float slack_m) {
  const glm::vec2 gmin = l.origin_enu_m, gmax = l.max_enu_m();
  if (gmin.x > lo.x + slack_m || gmin.y > lo.y + slack_m || gmax.x < hi.x - slack_m ||
      gmax.y < hi.y - slack_m)
    return fail("layers", "grid [" + num(gmin.x) + ", " + num(gmax.x) + "] x [" + num(gmin.y) + ", " +
                              num(gmax.y) + "] m (ENU) does not cover the scene [" + num(lo.x) + ", " +
                              num(hi.x) + "] x [" + num(lo.y) + ", " + num(hi.y) +
                              "] m; re-bake the layers over the whole campus");
  return Ok{};
}

Status validate_params(const PtfParams& p, const WifiLayers& l) {
  const auto finite = [](float v) { return std::isfinite(v); };
  if (!finite(p.step_m) || !(p.step_m > 0.0f))
    return fail("step_m", "step must be > 0 m, got " + num(p.step_m));
  if (!finite(p.refine_step_m) || !(p.refine_step_m > 0.0f) || p.refine_step_m > p.step_m)
    return fail("refine_step_m", "refinement step must be in (0, step] = (0, " + num(p.step_m) + "] m, got " +
                                     num(p.refine_step_m));
  if (!finite(p.box_top_m) || !finite(p.box_bottom_m) || !(p.box_top_m > p.box_bottom_m))
    return fail("box_top_m", "box top (" + num(p.box_top_m) + " m) must be above box bottom (" +
                                 num(p.box_bottom_m) + " m)");
  if (!finite(p.falloff_db_per_m) || !(p.falloff_db_per_m > 0.0f))
    return fail("falloff_db_per_m", "fall-off with height must be > 0 dB/m, got " + num(p.falloff_db_per_m));
  if (!finite(p.iso_width_db) || !(p.iso_width_db > 0.0f))
    return fail("iso_width_db", "band half-width must be > 0 dB, got " + num(p.iso_width_db));
  if (!finite(p.base_opacity) || p.base_opacity < 0.0f || p.base_opacity > 1.0f)
    return fail("base_opacity", "must be in [0, 1], got " + num(p.base_opacity));
  if (!(p.opacity_stop > 0.0f && p.opacity_stop <= 1.0f))
    return fail("opacity_stop", "must be in (0, 1], got " + num(p.opacity_stop));
  if (p.specular_on != 0 && !(p.specular_shininess > 0.0f))
    return fail("specular_shininess", "must be > 0, got " + num(p.specular_shininess));
  if (!finite(p.front_clip_m) || p.front_clip_m < 0.0f) return fail("front_clip_m", "must be >= 0 m");
  for (int c = 0; c < 4; ++c)
    if (!finite(p.clip_plane_enu[c])) return fail("clip_plane_enu", "must be finite");
  if (p.network_count > kMaxNetworks || std::size_t(p.network_count) > l.networks.size())
    return fail("networks", num(p.network_count) + " networks requested, " + num(double(l.networks.size())) +
                                " in the layers, at most " + num(kMaxNetworks) + " supported");
  if (p.mask_vertex_count < 0 || p.mask_vertex_count > kMaxMaskVertices)
    return fail("mask",
                "polygon has " + num(p.mask_vertex_count) + " vertices, at most " + num(kMaxMaskVertices));
  if (p.mask_mode == int(MaskMode::kPolygon) && p.mask_vertex_count < 3)
    return fail("mask", "polygon needs >= 3 vertices");
  if (p.analytic_mode == int(AnalyticMode::kDifference) &&
      (p.network_a < 0 || p.network_a >= p.network_count || p.network_b < 0 ||
       p.network_b >= p.network_count))
    return fail("difference", "networks a/b must be among the " + num(p.network_count) + " networks");
  // Longest ray through the box, in samples: guards against a step so small a frame never ends.
  const glm::vec2 ext = l.max_enu_m() - l.origin_enu_m;
  const float diag = std::sqrt(ext.x * ext.x + ext.y * ext.y +
                               (p.box_top_m - p.box_bottom_m) * (p.box_top_m - p.box_bottom_m));
  if (diag / p.step_m > 200000.0f || diag / p.refine_step_m > 1.0e6f)
    return fail("step_m", "step " + num(p.step_m) + " m is too small for a " + num(diag) +
                              " m box (over 200000 samples a ray)");
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  int shown = 0;
  for (int i = 0; i < p.network_count; ++i) {
    if (!p.network_shown(i)) continue;
    ++shown;
    const auto [mn, mx] =
        std::minmax_element(l.networks[i].values_dbm.begin(), l.networks[i].values_dbm.end());
    lo = std::min(lo, *mn - p.falloff_db_per_m * (p.box_top_m - p.ground_z_m));
    hi = std::max(hi, *mx - p.falloff_db_per_m * (p.box_bottom_m - p.ground_z_m));
  }
  if (shown == 0) return Ok{};  // nothing to draw is a valid (empty) picture
  if (!finite(p.iso_dbm) || p.iso_dbm < lo || p.iso_dbm > hi)
    return fail("iso_dbm",
                "iso value " + num(p.iso_dbm) + " dBm is outside the data range [" + num(lo) + ", " +
                    num(hi) +
                    "] dBm that the enabled networks take inside the box; no surface would be drawn");
  return Ok{};
}

void bind_networks(PtfParams& p, const WifiLayers& l) {
  p.network_count = int(std::min(l.networks.size(), std::size_t(kMaxNetworks)));
  for (int i = 0; i < p.network_count; ++i) {
    p.networks[i].color = glm::vec4(l.networks[i].color, 1.0f);
    p.networks[i].channel = l.networks[i].channel;
    p.networks[i].enabled = 1;
  }
}

}  // namespace wifixr::ptf
