// Threshold highlight: the surface where each shown network's signal falls to the design target (default -67 dBm), drawn in one colour, lit, whatever the iso value.
// @march every_sample
// @param float threshold_dbm = -67 [-100, -30]
// @param float width_db = 1 [0.2, 5]
// @param float opacity = 0.6 [0, 1]
// @param color highlight = (0.1, 0.9, 0.25)

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_network_shown(i)) continue;
    float d = abs(s.value_dbm[i] - threshold_dbm);
    if (d >= width_db) continue;
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    ptf_accum_add(acc, highlight * ptf_diffuse(n, s.light_dir), opacity * (1.0 - d / width_db));
  }
  return ptf_accum_end(acc);
}
