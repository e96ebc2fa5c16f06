// @brief Probe ray march against the ground and roofs; per-network readings.
#include "panel/probe.hpp"

#include <algorithm>
#include <cmath>

namespace wifixr::app {

namespace {
bool below_surface(glm::vec3 p, const assets::HeightField& buildings, float ground_z) {
  return p.z <= std::max(ground_z, buildings.height_at(p.x, p.y));
}
}  // namespace

std::optional<glm::vec3> ray_hit_ground(glm::vec3 origin, glm::vec3 dir, const assets::HeightField& buildings,
                                        float ground_z, float max_distance_m) {
  if (below_surface(origin, buildings, ground_z)) return std::nullopt;
  constexpr float kStep = 0.25f;
  float t_prev = 0.0f;
  for (float t = kStep; t <= max_distance_m; t += kStep) {
    if (!below_surface(origin + t * dir, buildings, ground_z)) {
      t_prev = t;
      continue;
    }
    float lo = t_prev, hi = t;
    for (int i = 0; i < 12; ++i) {
      const float mid = 0.5f * (lo + hi);
      (below_surface(origin + mid * dir, buildings, ground_z) ? hi : lo) = mid;
    }
    glm::vec3 p = origin + hi * dir;
    // On open ground the plane itself is the answer (exact z rather than bisection's).
    if (buildings.height_at(p.x, p.y) <= ground_z && std::abs(dir.z) > 1e-6f)
      p = origin + ((ground_z - origin.z) / dir.z) * dir;
    return p;
  }
  return std::nullopt;
}

ProbeReading probe_at(glm::vec3 point, const ptf::WifiLayers& layers, const ptf::PtfParams& params,
                      const assets::EnuFrame& frame, bool on_roof) {
  ProbeReading r;
  r.point_enu_m = point;
  r.on_roof = on_roof;
  const auto geo = frame.to_geo(glm::dvec3(point));
  r.lat_deg = geo.lat_deg;
  r.lon_deg = geo.lon_deg;
  const glm::vec2 lo = layers.origin_enu_m, hi = layers.max_enu_m();
  r.inside_grid = point.x >= lo.x && point.y >= lo.y && point.x <= hi.x && point.y <= hi.y;
  for (int i = 0; i < int(layers.networks.size()) && r.count < ptf::kMaxNetworks; ++i) {
    if (!params.network_shown(i)) continue;
    ProbeNetwork& n = r.networks[std::size_t(r.count)];
    n.index = i;
    n.dbm = layers.sample(std::size_t(i), glm::vec2(point));
    n.channel = layers.networks[std::size_t(i)].channel;
    if (r.strongest < 0 || n.dbm > r.networks[std::size_t(r.strongest)].dbm) r.strongest = r.count;
    ++r.count;
  }
  return r;
}

}  // namespace wifixr::app
