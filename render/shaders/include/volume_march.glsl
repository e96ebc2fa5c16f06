// @brief Volume ray march (reference / accelerated / floor) calling the PTF library.
// CPU mirror of the reference mode: ptf/src/ptf_reference.cpp (cpu_reference_march).
#ifndef VOLUME_MARCH_GLSL
#define VOLUME_MARCH_GLSL
#define PTF_SET 0
#define PTF_BINDING 1
#include "ptf.glsl"

// One eye of the pass (both eyes with multiview, indexed by gl_ViewIndex).
struct VolumeEye {
  mat4 inv_view_proj;  // Vulkan clip -> ENU metres (this view's)
  vec4 eye_enu;        // xyz: this view's eye (ENU m), w: near plane (m)
  vec4 forward_enu;    // xyz: unit forward axis of this view
};
// Uniforms of the volume pass; mirrors VolumeViewGpu in render/src/volume_renderer.cpp.
layout(set = 0, binding = 0, std140) uniform VolumeView {
  VolumeEye eyes[2];
  vec4 grid;           // xy: ENU of node (0,0), z: cell (m), w: fine tile side (m)
  ivec4 grid_size;     // nodes x, y; fine tiles x, y
  ivec4 mode;          // x: 0 reference, 1 accelerated, 2 floor; y: packed layers; z: iteration cap;
                       // w: fine tiles per coarse tile side
  vec4 extent;         // target width, height (pixels)
  ivec4 tiles_coarse;  // xy: coarse tile counts
} vv;
layout(set = 0, binding = 2) uniform sampler2DArray field_tex;  // linear: values, then confidence
// texelFetch, xy = (min, max) of F over all networks per tile; layer 0 fine tiles, layer 1 coarse
// tiles (in the top-left part, the array is sized for the fine count).
layout(set = 0, binding = 3) uniform sampler2DArray tile_tex;
layout(set = 0, binding = 4) uniform sampler2DArray scene_depth;  // reversed-Z scene depth, layer = view

// Most sub-steps per located crossing (per step_m step).
const int SUBSTEPS_MAX = 2;

vec3 g_eye;
vec3 g_dir;
vec3 g_light;
int g_iterations;

vec2 field_uv(vec2 xy) {
  return ((xy - vv.grid.xy) / vv.grid.z + 0.5) / vec2(vv.grid_size.xy);
}

// F_i at xy for all slots (two RGBA fetches cover eight networks).
void fetch_ground(vec2 xy, out float f[PTF_MAX_NETWORKS]) {
  vec2 uv = field_uv(xy);
  vec4 a = texture(field_tex, vec3(uv, 0.0));
  vec4 b = vv.mode.y > 1 ? texture(field_tex, vec3(uv, 1.0)) : vec4(0.0);
  f[0] = a.x; f[1] = a.y; f[2] = a.z; f[3] = a.w;
  f[4] = b.x; f[5] = b.y; f[6] = b.z; f[7] = b.w;
}

bool any_value_in_band(float f[PTF_MAX_NETWORKS], float z) {
  float drop = ptf.falloff_db_per_m * (z - ptf.ground_z_m);
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i)
    if (ptf_network_shown(i) && ptf_value_in_band(f[i] - drop)) return true;
  return false;
}

// Fills the PTF inputs at pos from already fetched F; gradients by central differences.
PtfSample build_sample(vec3 pos, float f[PTF_MAX_NETWORKS]) {
  PtfSample s;
  s.position_enu_m = pos;
  s.view_dir = normalize(pos - g_eye);
  s.light_dir = g_light;
  float h = 0.5 * vv.grid.z;
  float fxp[PTF_MAX_NETWORKS], fxm[PTF_MAX_NETWORKS], fyp[PTF_MAX_NETWORKS], fym[PTF_MAX_NETWORKS];
  fetch_ground(pos.xy + vec2(h, 0.0), fxp);
  fetch_ground(pos.xy - vec2(h, 0.0), fxm);
  fetch_ground(pos.xy + vec2(0.0, h), fyp);
  fetch_ground(pos.xy - vec2(0.0, h), fym);
  vec4 ca = vec4(1.0), cb = vec4(1.0);
  if (PTF_NEEDS_CONFIDENCE || ptf.mask_mode == PTF_MASK_CONFIDENCE) {  // the only PTF input that reads confidence
    vec2 uv = field_uv(pos.xy);
    ca = texture(field_tex, vec3(uv, float(vv.mode.y)));
    cb = vv.mode.y > 1 ? texture(field_tex, vec3(uv, float(vv.mode.y + 1))) : vec4(1.0);
  }
  float conf[PTF_MAX_NETWORKS] = float[](ca.x, ca.y, ca.z, ca.w, cb.x, cb.y, cb.z, cb.w);
  float drop = ptf.falloff_db_per_m * (pos.z - ptf.ground_z_m);
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    s.ground_dbm[i] = f[i];
    s.value_dbm[i] = f[i] - drop;
    s.gradient[i] = vec3((fxp[i] - fxm[i]) / (2.0 * h), (fyp[i] - fym[i]) / (2.0 * h), -ptf.falloff_db_per_m);
    s.confidence[i] = conf[i];
  }
  s.mask = ptf.mask_mode == PTF_MASK_POLYGON ? (ptf_inside_polygon(pos.xy) ? 1.0 : 0.0) : 1.0;
  return s;
}

