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
  mat4 view_proj;      // ENU metres -> Vulkan clip (the band shells' proxy geometry)
  vec4 eye_enu;        // xyz: this view's eye (ENU m), w: near plane (m)
  vec4 forward_enu;    // xyz: unit forward axis of this view
};
// Uniforms of the volume pass; mirrors VolumeViewGpu in render/src/volume_renderer.cpp.
layout(set = 0, binding = 0, std140) uniform VolumeView {
  VolumeEye eyes[2];
  vec4 grid;           // xy: ENU of node (0,0), z: cell (m), w: skip tile side (m)
  ivec4 grid_size;     // nodes x, y; fine tiles x, y
  ivec4 mode;          // x: pixel pitch (1, or 2 for the half-resolution march); y: packed layers; z: iteration
                       // cap; w: 1 = full-resolution pixels over the half-size interval image (the marked
                       // pixels of the half-resolution path: the union of the 2x2 texels around the pixel)
  vec4 extent;         // target width, height (pixels)
} vv;
layout(set = 0, binding = 2) uniform sampler2DArray field_tex;  // linear: values, then confidence
// texelFetch per tile: see tile_window below.
layout(set = 0, binding = 3) uniform usampler2DArray tile_tex;
layout(set = 0, binding = 4) uniform sampler2DArray scene_depth;  // reversed-Z scene depth, layer = view
// linear: (dF/dx, dF/dy) of networks 2L, 2L + 1 in layer L, on the half-cell grid (pack_layers)
layout(set = 0, binding = 5) uniform sampler2DArray gradient_tex;
// Band shells (MARCH_MODE 3): per pixel (x: first entry into a shell, y: minus the last exit),
// ray parameters in metres from this view's eye, from the shell pre-pass (volume_shell.frag).
layout(set = 0, binding = 7) uniform sampler2DArray shell_interval;

// The march mode (0 reference, 1 accelerated, 2 floor, 3 accelerated inside the band shells) is a
// specialization constant, one pipeline per mode: lavapipe runs both sides of every `if` (masked), so a mode
// chosen by a uniform paid for the other modes' code (measured: the floor pass took 10x its own cost).
layout(constant_id = 0) const int MARCH_MODE = 1;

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
  vec4 b = ptf_slots() > 4 && vv.mode.y > 1 ? texture(field_tex, vec3(uv, 1.0)) : vec4(0.0);
  f[0] = a.x; f[1] = a.y; f[2] = a.z; f[3] = a.w;
  f[4] = b.x; f[5] = b.y; f[6] = b.z; f[7] = b.w;
}

bool any_value_in_band(float f[PTF_MAX_NETWORKS], float z) {
  float drop = ptf.falloff_db_per_m * (z - ptf.ground_z_m);
  for (int i = 0; i < ptf_slots(); ++i)
    if (ptf_network_shown(i) && ptf_value_in_band(f[i] - drop)) return true;
  return false;
}

// 1 inside the mask polygon (or when no polygon mask is set), 0 outside.
float sample_mask(vec3 pos) {
  return ptf_mask_mode() == PTF_MASK_POLYGON ? (ptf_inside_polygon(pos.xy) ? 1.0 : 0.0) : 1.0;
}

