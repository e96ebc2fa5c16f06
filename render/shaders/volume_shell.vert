#version 450
// Band shells' pre-pass: one instance per non-empty skip tile (VolumeRenderer::shell_boxes), a box
// over the tile spanning the heights where a shown network's band can lie there ([min F - iso - w,
// max F - iso + w] / k above ground over the tile's nodes, clipped to the volume box). 8 vertices
// per box, indexed with outward counter-clockwise faces, so gl_FrontFacing tells entries from exits.
// Drawn once per view (push constant), never as multiview: the boxes cross the screen edges and the
// near plane, and lavapipe's clipper loses the view index of clipped primitives (docs/STEREO.md).
#extension GL_GOOGLE_include_directive : require
#include "volume_march.glsl"
layout(push_constant) uniform ShellPush { int view; } shell_push;
layout(location = 0) in vec4 box_min;  // xyz: ENU m
layout(location = 1) in vec4 box_max;
layout(location = 0) out vec3 v_pos;        // ENU m
layout(location = 1) flat out float v_inside;  // 1 if this view's eye is inside the box

void main() {
  VolumeEye eye = vv.eyes[shell_push.view];
  int c = gl_VertexIndex;
  vec3 p = mix(box_min.xyz, box_max.xyz, bvec3((c & 1) != 0, (c & 2) != 0, (c & 4) != 0));
  // Near the box the near plane may clip its entry faces away: count that as inside (the ray then
  // starts at the near plane). 4 x near covers the near plane's corners up to ~150 degree FOVs.
  float margin = 4.0 * eye.eye_enu.w + 0.01;
  bool inside = all(greaterThan(eye.eye_enu.xyz, box_min.xyz - margin)) &&
                all(lessThan(eye.eye_enu.xyz, box_max.xyz + margin));
  v_pos = p;
  v_inside = inside ? 1.0 : 0.0;
  gl_Position = eye.view_proj * vec4(p, 1.0);
}
