#version 450
#extension GL_GOOGLE_include_directive : require
#include "tree_impostor.glsl"
// One orthographic capture of the tree model for its impostor (SceneRenderer, at start-up).
layout(location = 0) in vec3 in_pos;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_color;
layout(push_constant) uniform Capture {
  vec4 centre_radius;   // xyz: bounding cylinder's centre, w: its radius (model units)
  vec4 towards_camera;  // xyz: unit direction from the centre to the camera (model frame), w: half-height
} capture;
layout(location = 0) out vec3 v_normal;  // in the capture frame: right, up, towards the camera
layout(location = 1) out vec3 v_color;
void main() {
  vec3 f = capture.towards_camera.xyz;
  vec3 right, up;
  impostor_basis(f, right, up);
  vec3 d = in_pos - capture.centre_radius.xyz;
  vec2 extent = impostor_extent(f, capture.centre_radius.w, capture.towards_camera.w);
  float r = length(vec2(capture.centre_radius.w, capture.towards_camera.w));  // bounds the depth
  // Vulkan clip space: y down (row 0 is the top of the capture), depth 1 nearest (reversed Z).
  gl_Position = vec4(dot(d, right) / extent.x, -dot(d, up) / extent.y, 0.5 + 0.5 * dot(d, f) / r, 1.0);
  v_normal = vec3(dot(in_normal, right), dot(in_normal, up), dot(in_normal, f));
  v_color = in_color;
}