// Fills the PTF inputs at pos from already fetched F; gradients (central differences at half a
// cell) from the gradient table.
PtfSample build_sample(vec3 pos, float f[PTF_MAX_NETWORKS]) {
  PtfSample s;
  s.position_enu_m = pos;
  s.view_dir = normalize(pos - g_eye);
  s.light_dir = g_light;
  vec2 guv = ((pos.xy - vv.grid.xy) / (0.5 * vv.grid.z) + 0.5) / vec2(2 * vv.grid_size.xy - 1);
  vec2 g[PTF_MAX_NETWORKS];
  for (int l = 0; l < (ptf_slots() + 1) / 2; ++l) {
    vec4 t = texture(gradient_tex, vec3(guv, float(l)));
    g[2 * l] = t.xy;
    g[2 * l + 1] = t.zw;
  }
  vec4 ca = vec4(1.0), cb = vec4(1.0);
  if (PTF_NEEDS_CONFIDENCE || ptf_mask_mode() == PTF_MASK_CONFIDENCE) {  // the only PTF input that reads confidence
    vec2 uv = field_uv(pos.xy);
    ca = texture(field_tex, vec3(uv, float(vv.mode.y)));
    cb = ptf_slots() > 4 && vv.mode.y > 1 ? texture(field_tex, vec3(uv, float(vv.mode.y + 1))) : vec4(1.0);
  }
  float conf[PTF_MAX_NETWORKS] = float[](ca.x, ca.y, ca.z, ca.w, cb.x, cb.y, cb.z, cb.w);
  float drop = ptf.falloff_db_per_m * (pos.z - ptf.ground_z_m);
  for (int i = 0; i < ptf_slots(); ++i) {
    s.ground_dbm[i] = f[i];
    s.value_dbm[i] = f[i] - drop;
    s.gradient[i] = vec3(g[i], -ptf.falloff_db_per_m);
    s.confidence[i] = conf[i];
  }
  s.mask = sample_mask(pos);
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

// Tile table layers (see VolumeRenderer::pack_layers): networks 0-3, then 4-7, each component
// packHalf2x16(min F, max F) rounded outwards; then the float bits of (max |dF/dx|, max |dF/dy|)
// over all networks, packHalf2x16 of (min, max) of F over all networks, and the same over the
// BLOCK_TILES x BLOCK_TILES block the tile lies in. Half bounds halve the walk's fetches per tile
// (they cost more than its maths).
const int BLOCK_TILES = 4;  // VolumeRenderer kBlockTiles

// The part [ha, hb] of [ta, tb] (ha >= hb: none) where the ray's height lies within the heights a
// band can reach where F lies in [r.x, r.y]: [r.x - iso - w, r.y - iso + w] / k above ground.
vec2 band_height_window(vec2 r, float ta, float tb) {
  float k = ptf.falloff_db_per_m;
  float zlo = ptf.ground_z_m + (r.x - ptf.iso_dbm - ptf.iso_width_db) / k;
  float zhi = ptf.ground_z_m + (r.y - ptf.iso_dbm + ptf.iso_width_db) / k;
  vec2 w;
  if (abs(g_dir.z) < 1e-9) {
    w = g_eye.z > zlo && g_eye.z < zhi ? vec2(ta, tb) : vec2(tb, ta);
  } else {
    float za = (zlo - g_eye.z) / g_dir.z, zb = (zhi - g_eye.z) / g_dir.z;
    w = vec2(max(ta, min(za, zb)), min(tb, max(za, zb)));
  }
  return r.x <= r.y ? w : vec2(tb, ta);
}

// [min, max] of F over this tile and the shown networks (x > y: none shown), exact for the bilinear
// field, whose values over the tile lie within those of its corner nodes. A variant with every
// network shown reads the all-network bounds, one fetch (left in `all_nets` for tile_slope): the
// same values as the per-network bounds give then (halves are rounded monotonically), so variants
// and the generic pipeline walk alike.
vec2 tile_range(ivec2 tile, out uvec4 all_nets) {
  all_nets = uvec4(0u);
  vec2 r = vec2(1e30, -1e30);
  if (ptf_all_shown()) {
    all_nets = texelFetch(tile_tex, ivec3(tile, 2), 0);
    r = unpackHalf2x16(all_nets.z);
  } else {
    uvec4 b0 = texelFetch(tile_tex, ivec3(tile, 0), 0);
    uvec4 b1 = ptf_upper_slots_shown() && vv.mode.y > 1 ? texelFetch(tile_tex, ivec3(tile, 1), 0) : uvec4(0u);
    uint bits[PTF_MAX_NETWORKS] = uint[](b0.x, b0.y, b0.z, b0.w, b1.x, b1.y, b1.z, b1.w);
    for (int i = 0; i < ptf_slots(); ++i) {
      if (!ptf_network_shown(i)) continue;
      vec2 ri = unpackHalf2x16(bits[i]);
      r = vec2(min(r.x, ri.x), max(r.y, ri.y));
    }
  }
  return r;
}

// band_height_window over this tile (tile_range).
vec2 tile_window(ivec2 tile, float ta, float tb, out uvec4 all_nets) {
  return band_height_window(tile_range(tile, all_nets), ta, tb);
}

// Bound on |d field / dt| over a fine tile (dB per metre of ray): |dF/dx| |dx| + |dF/dy| |dy| +
// k |dz|. `all_nets`: tile layer 2 when tile_window fetched it (else it is fetched here).
float tile_slope(ivec2 tile, uvec4 all_nets) {
  if (!ptf_all_shown()) all_nets = texelFetch(tile_tex, ivec3(tile, 2), 0);
  vec2 g = uintBitsToFloat(all_nets.xy);
  return g.x * abs(g_dir.x) + g.y * abs(g_dir.y) + ptf.falloff_db_per_m * abs(g_dir.z) + 1e-4;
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

// Band crossings found by one walk, shaded after it. lavapipe runs both sides of every `if`
// (masked), so shading inside the stepping loop would cost a full PTF call per step; shading in
// its own loop costs one call per sub-sample of a real crossing.
const int CROSSINGS_MAX = 4;
const float SCAN_STEP = 1.0;  // scan step in units of step_m (2 measured no faster, see docs/VOLUME.md)
struct Crossings {
  float a[CROSSINGS_MAX];  // ray parameters of band entry ...
  float b[CROSSINGS_MAX];  // ... and exit
  int n;
};

// Adds the band stretch [a, b], merged into the last crossing when it continues it; false when the
// list is full (nothing added).
bool add_crossing(inout Crossings cr, float a, float b) {
  if (cr.n > 0 && a <= cr.b[cr.n - 1] + 1e-3) {
    cr.b[cr.n - 1] = max(cr.b[cr.n - 1], b);
    return true;
  }
  if (cr.n == CROSSINGS_MAX) return false;
  cr.a[cr.n] = a;
  cr.b[cr.n] = b;
  ++cr.n;
  return true;
}

// Stretches of the ray the walk found worth scanning (each a merged run of tiles' windows),
// with the largest tile slope bound over each (dB per metre of ray).
const int SEGMENTS_MAX = 8;
struct Segments {
  float a[SEGMENTS_MAX];
  float b[SEGMENTS_MAX];
  float slope[SEGMENTS_MAX];
  int n;
};

// Where the first block (of BLOCK_TILES x BLOCK_TILES tiles) from t on whose all-network bounds the
// ray's height can meet lets a band begin (t1 if none): the tiles before it cannot hold a crossing
// for any shown set, so the tile walk starts there and lists the same stretches. A flat loop of one
// fetch a block: exterior rays cross most of the box's height above every band.
float skip_empty_blocks(float t, float t1) {
  ivec2 ntiles = vv.grid_size.zw;
  ivec2 nblocks = (ntiles + BLOCK_TILES - 1) / BLOCK_TILES;
  TileWalk bw = walk_start(t, float(BLOCK_TILES) * vv.grid.w, nblocks);
  while (t < t1 && g_iterations < vv.mode.z) {
    ++g_iterations;
    float te = min(min(bw.t_max.x, bw.t_max.y), t1);
    uint bounds = texelFetch(tile_tex, ivec3(min(bw.tile * BLOCK_TILES, ntiles - 1), 2), 0).w;
    vec2 w = band_height_window(unpackHalf2x16(bounds), t, te);
    if (w.x < w.y) return w.x;
    t = te;
    if (!walk_next(bw, nblocks)) break;
  }
  return t1;
}

// Walks the fine tiles from t to t1 and lists, per tile, where the ray can meet a shown network's
// band (tile_window), merging stretches that touch. Returns where the next walk starts (t1 when
// the ray is done, else the start of the first stretch that did not fit). No scanning happens in
// this loop: lavapipe runs a loop body at least once per entry, so a scan loop nested here cost
// one scan step per tile.
float collect_segments(inout Segments sg, float t, float t1) {
  ivec2 ntiles = vv.grid_size.zw;
  t = skip_empty_blocks(t, t1);
  TileWalk wk = walk_start(t, vv.grid.w, ntiles);
  while (t < t1 && g_iterations < vv.mode.z) {
    ++g_iterations;
    float te = min(min(wk.t_max.x, wk.t_max.y), t1);
    uvec4 all_nets;
    vec2 h = tile_window(wk.tile, t, te, all_nets);
    float ha = h.x, hb = h.y;
    if (ha < hb) {
      float slope = tile_slope(wk.tile, all_nets);
      if (sg.n > 0 && ha <= sg.b[sg.n - 1] + 1e-3) {
        sg.b[sg.n - 1] = hb;
        sg.slope[sg.n - 1] = max(sg.slope[sg.n - 1], slope);
      } else if (sg.n == SEGMENTS_MAX) {
        return ha;
      } else {
        sg.a[sg.n] = ha;
        sg.b[sg.n] = hb;
        sg.slope[sg.n] = slope;
        ++sg.n;
      }
    }
    t = te;
    if (!walk_next(wk, ntiles)) break;
  }
  return t1;
}

// Steps through the segments at step_m in one flat loop and records where the ray is inside a
// shown network's band: within a step the field is taken linear, so the band entry and exit are
// located in the step. Where every shown network is farther from its band than the segment's
// slope bound allows it to close within a step, it jumps ahead by the distance that bound proves
// empty. Moving to the next segment takes one step without a band test. False when the crossing
// list filled; the march then resumes at `resume`.
bool scan_segments(inout Crossings cr, Segments sg, out float resume) {
  resume = 0.0;
  if (sg.n == 0) return true;
  float f0[PTF_MAX_NETWORKS], f1[PTF_MAX_NETWORKS];
  int c = 0;
  float s = sg.a[0];
  vec3 p0 = g_eye + g_dir * s;
  fetch_ground(p0.xy, f0);
  bool gap = false;  // this step moves to segment c's start
  float k = ptf.falloff_db_per_m;
  while (c < sg.n && g_iterations < vv.mode.z) {
    ++g_iterations;
    float cb = sg.b[c];
    float dist = 1e30;
    float z0 = p0.z - ptf.ground_z_m;
    for (int i = 0; i < ptf_slots(); ++i)
      if (ptf_network_shown(i)) dist = min(dist, abs(f0[i] - k * z0 - ptf.iso_dbm) - ptf.iso_width_db);
    float jump = dist / sg.slope[c];
    float step = SCAN_STEP * ptf.step_m;
    float e = gap ? sg.a[c] : min(s + max(jump, step), cb);
    vec3 p1 = g_eye + g_dir * e;
    fetch_ground(p1.xy, f1);
    if (!gap && jump <= step) {
      vec2 span = vec2(1.0, 0.0);
      float z1 = p1.z - ptf.ground_z_m;
      for (int i = 0; i < ptf_slots(); ++i) {
        if (!ptf_network_shown(i)) continue;
        vec2 bs = band_span(f0[i] - k * z0, f1[i] - k * z1);
        if (bs.x < bs.y) span = vec2(min(span.x, bs.x), max(span.y, bs.y));
      }
      if (span.x < span.y && !add_crossing(cr, s + span.x * (e - s), s + span.y * (e - s))) {
        resume = s;
        return false;
      }
    }
    bool ended = !gap && e >= cb;
    s = e;
    p0 = p1;
    f0 = f1;
    gap = false;
    if (ended) {
      ++c;
      gap = true;
    }
  }
  return true;
}

// PTF samples of the crossing [a, b]: an even number, about one per refine_step_m of crossing
// (2 ... 48), at the midpoints of equal parts, which integrates the band's tent weight without
// over-weighting its peak. refine_step_m 1 m instead of the default 0.5 m measured 20-30% faster
// for ~4 dB less PSNR against the converged march (45 dB at worst on the golden cameras).
int crossing_samples(float a, float b) { return 2 * clamp(int(ceil((b - a) / (2.0 * ptf.refine_step_m))), 1, 24); }

// Composites every crossing's samples in one flat loop (a loop per crossing would cost, per
// crossing, the slowest lane's count and at least one PTF call). (Taking the gradient once per
// crossing was 15-25% faster but moved the dome peaks' shading by up to 90/255, where grazing
// crossings are long.)
void shade_crossings(inout vec4 acc, Crossings cr) {
  int q = 0, j = 0;
  int m = cr.n > 0 ? crossing_samples(cr.a[0], cr.b[0]) : 0;
  while (q < cr.n && acc.a < ptf.opacity_stop) {
    float a = cr.a[q], sub = (cr.b[q] - a) / float(m);
    vec3 pos = g_eye + g_dir * (a + (float(j) + 0.5) * sub);
    float f[PTF_MAX_NETWORKS];
    fetch_ground(pos.xy, f);
    composite(acc, ptf_evaluate(build_sample(pos, f)), sub);
    if (++j == m) {
      j = 0;
      ++q;
      m = q < cr.n ? crossing_samples(cr.a[q], cr.b[q]) : 0;
    }
  }
}

// Alternates walks (listing stretches to scan), scans (locating up to CROSSINGS_MAX crossings) and
// shading them, until the ray leaves the box or is opaque.
vec4 march_accelerated(float t0, float t1) {
  vec4 acc = vec4(0.0);
  float t = t0;
  while (t < t1 && acc.a < ptf.opacity_stop && g_iterations < vv.mode.z) {
    Segments sg;
    sg.n = 0;
    float walked = collect_segments(sg, t, t1);
    Crossings cr;
    cr.n = 0;
    float resume;
    t = scan_segments(cr, sg, resume) ? walked : resume;
    shade_crossings(acc, cr);
  }
  return acc;
}

vec4 march_floor(float t0) {
  vec3 p = g_eye + g_dir * t0;
  float f[PTF_MAX_NETWORKS];
  fetch_ground(p.xy, f);
  vec3 c = vec3(0.0);
  for (int i = 0; i < ptf_slots(); ++i)
    if (ptf_network_shown(i)) c += ptf_network_color(i) * clamp((f[i] - ptf.iso_dbm) / 40.0 + 0.5, 0.0, 1.0);
  return vec4(c * 0.05, 0.05);
}

// The ray parameters [x, y] on the kept side of ptf.clip_plane_enu (dot(n, p) >= w; all of the
// ray when the plane is unset). Applied in every mode before the march, so the shells' interval,
// the floor's entry and the marches all start and stop at the plane. CPU mirror: clip_interval
// in ptf_reference.cpp.
vec2 clip_plane_interval(vec3 eye, vec3 dir) {
  vec3 n = ptf.clip_plane_enu.xyz;
  float side = dot(n, eye) - ptf.clip_plane_enu.w;  // >= 0: the eye is on the kept side
  float rate = dot(n, dir);
  if (abs(rate) < 1e-9) return side >= 0.0 ? vec2(0.0, 1e30) : vec2(1e30, 0.0);
  float t = -side / rate;
  return rate > 0.0 ? vec2(max(t, 0.0), 1e30) : vec2(0.0, t);
}

// Premultiplied volume colour for one pixel centre (pixel coordinates of the render area, row 0
// at the top) of view `view`: the ray, and with it every view-dependent PTF term, starts at that
// eye. The shell interval image has one texel per vv.mode.x pixels on each axis.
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
  vec2 kept = clip_plane_interval(g_eye, g_dir);
  t0 = max(t0, kept.x);
  t1 = min(t1, kept.y);
  if (MARCH_MODE == 3) {  // only where the band shells' pre-pass saw the ray meet a shell
    // A marked pixel lies between the rays of texels lo .. lo + 1 (volume_upsample.glsl); its shells
    // are those of the union of their intervals (boxes are several texels wide on screen).
    ivec2 lo = ivec2(frag) / (vv.mode.w == 1 ? 2 : vv.mode.x);
    ivec2 reach = vv.mode.w * clamp(((ivec2(vv.extent.xy) + 1) >> 1) - 1 - lo, 0, 1);
    vec2 shell = vec2(1e30);
    for (int k = 0; k < 4; ++k)
      shell = min(shell, texelFetch(shell_interval, ivec3(lo + ivec2(k & 1, k >> 1) * reach, view), 0).xy);
    t0 = max(t0, shell.x);
    t1 = min(t1, -shell.y);
  }
  if (!(t0 < t1)) return vec4(0.0);
  if (MARCH_MODE == 2) return march_floor(t0);
  if (MARCH_MODE == 1 || MARCH_MODE == 3) return march_accelerated(t0, t1);
  return march_reference(t0, t1);
}

#endif