void composite(inout vec4 acc, PtfOutput o, float len) {
  float a = 1.0 - pow(1.0 - clamp(o.opacity, 0.0, 1.0), len);
  acc.rgb += (1.0 - acc.a) * a * o.color;
  acc.a += (1.0 - acc.a) * a;
}

// One uniform-march sample at t covering `len` metres.
void shade_at(inout vec4 acc, float t, float len) {
  vec3 pos = g_eye + g_dir * t;
  float f[PTF_MAX_NETWORKS];
  fetch_ground(pos.xy, f);
  if (!PTF_EVERY_SAMPLE && !any_value_in_band(f, pos.z)) return;  // ptf.glsl: user PTF hook
  composite(acc, ptf_evaluate(build_sample(pos, f)), len);
}

vec4 march_reference(float t0, float t1) {
  vec4 acc = vec4(0.0);
  int n = min(int(ceil((t1 - t0) / ptf.step_m)), vv.mode.z);
  for (int j = 0; j < n && acc.a < ptf.opacity_stop; ++j) {
    float ta = t0 + float(j) * ptf.step_m, tb = min(ta + ptf.step_m, t1);
    shade_at(acc, 0.5 * (ta + tb), tb - ta);
  }
  return acc;
}

// The part of [ta, tb] where the ray's height lies in the band heights any network can reach over
// this tile: [min F - iso - w, max F - iso + w] / k above ground, with min/max over *all* the
// layer's networks (conservative for any enabled set, so toggling networks needs no upload).
// x >= y when none. `level`: 0 fine tiles, 1 coarse tiles.
vec2 active_interval(int level, ivec2 tile, float ta, float tb, out float slope) {
  vec4 texel = texelFetch(tile_tex, ivec3(tile, level), 0);
  vec2 range = texel.xy;
  // |d field / dt| <= |dF/dx| |dx| + |dF/dy| |dy| + k |dz| (zw: bounds on |dF/dx|, |dF/dy| in the tile).
  slope = texel.z * abs(g_dir.x) + texel.w * abs(g_dir.y) + ptf.falloff_db_per_m * abs(g_dir.z) + 1e-4;
  float k = ptf.falloff_db_per_m;
  float lo = ptf.ground_z_m + (range.x - ptf.iso_dbm - ptf.iso_width_db) / k;
  float hi = ptf.ground_z_m + (range.y - ptf.iso_dbm + ptf.iso_width_db) / k;
  if (abs(g_dir.z) < 1e-9) return (g_eye.z < lo || g_eye.z > hi) ? vec2(1.0, 0.0) : vec2(ta, tb);
  float za = (lo - g_eye.z) / g_dir.z, zb = (hi - g_eye.z) / g_dir.z;
  return vec2(max(ta, min(za, zb)), min(tb, max(za, zb)));
}

// 2D grid walk (Amanatides-Woo) over tiles of side tile_m, starting at ray parameter t.
struct TileWalk {
  ivec2 tile;
  ivec2 stp;
  vec2 t_max;
  vec2 t_delta;
};

