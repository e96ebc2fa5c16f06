// Not the strongest: a network's band surface is painted the warning colour where another shown network is stronger beneath it (clients there would roam away), and its own colour where it wins.
// @param color warning = (0.95, 0.1, 0.08)

PtfOutput ptf_user(PtfSample s) {
  int best = ptf_strongest(s);
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    vec3 albedo = s.ground_dbm[i] < s.ground_dbm[best] ? warning : ptf_network_color(i);
    ptf_accum_add(acc, albedo * ptf_diffuse(n, s.light_dir), ptf.base_opacity * bw);
  }
  return ptf_accum_end(acc);
}
