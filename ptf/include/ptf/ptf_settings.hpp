/// @brief PTF settings as text: the scene manifest's "ptf" object (JSON) and command-line toggles.
///
/// JSON keys (all optional; units in the names, as in PtfParams):
/// `iso_dbm, iso_width_db, base_opacity, falloff_db_per_m, step_m, refine_step_m, opacity_stop,
/// front_clip_m, box_bottom_m, box_top_m, ground_z_m, fov_y_deg, silhouette, specular,
/// intersection, same_channel` (the last four booleans), `silhouette_term, silhouette_band_bottom,
/// silhouette_band_top, silhouette_alpha_min, silhouette_alpha_max, specular_term,
/// specular_shininess, intersection_opacity, analytic` ("none", "threshold", "strongest",
/// "not-strongest", "difference"), `threshold_dbm, network_a, network_b, difference_range_db`.
/// An unknown key or a value of the wrong type is an error naming the key: a typo never becomes a
/// silently ignored setting.
#pragma once

#include <string>

#include "common/result.hpp"
#include "ptf/ptf_params.hpp"

namespace wifixr::ptf {

/// Applies a JSON object's settings over `params`, all or nothing. `where` names the source in
/// errors (e.g. "scene.json: ptf").
Status apply_settings_json(PtfParams& params, const std::string& json_text, const std::string& where);

/// Every setting above as one JSON object (keys in alphabetical order within floats, booleans,
/// integers, then "analytic"; floats as their shortest exact decimals): apply_settings_json of it
/// over any params gives back those settings exactly. The rest of PtfParams (colours, networks,
/// masks, user PTF slots) is not in it.
std::string settings_json(const PtfParams& params);

/// The name apply_settings_json takes for `mode` ("none", "threshold", ...).
const char* analytic_mode_name(AnalyticMode mode);

/// Sets the PTF toggles from a comma list: base, specular, silhouette, intersection, all
/// (base alone turns the three off; the others add to base).
Status apply_ptf_list(PtfParams& params, const std::string& list);

/// "none", "threshold", "strongest", "not-strongest", "difference".
Result<AnalyticMode> parse_analytic_mode(const std::string& name);

}  // namespace wifixr::ptf
