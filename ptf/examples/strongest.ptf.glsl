// Strongest network: every band surface takes the colour of the shown network with the strongest signal beneath it, so the surfaces show who serves each spot.
// @param float opacity_gain = 1 [0, 2]

PtfOutput ptf_user(PtfSample s) {
  int best = ptf_strongest(s);
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    ptf_accum_add(acc, ptf_network_color(best) * ptf_diffuse(n, s.light_dir), opacity_gain * ptf.base_opacity * bw);
  }
  return ptf_accum_end(acc);
}
