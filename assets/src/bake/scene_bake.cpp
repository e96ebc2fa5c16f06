// @brief Minimal, tolerant reader of the bake-related scene manifest fields.
#include "assets/bake/scene_bake.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace wifixr::assets {

Result<SceneBakeSettings> read_scene_bake_settings(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(where, "cannot open scene manifest");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail(where, "not a JSON object");
  auto number = [&](const nlohmann::json& obj, const char* field,
                    const std::string& prefix) -> Result<double> {
    if (!obj.contains(field)) return fail(where, prefix + field + ": required field missing");
    if (!obj[field].is_number()) return fail(where, prefix + field + ": expected a number");
    return obj[field].get<double>();
  };
  SceneBakeSettings s;
  if (!j.contains("origin") || !j["origin"].is_object())
    return fail(where, "origin: required object missing");
  auto lat = number(j["origin"], "lat_deg", "origin.");
  auto lon = number(j["origin"], "lon_deg", "origin.");
  if (!lat.ok()) return lat.error();
  if (!lon.ok()) return lon.error();
  s.area.origin = {lat.value(), lon.value(), j["origin"].value("height_m", 0.0)};
  if (!j.contains("map") || !j["map"].is_object() || !j["map"].contains("bounds") ||
      !j["map"]["bounds"].is_object()) {
    return fail(where, "map.bounds: required object missing");
  }
  const auto& b = j["map"]["bounds"];
  double v[4];
  const char* names[4] = {"south_deg", "west_deg", "north_deg", "east_deg"};
  for (int k = 0; k < 4; ++k) {
    auto r = number(b, names[k], "map.bounds.");
    if (!r.ok()) return r.error();
    v[k] = r.value();
  }
  if (!(v[2] > v[0]) || !(v[3] > v[1]))
    return fail(where, "map.bounds: north must exceed south and east exceed west");
  const EnuFrame frame(s.area.origin);
  const auto sw = frame.to_enu({v[0], v[1], 0.0}), ne = frame.to_enu({v[2], v[3], 0.0});
  const auto nw = frame.to_enu({v[2], v[1], 0.0}), se = frame.to_enu({v[0], v[3], 0.0});
  s.area.min_x_m = std::min(sw.x, nw.x);
  s.area.max_x_m = std::max(ne.x, se.x);
  s.area.min_y_m = std::min(sw.y, se.y);
  s.area.max_y_m = std::max(ne.y, nw.y);
  const auto dir = path.parent_path();
  if (j.contains("layers") && j["layers"].is_string()) s.layers = dir / j["layers"].get<std::string>();
  if (j.contains("survey")) {
    const auto& sv = j["survey"];
    if (!sv.is_object()) return fail(where, "survey: expected an object");
    try {
      if (sv.contains("files")) {
        for (const auto& f : sv.at("files")) s.survey_files.push_back(dir / f.get<std::string>());
      }
      if (sv.contains("key")) s.key = sv["key"].get<std::string>();
      if (sv.contains("cell_m")) s.cell_m = sv["cell_m"].get<double>();
      if (sv.contains("smoothing_m2")) s.smoothing_m2 = sv["smoothing_m2"].get<double>();
      if (sv.contains("max_accuracy_m")) s.max_accuracy_m = sv["max_accuracy_m"].get<double>();
      if (sv.contains("mask_distance_m")) s.mask_distance_m = sv["mask_distance_m"].get<double>();
      if (sv.contains("min_samples")) s.min_samples = sv["min_samples"].get<std::size_t>();
    } catch (const nlohmann::json::exception& e) {
      return fail(where, std::string("survey: ") + e.what());
    }
  }
  return s;
}

}  // namespace wifixr::assets
