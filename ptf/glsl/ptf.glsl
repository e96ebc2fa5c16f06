// @brief The GLSL PTF library: the interface every PTF is written against and the built-in PTFs.
// CPU mirror: ptf/src/ptf_reference.cpp (same maths, same order). Requires ptf_params.glsl.
#ifndef PTF_GLSL
#define PTF_GLSL
#include "ptf_params.glsl"

// Feature switches of the built-in PTF. A pipeline may fix them as specialization constant 1
// (ptf::feature_key; VolumeRenderer builds such variants in the background) so the driver drops
// the code of the features that are off: lavapipe runs both sides of every branch. -1 (the
// default, and always for user PTFs) reads the uniforms, valid for every setting. A variant also
// fixes the intersection's same-channel option and the number of network slots the built-in loops
// run over (ptf.network_count): 5 networks then cost 5 iterations, not 8 masked ones.
layout(constant_id = 1) const int PTF_FEATURES = -1;
bool ptf_silhouette_enabled() { return PTF_FEATURES < 0 ? ptf.silhouette_on != 0 : (PTF_FEATURES & 1) != 0; }
bool ptf_specular_enabled() { return PTF_FEATURES < 0 ? ptf.specular_on != 0 : (PTF_FEATURES & 2) != 0; }
bool ptf_intersection_enabled() { return PTF_FEATURES < 0 ? ptf.intersection_on != 0 : (PTF_FEATURES & 4) != 0; }
int ptf_analytic_mode() { return PTF_FEATURES < 0 ? ptf.analytic_mode : (PTF_FEATURES >> 3) & 7; }
int ptf_mask_mode() { return PTF_FEATURES < 0 ? ptf.mask_mode : (PTF_FEATURES >> 6) & 3; }
bool ptf_same_channel_only() { return PTF_FEATURES < 0 ? ptf.intersection_same_channel != 0 : (PTF_FEATURES & 256) != 0; }
// Slots 0 .. ptf_slots() - 1 can hold a shown network (ptf_network_shown is false beyond).
int ptf_slots() { return PTF_FEATURES < 0 ? PTF_MAX_NETWORKS : (PTF_FEATURES >> 9) & 15; }
// A variant also fixes which networks are shown (bit i: slot i), so per-network loops drop the rest.
int ptf_shown_mask() { return (PTF_FEATURES >> 13) & 255; }
// Every network in slots 0 .. ptf_slots() - 1 is shown (false when not fixed by a variant).
bool ptf_all_shown() { return PTF_FEATURES >= 0 && ptf_slots() > 0 && ptf_shown_mask() == (1 << ptf_slots()) - 1; }
// Some network in slots 4-7 may be shown (those slots fill the second texel of the packed tables).
bool ptf_upper_slots_shown() { return PTF_FEATURES < 0 || (ptf_shown_mask() >> 4) != 0; }

// Inputs of one sample. view_dir runs from *this view's* eye to the sample (per-view uniform).
struct PtfSample {
  vec3 position_enu_m;
  vec3 view_dir;
  vec3 light_dir;
  float value_dbm[PTF_MAX_NETWORKS];   // field F_i - k (z - ground)
  float ground_dbm[PTF_MAX_NETWORKS];  // layer F_i beneath the sample
  vec3 gradient[PTF_MAX_NETWORKS];     // dB per metre, z = -k
  float confidence[PTF_MAX_NETWORKS];
  float mask;                          // 1 inside the mask polygon (or none), 0 outside
};

// Colour linear RGB (straight), opacity per metre of ray.
struct PtfOutput {
  vec3 color;
  float opacity;
};

bool ptf_network_shown(int i) {
  if (PTF_FEATURES >= 0) return i >= 0 && i < PTF_MAX_NETWORKS && ((ptf_shown_mask() >> i) & 1) != 0;
  if (i < 0 || i >= ptf.network_count || ptf.networks[i].enabled == 0) return false;
  int c = ptf.networks[i].channel;
  return c < 0 || c >= 32 || ((ptf.channel_enable_mask >> uint(c)) & 1u) != 0u;
}

bool ptf_value_in_band(float v) { return abs(v - ptf.iso_dbm) < ptf.iso_width_db; }

bool ptf_in_band(PtfSample s, int i) { return ptf_network_shown(i) && ptf_value_in_band(s.value_dbm[i]); }

float ptf_band_weight(float v) { return max(1.0 - abs(v - ptf.iso_dbm) / ptf.iso_width_db, 0.0); }

vec3 ptf_network_color(int i) {
  int c = ptf.networks[i].channel;
  if (ptf.color_by_channel != 0 && c >= 0 && c < PTF_MAX_CHANNELS) return ptf.channel_color[c].rgb;
  return ptf.networks[i].color.rgb;
}

