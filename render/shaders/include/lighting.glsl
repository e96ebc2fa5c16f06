// Directional sun + hemisphere ambient + distance haze; all colours linear.
vec3 shade_lambert(vec3 albedo, vec3 n, vec3 world_pos) {
  float ndl = max(dot(n, frame.sun_dir.xyz), 0.0);
  float sky_share = 0.5 + 0.5 * n.z;
  vec3 ambient = mix(frame.ground_color.rgb, frame.sky_zenith.rgb, sky_share) * 0.55;
  vec3 lit = albedo * (ambient + frame.sun_color.rgb * frame.sun_dir.w * ndl);
  float dist = length(world_pos - VIEW.eye_enu.xyz);
  float haze = 1.0 - exp(-dist / max(frame.params.y, 1.0));
  return mix(lit, frame.sky_horizon.rgb, haze * 0.6);
}
