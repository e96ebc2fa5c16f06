// Tree impostors: the geometry of a capture, shared by the start-up capture (tree_capture.vert)
// and the cards (tree_impostor.vert). The model is taken as symmetric about its vertical axis, so
// one azimuth serves every view: captures differ only in elevation, and a card turns the
// capture's right axis to the horizontal one of its own view. Model frame: base at the origin,
// unit height and unit crown diameter (an instance's scale maps it to metres).
//
// Bounds: a vertical cylinder about `centre` (radius `radius_xy`, half-height `half_z`) holds
// the model; a capture and a card cover that cylinder's outline and no more.

// Right and up of a capture seen from the unit direction `f` (model frame, towards the camera);
// right is horizontal, right x up = f.
void impostor_basis(vec3 f, out vec3 right, out vec3 up) {
  vec2 h = length(f.xy) > 1e-5 ? normalize(f.xy) : vec2(1.0, 0.0);
  right = vec3(-h.y, h.x, 0.0);
  up = cross(f, right);
}

// Half-extents (right, up) of the cylinder's outline seen from `f`, with a margin of two texels
// of a 128² capture so that no texel of the model lies on a capture's edge.
vec2 impostor_extent(vec3 f, float radius_xy, float half_z) {
  const float kMargin = 1.0 + 2.0 / 64.0;
  return kMargin * vec2(radius_xy, abs(f.z) * radius_xy + length(f.xy) * half_z);
}