// Unit normal facing the eye (surfaces are two-sided: the planner may be on either side).
vec3 ptf_facing_normal(vec3 gradient, vec3 view_dir) {
  vec3 n = normalize(gradient);
  return dot(n, view_dir) > 0.0 ? -n : n;
}

// Alg. 1: mu = 1 - |v.n| clamped to the band and mapped to [alpha_min, alpha_max];
// returns (opacity added, grey colour added).
vec2 ptf_silhouette_terms(vec3 view_dir, vec3 n) {
  float mu = 1.0 - abs(dot(view_dir, n));
  float lo = ptf.silhouette_band_bottom, hi = ptf.silhouette_band_top;
  float m = clamp(mu, lo, hi);
  float t = hi > lo ? (m - lo) / (hi - lo) : (mu >= hi ? 1.0 : 0.0);
  return vec2(mix(ptf.silhouette_alpha_min, ptf.silhouette_alpha_max, t), ptf.silhouette_term * t);
}

// Alg. 2 (before the mu_spec gain).
float ptf_specular(vec3 light_dir, vec3 n) { return pow(max(dot(light_dir, n), 0.0), ptf.specular_shininess); }

// Alg. 3: inside the bands of two or more shown networks (optionally on one channel); weight =
// the smaller band weight of the best pair.
bool ptf_intersection(PtfSample s, out float weight) {
  weight = 0.0;
  if (PTF_FEATURES >= 0 && !ptf_same_channel_only()) {
    // Any pair counts: the best pair's smaller weight is the second largest weight (one pass,
    // where the pair loop below costs lavapipe all 28 masked pairs).
    float first = -1.0, second = -1.0;
    for (int i = 0; i < ptf_slots(); ++i) {
      if (!ptf_in_band(s, i)) continue;
      float bw = ptf_band_weight(s.value_dbm[i]);
      second = max(second, min(first, bw));
      first = max(first, bw);
    }
    weight = max(second, 0.0);
    return second >= 0.0;
  }
  bool hit = false;
  for (int i = 0; i < ptf_slots(); ++i) {
    if (!ptf_in_band(s, i)) continue;
    for (int j = i + 1; j < ptf_slots(); ++j) {
      if (!ptf_in_band(s, j)) continue;
      if (ptf_same_channel_only() && ptf.networks[i].channel != ptf.networks[j].channel) continue;
      hit = true;
      weight = max(weight, min(ptf_band_weight(s.value_dbm[i]), ptf_band_weight(s.value_dbm[j])));
    }
  }
  return hit;
}

