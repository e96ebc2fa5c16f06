// @brief Viewpoints: save, restore, describe.
#include "review/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/float_text.hpp"
#include "common/json_parse.hpp"
#include "common/read_file.hpp"
#include "ptf/ptf_settings.hpp"

namespace wifixr::app {

Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers) {
  Viewpoint vp{stage,
               walking,
               ptf::settings_json(params),
               {},
               params.channel_enable_mask,
               params.color_by_channel != 0,
               params.clip_plane_enu};
  for (std::size_t i = 0; i < layers.networks.size() && int(i) < params.network_count; ++i)
    vp.networks.push_back(
        {layers.networks[i].name, params.networks[i].enabled != 0, glm::vec3(params.networks[i].color)});
  return vp;
}

Result<ptf::PtfParams> restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                                       const ptf::WifiLayers& layers) {
  ptf::PtfParams out = current;
  WIFIXR_TRY(ptf::apply_settings_json(out, vp.ptf_settings, "viewpoint: ptf"));
  out.channel_enable_mask = vp.channels_shown;
  out.color_by_channel = vp.colour_by_channel ? 1 : 0;
  out.clip_plane_enu = vp.clip_plane_enu;
  for (std::size_t i = 0; i < layers.networks.size() && int(i) < out.network_count; ++i) {
    const auto saved = std::find_if(vp.networks.begin(), vp.networks.end(), [&](const ViewpointNetwork& n) {
      return n.name == layers.networks[i].name;
    });
    if (saved == vp.networks.end()) continue;
    out.networks[i].enabled = saved->shown ? 1 : 0;
    out.networks[i].color = glm::vec4(saved->colour, out.networks[i].color.a);
  }
  return out;
}

std::string viewpoint_summary(const Viewpoint& vp) {
  const auto shown =
      std::count_if(vp.networks.begin(), vp.networks.end(), [](const auto& n) { return n.shown; });
  // Yaw turns the stage counter-clockwise about +z; its forward (north at 0) gives the heading.
  const double heading = std::fmod(360.0 - glm::degrees(double(vp.stage.yaw_rad)) + 720.0, 360.0);
  char text[160];
  std::snprintf(text, sizeof text, "E %.1f N %.1f, heading %.0f deg, %s1:%.0f, %d of %d networks",
                vp.stage.origin_enu_m.x, vp.stage.origin_enu_m.y, heading, vp.walking ? "tabletop " : "",
                double(vp.stage.scale), int(shown), int(vp.networks.size()));
  return text;
}

namespace {
using nlohmann::json;
using ojson = nlohmann::ordered_json;

ojson stage_json(const StageFrame& s) {
  return ojson{{"origin_enu_m", {s.origin_enu_m.x, s.origin_enu_m.y, s.origin_enu_m.z}},
               {"yaw_rad", s.yaw_rad},
               {"scale", s.scale}};
}

Result<StageFrame> parse_stage(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("origin_enu_m") || !j.contains("yaw_rad") || !j.contains("scale"))
    return fail(where, "expected an object with origin_enu_m, yaw_rad and scale");
  const json& o = j["origin_enu_m"];
  if (!o.is_array() || o.size() != 3 || !o[0].is_number() || !o[1].is_number() || !o[2].is_number() ||
      !j["yaw_rad"].is_number() || !j["scale"].is_number())
    return fail(where, "origin_enu_m must be 3 numbers, yaw_rad and scale numbers");
  StageFrame s;
  s.origin_enu_m = {o[0].get<float>(), o[1].get<float>(), o[2].get<float>()};
  s.yaw_rad = j["yaw_rad"].get<float>();
  s.scale = j["scale"].get<float>();
  if (!std::isfinite(s.origin_enu_m.x + s.origin_enu_m.y + s.origin_enu_m.z + s.yaw_rad) ||
      !(s.scale > 0.0f && s.scale < 1e6f))
    return fail(where, "not finite, or scale not in (0, 1e6)");
  return s;
}

