// Silhouette (paper Alg. 1) as a user PTF: each shown network's band surface, lit in its colour, made more opaque and brighter where it turns edge-on to this eye.
// @param float strength = 1 [0, 2]

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    vec3 c = ptf_network_color(i) * ptf_diffuse(n, s.light_dir);
    float a = ptf.base_opacity * bw;
    vec2 edge = strength * ptf_silhouette_terms(s.view_dir, n);
    a += edge.x * bw;
    c += vec3(edge.y);
    ptf_accum_add(acc, c, a);
  }
  return ptf_accum_end(acc);
}
