// Confidence-faded: band surfaces fade out where the survey gives little confidence (far from measured points), so planners do not trust extrapolated signal.
// @param float gamma = 1 [0.25, 4]
// @param bool grey_out = false

PtfOutput ptf_user(PtfSample s) {
  PtfAccum acc = ptf_accum_begin();
  for (int i = 0; i < PTF_MAX_NETWORKS; ++i) {
    if (!ptf_in_band(s, i)) continue;
    float bw = ptf_band_weight(s.value_dbm[i]);
    vec3 n = ptf_facing_normal(s.gradient[i], s.view_dir);
    float trust = pow(clamp(s.confidence[i], 0.0, 1.0), gamma);
    vec3 c = ptf_network_color(i) * ptf_diffuse(n, s.light_dir);
    if (grey_out) c = mix(vec3(dot(c, vec3(0.299, 0.587, 0.114))), c, trust);
    ptf_accum_add(acc, c, ptf.base_opacity * bw * (grey_out ? 1.0 : trust));
  }
  return ptf_accum_end(acc);
}
