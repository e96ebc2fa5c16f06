// @brief CPU mirror of ptf.glsl and of the GPU's reference march (render/shaders/include/volume_march.glsl).
#include "ptf/ptf_reference.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace wifixr::ptf {
namespace {

bool value_in_band(const PtfParams& p, float v) {
  return std::fabs(v - p.iso_dbm) < p.iso_width_db;
}
float band_weight(const PtfParams& p, float v) {
  return std::max(1.0f - std::fabs(v - p.iso_dbm) / p.iso_width_db, 0.0f);
}

glm::vec3 network_color(const PtfParams& p, int i) {
  const int c = p.networks[i].channel;
  if (p.color_by_channel != 0 && c >= 0 && c < kMaxChannels) return glm::vec3(p.channel_color[c]);
  return glm::vec3(p.networks[i].color);
}

glm::vec3 facing_normal(const glm::vec3& gradient, const glm::vec3& view_dir) {
  const glm::vec3 n = glm::normalize(gradient);
  return glm::dot(n, view_dir) > 0.0f ? -n : n;
}

}  // namespace

bool in_band(const PtfParams& p, const PtfSample& s, int i) {
  return p.network_shown(i) && value_in_band(p, s.value_dbm[i]);
}

glm::vec2 silhouette_terms(const PtfParams& p, const glm::vec3& view_dir, const glm::vec3& n, float* mu_out) {
  const float mu = 1.0f - std::fabs(glm::dot(view_dir, n));
  if (mu_out) *mu_out = mu;
  const float lo = p.silhouette_band_bottom, hi = p.silhouette_band_top;
  const float m = std::clamp(mu, lo, hi);
  const float t = hi > lo ? (m - lo) / (hi - lo) : (mu >= hi ? 1.0f : 0.0f);
  return {p.silhouette_alpha_min + (p.silhouette_alpha_max - p.silhouette_alpha_min) * t,
          p.silhouette_term * t};
}

float specular_term(const PtfParams& p, const glm::vec3& light_dir, const glm::vec3& n) {
  return std::pow(std::max(glm::dot(light_dir, n), 0.0f), p.specular_shininess);
}

bool intersection_hit(const PtfParams& p, const PtfSample& s, float* weight_out) {
  float weight = 0.0f;
  bool hit = false;
  for (int i = 0; i < p.network_count; ++i) {
    if (!in_band(p, s, i)) continue;
    for (int j = i + 1; j < p.network_count; ++j) {
      if (!in_band(p, s, j)) continue;
      if (p.intersection_same_channel != 0 && p.networks[i].channel != p.networks[j].channel) continue;
      hit = true;
      weight = std::max(weight, std::min(band_weight(p, s.value_dbm[i]), band_weight(p, s.value_dbm[j])));
    }
  }
  if (weight_out) *weight_out = weight;
  return hit;
}

