#version 450
// Blends the compute pass's premultiplied volume image over the scene (premultiplied "over").
#extension GL_EXT_multiview : require
layout(set = 0, binding = 0) uniform sampler2DArray volume_image;
layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 out_color;
void main() { out_color = texelFetch(volume_image, ivec3(gl_FragCoord.xy, gl_ViewIndex), 0); }