// Even-odd rule against the mask polygon (ENU metres).
bool ptf_inside_polygon(vec2 p) {
  bool inside = false;
  int n = ptf.mask_vertex_count;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    vec4 ei = ptf.mask_polygon_enu_m[i / 2], ej = ptf.mask_polygon_enu_m[j / 2];
    vec2 a = (i % 2 == 0) ? ei.xy : ei.zw;
    vec2 b = (j % 2 == 0) ? ej.xy : ej.zw;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

PtfOutput ptf_evaluate(PtfSample s) {
  float best = -1e30;
  int best_i = -1;
  for (int i = 0; i < ptf_slots(); ++i) {
    if (ptf_network_shown(i) && s.ground_dbm[i] > best) {
      best = s.ground_dbm[i];
      best_i = i;
    }
  }
  vec3 sum_c = vec3(0.0);
  float sum_a = 0.0, keep = 1.0;
  float ambient = ptf.light_dir_enu.w;
  for (int i = 0; i < ptf_slots(); ++i) {
    if (!ptf_in_band(s, i)) continue;
    if (ptf_analytic_mode() == PTF_ANALYTIC_DIFFERENCE && i != ptf.network_a) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    float diffuse = ambient + (1.0 - ambient) * max(dot(n, s.light_dir), 0.0);
    vec3 albedo = ptf_network_color(i);
    if (ptf_analytic_mode() == PTF_ANALYTIC_THRESHOLD) {
      albedo = s.ground_dbm[i] >= ptf.threshold_dbm ? ptf.color_above.rgb : ptf.color_below.rgb;
    } else if (ptf_analytic_mode() == PTF_ANALYTIC_STRONGEST) {
      albedo = ptf_network_color(best_i);
    } else if (ptf_analytic_mode() == PTF_ANALYTIC_NOT_STRONGEST) {
      if (s.ground_dbm[i] < best) albedo = ptf.color_above.rgb;
    } else if (ptf_analytic_mode() == PTF_ANALYTIC_DIFFERENCE) {
      int b = clamp(ptf.network_b, 0, PTF_MAX_NETWORKS - 1);
      float d = clamp((s.ground_dbm[i] - s.ground_dbm[b]) / ptf.difference_range_db, -1.0, 1.0);
      albedo = d >= 0.0 ? mix(vec3(1.0), ptf.color_above.rgb, d) : mix(vec3(1.0), ptf.color_below.rgb, -d);
    }
    vec3 c = albedo * diffuse;
    float a = ptf.base_opacity * bw;
    if (ptf_silhouette_enabled()) {
      vec2 st = ptf_silhouette_terms(s.view_dir, n);
      a += st.x * bw;
      c += vec3(st.y);
    }
    if (ptf_specular_enabled()) {
      float sp = ptf_specular(s.light_dir, n) * ptf.specular_term;
      a += sp * bw;
      c += vec3(sp);
    }
    bool visible = true;
    if (ptf_mask_mode() == PTF_MASK_POLYGON) visible = s.mask > 0.5;
    else if (ptf_mask_mode() == PTF_MASK_CONFIDENCE) visible = s.confidence[i] >= ptf.mask_confidence_min;
    if (!visible) {
      if (ptf.mask_action == PTF_MASK_HIDE) {
        a = 0.0;
      } else {
        c = vec3(dot(c, vec3(0.299, 0.587, 0.114)) * 0.6);
        a *= 0.5;
      }
    }
    a = clamp(a, 0.0, 1.0);
    sum_c += a * c;
    sum_a += a;
    keep *= 1.0 - a;
  }
  PtfOutput o;
  o.opacity = 1.0 - keep;
  o.color = sum_a > 0.0 ? sum_c / sum_a : vec3(0.0);
  float w;
  if (ptf_intersection_enabled() && ptf_intersection(s, w)) {
    bool hidden = ptf_mask_mode() == PTF_MASK_POLYGON && ptf.mask_action == PTF_MASK_HIDE && s.mask <= 0.5;
    o.color = ptf.intersection_color.rgb;
    o.opacity = hidden ? 0.0 : clamp(ptf.intersection_opacity * w, 0.0, 1.0);
  }
  return o;
}

// ---- Helpers for user PTFs (docs/PTF_GUIDE.md); the built-in above composites the same way ----
// Diffuse term with the block's ambient share (light_dir_enu.w).
float ptf_diffuse(vec3 n, vec3 light_dir) {
  float ambient = ptf.light_dir_enu.w;
  return ambient + (1.0 - ambient) * max(dot(n, light_dir), 0.0);
}
// Networks combine as A = 1 - prod(1 - a_i), colour = opacity-weighted mean.
struct PtfAccum {
  vec3 sum_c;
  float sum_a;
  float keep;
};
PtfAccum ptf_accum_begin() { return PtfAccum(vec3(0.0), 0.0, 1.0); }
void ptf_accum_add(inout PtfAccum acc, vec3 c, float a) {
  a = clamp(a, 0.0, 1.0);
  acc.sum_c += a * c;
  acc.sum_a += a;
  acc.keep *= 1.0 - a;
}
PtfOutput ptf_accum_end(PtfAccum acc) {
  PtfOutput o;
  o.opacity = 1.0 - acc.keep;
  o.color = acc.sum_a > 0.0 ? acc.sum_c / acc.sum_a : vec3(0.0);
  return o;
}
// The shown network with the largest layer value beneath the sample (-1 if none).
int ptf_strongest(PtfSample s) {
  float best = -1e30;
  int best_i = -1;
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (ptf_network_shown(i) && s.ground_dbm[i] > best) {
      best = s.ground_dbm[i];
      best_i = i;
    }
  }
  return best_i;
}

// ---- User PTF hook (ptf/include/ptf/ptf_compiler.hpp) ----
// A run-time user PTF is spliced with PTF_USER defined: the march's calls of ptf_evaluate then go
// to ptf_user_entry (generated after the user's file: loads the user's parameters, then calls the
// user's `PtfOutput ptf_user(PtfSample s)`), and the built-in PTF above stays callable as ptf_builtin. PTF_EVERY_SAMPLE (`@march every_sample`) makes the
// uniform march evaluate the PTF at every step instead of only where some band is crossed.
#ifndef PTF_EVERY_SAMPLE
#define PTF_EVERY_SAMPLE false
#endif
// Set when a user PTF reads s.confidence: the march then fetches confidence whatever the mask mode.
#ifndef PTF_NEEDS_CONFIDENCE
#define PTF_NEEDS_CONFIDENCE false
#endif
#ifdef PTF_USER
PtfOutput ptf_user_entry(PtfSample s);
PtfOutput ptf_builtin(PtfSample s) { return ptf_evaluate(s); }
#define ptf_evaluate ptf_user_entry
#endif

#endif
