// Intersection (paper Alg. 3) as a user PTF: where the bands of two or more shown networks meet, draw the intersection colour instead of the surfaces.
// @param bool show_surfaces = true

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!show_surfaces || !ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    ptf_accum_add(acc, ptf_network_color(i) * ptf_diffuse(n, s.light_dir), ptf.base_opacity * bw);
  }
  PtfOutput o = ptf_accum_end(acc);
  float w;
  if (ptf_intersection(s, w)) {
    o.color = ptf.intersection_color.rgb;
    o.opacity = clamp(ptf.intersection_opacity * w, 0.0, 1.0);
  }
  return o;
}
