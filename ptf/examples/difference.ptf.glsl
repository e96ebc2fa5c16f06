// Difference of two networks: only network A's band surface, white where A and B are equal, shading to one colour where A is stronger and another where B is, saturating at range_db.
// @param int network_a = 0 [0, 7]
// @param int network_b = 1 [0, 7]
// @param float range_db = 20 [1, 60]
// @param color a_stronger = (0.95, 0.1, 0.08)
// @param color b_stronger = (0.1, 0.3, 0.95)

PtfOutput ptf_user(PtfSample s) {
  PtfOutput o = PtfOutput(vec3(0.0), 0.0);
  int a = network_a, b = network_b;
  if (!ptf_in_band(s, a)) return o;
  float d = clamp((s.ground_dbm[a] - s.ground_dbm[b]) / range_db, -1.0, 1.0);
  vec3 albedo = d >= 0.0 ? mix(vec3(1.0), a_stronger, d) : mix(vec3(1.0), b_stronger, -d);
  vec3 n = ptf_facing_normal(s.gradient[a], s.view_dir);
  o.color = albedo * ptf_diffuse(n, s.light_dir);
  o.opacity = clamp(ptf.base_opacity * ptf_band_weight(s.value_dbm[a]), 0.0, 1.0);
  return o;
}