TileWalk walk_start(float t, float tile_m, ivec2 ntiles) {
  TileWalk wk;
  vec3 p = g_eye + g_dir * t;
  wk.tile = clamp(ivec2(floor((p.xy - vv.grid.xy) / tile_m)), ivec2(0), ntiles - 1);
  wk.stp = ivec2(g_dir.x > 0.0 ? 1 : -1, g_dir.y > 0.0 ? 1 : -1);
  for (int a = 0; a < 2; ++a) {
    if (abs(g_dir[a]) < 1e-9) {
      wk.t_max[a] = 1e30;
      wk.t_delta[a] = 1e30;
    } else {
      float edge = vv.grid[a] + float(wk.tile[a] + (wk.stp[a] > 0 ? 1 : 0)) * tile_m;
      wk.t_max[a] = (edge - g_eye[a]) / g_dir[a];
      wk.t_delta[a] = tile_m / abs(g_dir[a]);
    }
  }
  return wk;
}

// Steps to the next tile; false when the walk left the grid.
bool walk_next(inout TileWalk wk, ivec2 ntiles) {
  if (wk.t_max.x < wk.t_max.y) {
    wk.t_max.x += wk.t_delta.x;
    wk.tile.x += wk.stp.x;
  } else {
    wk.t_max.y += wk.t_delta.y;
    wk.tile.y += wk.stp.y;
  }
  return all(greaterThanEqual(wk.tile, ivec2(0))) && all(lessThan(wk.tile, ntiles));
}

// Part u in [0, 1] of a step where |v(u) - iso| < width, v linear from vs to ve; x > y if none.
vec2 band_span(float vs, float ve) {
  float lo = ptf.iso_dbm - ptf.iso_width_db, hi = ptf.iso_dbm + ptf.iso_width_db;
  float d = ve - vs;
  if (abs(d) < 1e-6) return (vs > lo && vs < hi) ? vec2(0.0, 1.0) : vec2(1.0, 0.0);
  float u0 = (lo - vs) / d, u1 = (hi - vs) / d;
  return vec2(max(min(u0, u1), 0.0), min(max(u0, u1), 1.0));
}

// Marches [ca, cb] (inside one fine tile) at step_m; a step bracketing a band is integrated across
// the located crossing. Where every shown network is farther from its band than the tile's bound
// on the field's rate of change along the ray allows it to close within a step, it jumps ahead by
// the distance that bound proves empty (`slope` in dB per metre of ray).
void march_span(inout vec4 acc, float ca, float cb, float slope) {
  float f0[PTF_MAX_NETWORKS], f1[PTF_MAX_NETWORKS];
  float s = ca;
  vec3 p0 = g_eye + g_dir * s;
  fetch_ground(p0.xy, f0);
  float k = ptf.falloff_db_per_m;
  while (s < cb && acc.a < ptf.opacity_stop && g_iterations < vv.mode.z) {
    ++g_iterations;
    float gap = 1e30;
    float z0 = p0.z - ptf.ground_z_m;
    for (int i = 0; i < PTF_MAX_NETWORKS; ++i)
      if (ptf_network_shown(i)) gap = min(gap, abs(f0[i] - k * z0 - ptf.iso_dbm) - ptf.iso_width_db);
    float jump = gap / slope;
    if (jump > ptf.step_m) {
      s += jump;
      if (s >= cb) break;
      p0 = g_eye + g_dir * s;
      fetch_ground(p0.xy, f0);
      continue;
    }
    float e = min(s + ptf.step_m, cb);
    vec3 p1 = g_eye + g_dir * e;
    fetch_ground(p1.xy, f1);
    vec2 span = vec2(1.0, 0.0);
    float z1 = p1.z - ptf.ground_z_m;
    for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
      if (!ptf_network_shown(i)) continue;
      vec2 b = band_span(f0[i] - k * z0, f1[i] - k * z1);
      if (b.x < b.y) span = vec2(min(span.x, b.x), max(span.y, b.y));
    }
    if (span.x < span.y) {
      float len = e - s;
      float a = s + span.x * len, b = s + span.y * len;
      int m = clamp(int(ceil((b - a) / ptf.refine_step_m)), 1, SUBSTEPS_MAX);
      float sub = (b - a) / float(m);
      // Gradients and confidence once per crossing, at its middle; values interpolated per sub-step.
      float fm[PTF_MAX_NETWORKS];
      vec3 pm = g_eye + g_dir * (0.5 * (a + b));
      float um = (0.5 * (a + b) - s) / max(len, 1e-6);
      for (int i = 0; i < PTF_MAX_NETWORKS; ++i) fm[i] = mix(f0[i], f1[i], um);
      PtfSample smp = build_sample(pm, fm);
      for (int q = 0; q < m && acc.a < ptf.opacity_stop; ++q) {
        float t = a + (float(q) + 0.5) * sub;
        float u = (t - s) / max(len, 1e-6);
        vec3 pos = g_eye + g_dir * t;
        float drop = k * (pos.z - ptf.ground_z_m);
        smp.position_enu_m = pos;
        smp.view_dir = normalize(pos - g_eye);
        for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
          smp.ground_dbm[i] = mix(f0[i], f1[i], u);
          smp.value_dbm[i] = smp.ground_dbm[i] - drop;
        }
        composite(acc, ptf_evaluate(smp), sub);
      }
    }
    s = e;
    p0 = p1;
    f0 = f1;
  }
}

