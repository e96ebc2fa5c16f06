// Uniforms shared by every scene pass; mirrors render/src/frame_uniforms.hpp (std140).
// One pass draws one view, or both eyes at once with VK_KHR_multiview: each eye's matrices are
// `frame.views[gl_ViewIndex]` (gl_ViewIndex is 0 in a single-view pass), so the per-view and
// multiview paths run the same code.
#extension GL_EXT_multiview : require
struct ViewUniforms {
  mat4 view_proj;      // ENU metres -> clip
  mat4 inv_view_proj;  // clip -> ENU metres
  vec4 eye_enu;        // xyz: eye position (ENU m), w: near plane (m)
};
layout(set = 0, binding = 0, std140) uniform FrameUniforms {
  ViewUniforms views[2];
  vec4 sun_dir;        // xyz: unit vector towards the sun (ENU), w: sun intensity
  vec4 sun_color;      // rgb linear
  vec4 sky_zenith;     // rgb linear
  vec4 sky_horizon;    // rgb linear
  vec4 ground_color;   // rgb linear: sky below the horizon and ambient bounce
  vec4 params;         // x: use cubemap (0/1), y: haze distance (m), z, w: unused
} frame;
#define VIEW frame.views[gl_ViewIndex]
