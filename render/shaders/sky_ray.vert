#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
// The sky's full-screen quad: sky.vert's quad (which the volume pass also draws), carrying each
// corner's view ray. A quad rather than one oversized triangle: no vertex leaves the clip
// volume, so no driver clips it (lavapipe's clipper loses the view of clipped primitives under
// multiview, see docs/STEREO.md). The ray (unnormalized, ENU) is an affine function of the
// screen position, so the rasterizer's interpolation gives every pixel's ray exactly and the
// fragment shader does no matrix work.
layout(location = 0) out vec3 v_ray;
const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
void main() {
  vec2 ndc = kCorners[gl_VertexIndex];
  // Reversed Z: depth 1 is the near plane; any point on the ray gives its direction.
  vec4 p = VIEW.inv_view_proj * vec4(ndc, 1.0, 1.0);
  v_ray = p.xyz / p.w - VIEW.eye_enu.xyz;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