// Numbers from JSON into `out`, all finite; false when `j` is not an array of exactly that many.
template <std::size_t N>
bool finite_numbers(const json& j, float (&out)[N]) {
  if (!j.is_array() || j.size() != N) return false;
  for (std::size_t i = 0; i < N; ++i) {
    if (!j[i].is_number()) return false;
    out[i] = j[i].get<float>();
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

Result<ViewpointNetwork> parse_network(const json& j, const std::string& where) {
  float rgb[3];
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || !j.contains("shown") ||
      !j["shown"].is_boolean() || !j.contains("colour") || !finite_numbers(j["colour"], rgb))
    return fail(where, "expected {\"name\": text, \"shown\": true|false, \"colour\": [r, g, b]}");
  return ViewpointNetwork{j["name"].get<std::string>(), j["shown"].get<bool>(), {rgb[0], rgb[1], rgb[2]}};
}

// The PTF part of a viewpoint: its settings must apply (apply_settings_json's own checks).
Status parse_ptf_part(const json& j, const std::string& where, Viewpoint& vp) {
  if (!j.contains("ptf") || !j["ptf"].is_object())
    return fail(where, "ptf: expected an object of PTF settings");
  vp.ptf_settings = j["ptf"].dump();
  ptf::PtfParams probe;
  WIFIXR_TRY(ptf::apply_settings_json(probe, vp.ptf_settings, where + ": ptf"));
  if (!j.contains("networks") || !j["networks"].is_array()) return fail(where, "networks: expected an array");
  for (std::size_t i = 0; i < j["networks"].size(); ++i) {
    WIFIXR_TRY_ASSIGN(ViewpointNetwork n,
                      parse_network(j["networks"][i], where + ": networks: " + std::to_string(i + 1)));
    vp.networks.push_back(std::move(n));
  }
  if (!j.contains("channels_shown") || !j["channels_shown"].is_number_unsigned() ||
      j["channels_shown"].get<std::uint64_t>() > 0xffffffffu)
    return fail(where, "channels_shown: expected a 32-bit channel mask");
  vp.channels_shown = j["channels_shown"].get<std::uint32_t>();
  if (!j.contains("colour_by_channel") || !j["colour_by_channel"].is_boolean())
    return fail(where, "colour_by_channel: expected true or false");
  vp.colour_by_channel = j["colour_by_channel"].get<bool>();
  float plane[4];
  if (!j.contains("clip_plane_enu") || !finite_numbers(j["clip_plane_enu"], plane))
    return fail(where, "clip_plane_enu: expected 4 finite numbers");
  vp.clip_plane_enu = {plane[0], plane[1], plane[2], plane[3]};
  return Ok{};
}

Result<Viewpoint> parse_viewpoint(const json& j, const std::string& where) {
  if (!j.is_object()) return fail(where, "expected an object");
  Viewpoint vp;
  WIFIXR_TRY_ASSIGN(vp.stage, parse_stage(j, where));
  if (j.contains("walking") && !j["walking"].is_null()) {
    WIFIXR_TRY_ASSIGN(vp.walking, parse_stage(j["walking"], where + ": walking"));
  }
  WIFIXR_TRY(parse_ptf_part(j, where, vp));
  return vp;
}
}  // namespace

std::string viewpoints_json(const std::vector<Viewpoint>& list) {
  ojson vps = ojson::array();
  for (const Viewpoint& vp : list) {
    ojson v = stage_json(vp.stage);
    v["walking"] = vp.walking ? stage_json(*vp.walking) : ojson(nullptr);
    v["ptf"] = ojson::parse(vp.ptf_settings);
    ojson networks = ojson::array();
    for (const ViewpointNetwork& n : vp.networks)
      networks.push_back(
          {{"name", n.name},
           {"shown", n.shown},
           {"colour",
            {shortest_decimal(n.colour.r), shortest_decimal(n.colour.g), shortest_decimal(n.colour.b)}}});
    v["networks"] = std::move(networks);
    v["channels_shown"] = vp.channels_shown;
    v["colour_by_channel"] = vp.colour_by_channel;
    v["clip_plane_enu"] = {shortest_decimal(vp.clip_plane_enu.x), shortest_decimal(vp.clip_plane_enu.y),
                           shortest_decimal(vp.clip_plane_enu.z), shortest_decimal(vp.clip_plane_enu.w)};
    vps.push_back(std::move(v));
  }
  const ojson doc{{"format", "wifixr-viewpoints"}, {"version", 1}, {"viewpoints", std::move(vps)}};
  return doc.dump(2) + "\n";
}

Result<std::vector<Viewpoint>> parse_viewpoints(const std::string& name, const std::string& text) {
  WIFIXR_TRY_ASSIGN(const json doc, parse_json(name, text));
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "wifixr-viewpoints" ||
      !doc.contains("version") || doc["version"] != 1)
    return fail(name, "not a wifixr-viewpoints file of version 1");
  if (!doc.contains("viewpoints") || !doc["viewpoints"].is_array())
    return fail(name, "viewpoints: expected an array");
  std::vector<Viewpoint> out;
  for (std::size_t i = 0; i < doc["viewpoints"].size(); ++i) {
    WIFIXR_TRY_ASSIGN(Viewpoint vp,
                      parse_viewpoint(doc["viewpoints"][i], name + ": viewpoint " + std::to_string(i + 1)));
    out.push_back(std::move(vp));
  }
  return out;
}

Viewpoints Viewpoints::open(std::filesystem::path file) {
  Viewpoints v;
  auto text = read_file(file, "viewpoints file");
  if (text.ok()) {
    auto list = parse_viewpoints(file.string(), *text);
    if (list.ok())
      v.list_ = std::move(list).value();
    else
      v.load_error_ = list.error();
  } else if (text.error().kind != ErrorKind::kNotFound) {
    v.load_error_ = text.error();
  }
  v.file_ = std::move(file);
  return v;
}

void Viewpoints::save() {
  if (!file_ || load_error_) return;  // a file that did not load is never overwritten
  if (auto s = write_file_atomic(*file_, viewpoints_json(list_)); !s.ok())
    save_error_ = s.error();
  else
    save_error_.reset();
}

void Viewpoints::add(Viewpoint vp) {
  list_.push_back(std::move(vp));
  save();
}

bool Viewpoints::remove(std::size_t index) {
  if (index >= list_.size()) return false;
  list_.erase(list_.begin() + std::ptrdiff_t(index));
  save();
  return true;
}

}  // namespace wifixr::app
