// @brief JSON and comma-list PTF settings with errors that name the key.
#include "ptf/ptf_settings.hpp"

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/float_text.hpp"
#include "common/json_guard.hpp"

namespace wifixr::ptf {

Result<AnalyticMode> parse_analytic_mode(const std::string& name) {
  if (name == "none") return AnalyticMode::kNone;
  if (name == "threshold") return AnalyticMode::kThreshold;
  if (name == "strongest") return AnalyticMode::kStrongest;
  if (name == "not-strongest") return AnalyticMode::kNotStrongest;
  if (name == "difference") return AnalyticMode::kDifference;
  return fail("analytic", "unknown analytic PTF '" + name +
                              "' (expected none, threshold, strongest, not-strongest, difference)");
}

namespace {

// The settings by JSON key, pointing into `p`: one table for reading and writing.
struct SettingFields {
  std::map<std::string, float*> floats;
  std::map<std::string, std::int32_t*> flags;  ///< JSON booleans
  std::map<std::string, std::int32_t*> ints;
};

SettingFields setting_fields(PtfParams& p) {
  return {{{"iso_dbm", &p.iso_dbm},
           {"iso_width_db", &p.iso_width_db},
           {"base_opacity", &p.base_opacity},
           {"falloff_db_per_m", &p.falloff_db_per_m},
           {"step_m", &p.step_m},
           {"refine_step_m", &p.refine_step_m},
           {"opacity_stop", &p.opacity_stop},
           {"front_clip_m", &p.front_clip_m},
           {"box_bottom_m", &p.box_bottom_m},
           {"box_top_m", &p.box_top_m},
           {"ground_z_m", &p.ground_z_m},
           {"fov_y_deg", &p.fov_y_deg},
           {"silhouette_term", &p.silhouette_term},
           {"silhouette_band_bottom", &p.silhouette_band_bottom},
           {"silhouette_band_top", &p.silhouette_band_top},
           {"silhouette_alpha_min", &p.silhouette_alpha_min},
           {"silhouette_alpha_max", &p.silhouette_alpha_max},
           {"specular_term", &p.specular_term},
           {"specular_shininess", &p.specular_shininess},
           {"intersection_opacity", &p.intersection_opacity},
           {"threshold_dbm", &p.threshold_dbm},
           {"difference_range_db", &p.difference_range_db}},
          {{"silhouette", &p.silhouette_on},
           {"specular", &p.specular_on},
           {"intersection", &p.intersection_on},
           {"same_channel", &p.intersection_same_channel}},
          {{"network_a", &p.network_a}, {"network_b", &p.network_b}}};
}

}  // namespace

const char* analytic_mode_name(AnalyticMode mode) {
  switch (mode) {
    case AnalyticMode::kThreshold:
      return "threshold";
    case AnalyticMode::kStrongest:
      return "strongest";
    case AnalyticMode::kNotStrongest:
      return "not-strongest";
    case AnalyticMode::kDifference:
      return "difference";
    case AnalyticMode::kNone:
      break;
  }
  return "none";
}

std::string settings_json(const PtfParams& params) {
  PtfParams p = params;
  const SettingFields fields = setting_fields(p);
  nlohmann::ordered_json j;
  for (const auto& [key, value] : fields.floats) j[key] = shortest_decimal(*value);
  for (const auto& [key, value] : fields.flags) j[key] = *value != 0;
  for (const auto& [key, value] : fields.ints) j[key] = *value;
  j["analytic"] = analytic_mode_name(AnalyticMode(p.analytic_mode));
  return j.dump();
}

Status apply_settings_json(PtfParams& out, const std::string& text, const std::string& where) {
  PtfParams p = out;  // all or nothing: a refused setting leaves `out` untouched
  WIFIXR_TRY(json_nesting_ok(where, text));
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return fail(where, "not valid JSON");
  if (!j.is_object()) return fail(where, "expected an object of PTF settings");
  const auto [floats, flags, ints] = setting_fields(p);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = it.key();
    const std::string at = where + "." + key;
    if (auto f = floats.find(key); f != floats.end()) {
      if (!it->is_number()) return fail(at, "expected a number, got " + std::string(it->type_name()));
      *f->second = it->get<float>();
    } else if (auto b = flags.find(key); b != flags.end()) {
      if (!it->is_boolean()) return fail(at, "expected true or false, got " + std::string(it->type_name()));
      *b->second = it->get<bool>() ? 1 : 0;
    } else if (auto n = ints.find(key); n != ints.end()) {
      if (!it->is_number_integer())
        return fail(at, "expected an integer, got " + std::string(it->type_name()));
      *n->second = it->get<std::int32_t>();
    } else if (key == "analytic") {
      if (!it->is_string()) return fail(at, "expected a string, got " + std::string(it->type_name()));
      auto mode = parse_analytic_mode(it->get<std::string>());
      if (!mode.ok()) return fail(at, mode.error().reason);
      p.analytic_mode = std::int32_t(*mode);
    } else {
      return fail(at, "unknown PTF setting");
    }
  }
  out = p;
  return Ok{};
}

Status apply_ptf_list(PtfParams& p, const std::string& list) {
  p.silhouette_on = p.specular_on = p.intersection_on = 0;
  std::stringstream in(list);
  std::string name;
  bool any = false;
  while (std::getline(in, name, ',')) {
    any = true;
    if (name == "base") continue;
    if (name == "specular")
      p.specular_on = 1;
    else if (name == "silhouette")
      p.silhouette_on = 1;
    else if (name == "intersection")
      p.intersection_on = 1;
    else if (name == "all")
      p.specular_on = p.silhouette_on = p.intersection_on = 1;
    else
      return fail("--ptf",
                  "unknown PTF '" + name + "' (expected base, specular, silhouette, intersection or all)");
  }
  if (!any) return fail("--ptf", "empty list (expected base, specular, silhouette, intersection or all)");
  return Ok{};
}

}  // namespace wifixr::ptf