bool inside_mask_polygon(const PtfParams& p, float x, float y) {
  bool inside = false;
  const int n = p.mask_vertex_count;
  const auto vertex = [&](int i) {
    const glm::vec4& e = p.mask_polygon_enu_m[i / 2];
    return i % 2 == 0 ? glm::vec2(e.x, e.y) : glm::vec2(e.z, e.w);
  };
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const glm::vec2 a = vertex(i), b = vertex(j);
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

PtfOutput evaluate(const PtfParams& p, const PtfSample& s) {
  float best = -1e30f;
  int best_i = -1;
  for (int i = 0; i < p.network_count; ++i) {
    if (p.network_shown(i) && s.ground_dbm[i] > best) {
      best = s.ground_dbm[i];
      best_i = i;
    }
  }
  glm::vec3 sum_c(0.0f);
  float sum_a = 0.0f, keep = 1.0f;
  const float ambient = p.light_dir_enu.w;
  for (int i = 0; i < p.network_count; ++i) {
    if (!in_band(p, s, i)) continue;
    if (p.analytic_mode == int(AnalyticMode::kDifference) && i != p.network_a) continue;
    const float bw = band_weight(p, s.value_dbm[i]);
    const glm::vec3 n = facing_normal(s.gradient[i], s.view_dir);
    const float diffuse = ambient + (1.0f - ambient) * std::max(glm::dot(n, s.light_dir), 0.0f);
    glm::vec3 albedo = network_color(p, i);
    switch (AnalyticMode(p.analytic_mode)) {
      case AnalyticMode::kThreshold:
        albedo = glm::vec3(s.ground_dbm[i] >= p.threshold_dbm ? p.color_above : p.color_below);
        break;
      case AnalyticMode::kStrongest:
        albedo = network_color(p, best_i);
        break;
      case AnalyticMode::kNotStrongest:
        if (s.ground_dbm[i] < best) albedo = glm::vec3(p.color_above);
        break;
      case AnalyticMode::kDifference: {
        const int b = std::clamp(p.network_b, 0, kMaxNetworks - 1);
        const float d = std::clamp((s.ground_dbm[i] - s.ground_dbm[b]) / p.difference_range_db, -1.0f, 1.0f);
        albedo = d >= 0.0f ? glm::mix(glm::vec3(1.0f), glm::vec3(p.color_above), d)
                           : glm::mix(glm::vec3(1.0f), glm::vec3(p.color_below), -d);
        break;
      }
      case AnalyticMode::kNone:
        break;
    }
    glm::vec3 c = albedo * diffuse;
    float a = p.base_opacity * bw;
    if (p.silhouette_on != 0) {
      const glm::vec2 st = silhouette_terms(p, s.view_dir, n);
      a += st.x * bw;
      c += glm::vec3(st.y);
    }
    if (p.specular_on != 0) {
      const float sp = specular_term(p, s.light_dir, n) * p.specular_term;
      a += sp * bw;
      c += glm::vec3(sp);
    }
    bool visible = true;
    if (p.mask_mode == int(MaskMode::kPolygon))
      visible = s.mask > 0.5f;
    else if (p.mask_mode == int(MaskMode::kConfidence))
      visible = s.confidence[i] >= p.mask_confidence_min;
    if (!visible) {
      if (p.mask_action == int(MaskAction::kHide)) {
        a = 0.0f;
      } else {
        c = glm::vec3(glm::dot(c, glm::vec3(0.299f, 0.587f, 0.114f)) * 0.6f);
        a *= 0.5f;
      }
    }
    a = std::clamp(a, 0.0f, 1.0f);
    sum_c += a * c;
    sum_a += a;
    keep *= 1.0f - a;
  }
  PtfOutput o;
  o.opacity = 1.0f - keep;
  o.color = sum_a > 0.0f ? sum_c / sum_a : glm::vec3(0.0f);
  float w = 0.0f;
  if (p.intersection_on != 0 && intersection_hit(p, s, &w)) {
    const bool hidden =
        p.mask_mode == int(MaskMode::kPolygon) && p.mask_action == int(MaskAction::kHide) && s.mask <= 0.5f;
    o.color = glm::vec3(p.intersection_color);
    o.opacity = hidden ? 0.0f : std::clamp(p.intersection_opacity * w, 0.0f, 1.0f);
  }
  return o;
}

PtfSample make_sample(const PtfParams& p, const WifiLayers& l, const glm::vec3& pos, const glm::vec3& eye,
                      const glm::vec3& light_dir) {
  PtfSample s;
  s.position_enu_m = pos;
  s.view_dir = glm::normalize(pos - eye);
  s.light_dir = light_dir;
  const float h = 0.5f * l.cell_m;
  const glm::vec2 xy(pos.x, pos.y);
  for (int i = 0; i < p.network_count; ++i) {
    const float f = l.sample(std::size_t(i), xy);
    s.ground_dbm[i] = f;
    s.value_dbm[i] = f - p.falloff_db_per_m * (pos.z - p.ground_z_m);
    const float gx =
        (l.sample(std::size_t(i), xy + glm::vec2(h, 0)) - l.sample(std::size_t(i), xy - glm::vec2(h, 0))) /
        (2 * h);
    const float gy =
        (l.sample(std::size_t(i), xy + glm::vec2(0, h)) - l.sample(std::size_t(i), xy - glm::vec2(0, h))) /
        (2 * h);
    s.gradient[i] = glm::vec3(gx, gy, -p.falloff_db_per_m);
    s.confidence[i] = l.sample_confidence(std::size_t(i), xy);
  }
  s.mask =
      p.mask_mode == int(MaskMode::kPolygon) ? (inside_mask_polygon(p, pos.x, pos.y) ? 1.0f : 0.0f) : 1.0f;
  return s;
}

namespace {
// The ray parameters on the kept side of the clip plane (volume_march.glsl clip_plane_interval).
glm::vec2 clip_interval(glm::vec4 plane, glm::vec3 eye, glm::vec3 dir) {
  const glm::vec3 n(plane);
  const float side = glm::dot(n, eye) - plane.w;
  const float rate = glm::dot(n, dir);
  if (std::abs(rate) < 1e-9f) return side >= 0.0f ? glm::vec2(0.0f, 1e30f) : glm::vec2(1e30f, 0.0f);
  const float t = -side / rate;
  return rate > 0.0f ? glm::vec2(std::max(t, 0.0f), 1e30f) : glm::vec2(0.0f, t);
}
}  // namespace

std::vector<glm::vec4> cpu_reference_march(const PtfParams& p, const WifiLayers& l, const CpuView& v,
                                           std::uint32_t width, std::uint32_t height,
                                           const std::vector<float>& scene_depth) {
  std::vector<glm::vec4> out(std::size_t(width) * height, glm::vec4(0.0f));
  const glm::vec3 light = glm::normalize(glm::vec3(p.light_dir_enu));
  const glm::vec2 gmin = l.origin_enu_m, gmax = l.max_enu_m();
  const glm::vec3 bmin(gmin, p.box_bottom_m), bmax(gmax, p.box_top_m);
  for (std::uint32_t row = 0; row < height; ++row) {
    for (std::uint32_t col = 0; col < width; ++col) {
      const glm::vec2 ndc((float(col) + 0.5f) / float(width) * 2.0f - 1.0f,
                          (float(row) + 0.5f) / float(height) * 2.0f - 1.0f);
      glm::vec4 pn = v.inv_view_proj * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 near_point = glm::vec3(pn) / pn.w;
      const glm::vec3 dir = glm::normalize(near_point - v.eye_enu_m);
      float t0 = std::max(glm::length(near_point - v.eye_enu_m), p.front_clip_m);
      float t1 = 1e30f;
      if (!scene_depth.empty()) {
        const float d = scene_depth[std::size_t(row) * width + col];
        if (d > 0.0f) t1 = v.near_m / (d * glm::dot(dir, v.forward_enu));
      }
      for (int a = 0; a < 3; ++a) {
        const float inv = 1.0f / dir[a];
        float ta = (bmin[a] - v.eye_enu_m[a]) * inv, tb = (bmax[a] - v.eye_enu_m[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      const glm::vec2 kept = clip_interval(p.clip_plane_enu, v.eye_enu_m, dir);
      t0 = std::max(t0, kept.x);
      t1 = std::min(t1, kept.y);
      if (!(t0 < t1)) continue;
      glm::vec4 acc(0.0f);
      const int n = int(std::ceil((t1 - t0) / p.step_m));
      for (int j = 0; j < n && acc.a < p.opacity_stop; ++j) {
        const float ta = t0 + float(j) * p.step_m, tb = std::min(ta + p.step_m, t1);
        const glm::vec3 pos = v.eye_enu_m + dir * (0.5f * (ta + tb));
        const PtfSample s = make_sample(p, l, pos, v.eye_enu_m, light);
        bool any = false;
        for (int i = 0; i < p.network_count; ++i) any = any || in_band(p, s, i);
        if (!any) continue;
        const PtfOutput o = evaluate(p, s);
        const float alpha = 1.0f - std::pow(1.0f - std::clamp(o.opacity, 0.0f, 1.0f), tb - ta);
        acc += glm::vec4((1.0f - acc.a) * alpha * o.color, (1.0f - acc.a) * alpha);
      }
      out[std::size_t(row) * width + col] = acc;
    }
  }
  return out;
}

}  // namespace wifixr::ptf
