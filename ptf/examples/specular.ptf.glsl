// Specular augmentation (paper Alg. 2) as a user PTF: band surfaces with a white highlight that also adds opacity where the surface faces the light.
// @param float strength = 1 [0, 2]

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    vec3 c = ptf_network_color(i) * ptf_diffuse(n, s.light_dir);
    float a = ptf.base_opacity * bw;
    float sp = strength * (ptf_specular(s.light_dir, n) * ptf.specular_term);
    a += sp * bw;
    c += vec3(sp);
    ptf_accum_add(acc, c, a);
  }
  return ptf_accum_end(acc);
}
