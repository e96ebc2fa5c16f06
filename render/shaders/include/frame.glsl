// Per-view uniforms shared by every scene pass; mirrors render/src/frame_uniforms.hpp (std140).
layout(set = 0, binding = 0, std140) uniform FrameUniforms {
  mat4 view_proj;      // ENU metres -> clip
  mat4 inv_view_proj;  // clip -> ENU metres
  vec4 eye_enu;        // xyz: eye position (ENU m), w: near plane (m)
  vec4 sun_dir;        // xyz: unit vector towards the sun (ENU), w: sun intensity
  vec4 sun_color;      // rgb linear
  vec4 sky_zenith;     // rgb linear
  vec4 sky_horizon;    // rgb linear
  vec4 ground_color;   // rgb linear: sky below the horizon and ambient bounce
  vec4 params;         // x: use cubemap (0/1), y: haze distance (m), z, w: unused
} frame;
