// Co-channel overlap count: band surfaces coloured by how many shown networks on the surface's channel exceed the interference level (default -82 dBm) at that point: one is fine (own colour), two is a warning, three or more is bad.
// @param float level_dbm = -82 [-100, -40]
// @param color two_color = (1.0, 0.8, 0.1)
// @param color many_color = (0.95, 0.1, 0.08)

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    int count = 0;
    for (int j = 0; j < PTF_MAX_NETWORKS; ++j)
      if (ptf_network_shown(j) && ptf.networks[j].channel == ptf.networks[i].channel && s.value_dbm[j] > level_dbm) ++count;
    vec3 albedo = count >= 3 ? many_color : count == 2 ? two_color : ptf_network_color(i);
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    ptf_accum_add(acc, albedo * ptf_diffuse(n, s.light_dir), ptf.base_opacity * bw);
  }
  return ptf_accum_end(acc);
}
