// @brief The PTF parameter block (std140); mirrors ptf/include/ptf/ptf_params.hpp member for member.
// The includer defines PTF_SET and PTF_BINDING before including this file.
#ifndef PTF_PARAMS_GLSL
#define PTF_PARAMS_GLSL

const int PTF_MAX_NETWORKS = 8;
const int PTF_MAX_CHANNELS = 16;
const int PTF_MAX_MASK_VERTICES = 16;
const int PTF_USER_VEC4S = 16;

const int PTF_ANALYTIC_NONE = 0;
const int PTF_ANALYTIC_THRESHOLD = 1;
const int PTF_ANALYTIC_STRONGEST = 2;
const int PTF_ANALYTIC_NOT_STRONGEST = 3;
const int PTF_ANALYTIC_DIFFERENCE = 4;
const int PTF_MASK_NONE = 0;
const int PTF_MASK_POLYGON = 1;
const int PTF_MASK_CONFIDENCE = 2;
const int PTF_MASK_HIDE = 0;

struct PtfNetwork {
  vec4 color;
  int enabled;
  int channel;
  int pad0_;
  int pad1_;
};

layout(set = PTF_SET, binding = PTF_BINDING, std140) uniform PtfBlock {
  float iso_dbm;
  float iso_width_db;
  float base_opacity;
  float falloff_db_per_m;
  int silhouette_on;
  float silhouette_term;
  float silhouette_band_bottom;
  float silhouette_band_top;
  float silhouette_alpha_min;
  float silhouette_alpha_max;
  int specular_on;
  float specular_term;
  float specular_shininess;
  int intersection_on;
  int intersection_same_channel;
  float intersection_opacity;
  vec4 intersection_color;
  float step_m;
  float refine_step_m;
  float opacity_stop;
  float front_clip_m;
  float box_bottom_m;
  float box_top_m;
  float ground_z_m;
  float fov_y_deg;
  vec4 light_dir_enu;
  int analytic_mode;
  float threshold_dbm;
  int network_a;
  int network_b;
  vec4 color_above;
  vec4 color_below;
  float difference_range_db;
  int mask_mode;
  int mask_action;
  float mask_confidence_min;
  int mask_vertex_count;
  int network_count;
  uint channel_enable_mask;
  int color_by_channel;
  vec4 mask_polygon_enu_m[PTF_MAX_MASK_VERTICES / 2];
  vec4 channel_color[PTF_MAX_CHANNELS];
  PtfNetwork networks[PTF_MAX_NETWORKS];
  vec4 user[PTF_USER_VEC4S];  // user PTF parameters (macros named after them, see ptf_source.hpp)
  vec4 clip_plane_enu;        // kept where dot(xyz, p) >= w; all zero keeps everything
} ptf;

#endif