// Coarse tiles first; inside an active coarse segment, fine tiles; march only what is left.
vec4 march_accelerated(float t0, float t1) {
  vec4 acc = vec4(0.0);
  float fine_m = vv.grid.w, coarse_m = vv.grid.w * float(vv.mode.w);
  ivec2 nfine = vv.grid_size.zw, ncoarse = vv.tiles_coarse.xy;
  TileWalk c = walk_start(t0, coarse_m, ncoarse);
  float t = t0;
  while (t < t1 && acc.a < ptf.opacity_stop && g_iterations < vv.mode.z) {
    ++g_iterations;
    float te = min(min(c.t_max.x, c.t_max.y), t1);
    float coarse_slope;
    vec2 act = active_interval(1, c.tile, t, te, coarse_slope);
    if (act.x < act.y) {
      TileWalk f = walk_start(act.x, fine_m, nfine);
      float tf = act.x;
      while (tf < act.y && acc.a < ptf.opacity_stop && g_iterations < vv.mode.z) {
        ++g_iterations;
        float tfe = min(min(f.t_max.x, f.t_max.y), act.y);
        float slope;
        vec2 span = active_interval(0, f.tile, tf, tfe, slope);
        if (span.x < span.y) march_span(acc, span.x, span.y, slope);
        tf = tfe;
        if (!walk_next(f, nfine)) break;
      }
    }
    t = te;
    if (!walk_next(c, ncoarse)) break;
  }
  return acc;
}

vec4 march_floor(float t0) {
  vec3 p = g_eye + g_dir * t0;
  float f[PTF_MAX_NETWORKS];
  fetch_ground(p.xy, f);
  vec3 c = vec3(0.0);
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i)
    if (ptf_network_shown(i)) c += ptf_network_color(i) * clamp((f[i] - ptf.iso_dbm) / 40.0 + 0.5, 0.0, 1.0);
  return vec4(c * 0.05, 0.05);
}

// Premultiplied volume colour for one pixel centre (pixel coordinates, row 0 at the top) of
// view `view`: the ray, and with it every view-dependent PTF term, starts at that eye.
vec4 march_pixel(vec2 frag, int view) {
  VolumeEye eye = vv.eyes[view];
  vec2 ndc = frag / vv.extent.xy * 2.0 - 1.0;
  vec4 pn = eye.inv_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 near_point = pn.xyz / pn.w;
  g_eye = eye.eye_enu.xyz;
  g_dir = normalize(near_point - g_eye);
  g_light = normalize(ptf.light_dir_enu.xyz);
  g_iterations = 0;
  float t0 = max(length(near_point - g_eye), ptf.front_clip_m);
  float t1 = 1e30;
  float d = texelFetch(scene_depth, ivec3(frag, view), 0).r;
  if (d > 0.0) t1 = eye.eye_enu.w / (d * dot(g_dir, eye.forward_enu.xyz));
  vec3 bmin = vec3(vv.grid.xy, ptf.box_bottom_m);
  vec3 bmax = vec3(vv.grid.xy + vec2(vv.grid_size.xy - 1) * vv.grid.z, ptf.box_top_m);
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0 / g_dir[a];
    float ta = (bmin[a] - g_eye[a]) * inv, tb = (bmax[a] - g_eye[a]) * inv;
    t0 = max(t0, min(ta, tb));
    t1 = min(t1, max(ta, tb));
  }
  if (!(t0 < t1)) return vec4(0.0);
  if (vv.mode.x == 2) return march_floor(t0);
  if (vv.mode.x == 1) return march_accelerated(t0, t1);
  return march_reference(t0, t1);
}

#endif
