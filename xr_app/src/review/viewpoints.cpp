// @brief Viewpoints: save, restore, describe.
#include "review/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/trigonometric.hpp>
#include <iterator>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::app {

Viewpoint make_viewpoint(const StageFrame& stage, const std::optional<StageFrame>& walking,
                         const ptf::PtfParams& params, const ptf::WifiLayers& layers) {
  Viewpoint vp{stage, walking, params, {}};
  for (const auto& n : layers.networks) vp.networks.push_back(n.name);
  return vp;
}

ptf::PtfParams restored_params(const Viewpoint& vp, const ptf::PtfParams& current,
                               const ptf::WifiLayers& layers) {
  bool same =
      vp.networks.size() == layers.networks.size() && vp.params.network_count == current.network_count;
  for (std::size_t i = 0; same && i < vp.networks.size(); ++i)
    same = vp.networks[i] == layers.networks[i].name;
  if (same) return vp.params;
  ptf::PtfParams out = vp.params;
  out.network_count = current.network_count;
  std::copy(std::begin(current.networks), std::end(current.networks), std::begin(out.networks));
  out.channel_enable_mask = current.channel_enable_mask;
  out.network_a = current.network_a;
  out.network_b = current.network_b;
  return out;
}

std::string viewpoint_summary(const Viewpoint& vp) {
  int shown = 0;
  for (int i = 0; i < vp.params.network_count; ++i) shown += vp.params.network_shown(i) ? 1 : 0;
  // Yaw turns the stage counter-clockwise about +z; its forward (north at 0) gives the heading.
  const double heading = std::fmod(360.0 - glm::degrees(double(vp.stage.yaw_rad)) + 720.0, 360.0);
  char text[160];
  std::snprintf(text, sizeof text, "E %.1f N %.1f, heading %.0f deg, %s1:%.0f, %d of %d networks",
                vp.stage.origin_enu_m.x, vp.stage.origin_enu_m.y, heading, vp.walking ? "tabletop " : "",
                double(vp.stage.scale), shown, vp.params.network_count);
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

std::string to_hex(const ptf::PtfParams& p) {
  unsigned char bytes[sizeof(ptf::PtfParams)];
  std::memcpy(bytes, &p, sizeof p);
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char b : bytes) out += {digits[b >> 4], digits[b & 15]};
  return out;
}

Result<ptf::PtfParams> from_hex(const std::string& hex, const std::string& where) {
  if (hex.size() != 2 * sizeof(ptf::PtfParams))
    return fail(where, "params_hex holds " + std::to_string(hex.size() / 2) +
                           " bytes, this build's PtfParams " + std::to_string(sizeof(ptf::PtfParams)));
  unsigned char bytes[sizeof(ptf::PtfParams)];
  for (std::size_t i = 0; i < sizeof bytes; ++i) {
    auto nibble = [](char c) {
      return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    };
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return fail(where, "params_hex: not lower-case hex at byte " + std::to_string(i));
    bytes[i] = static_cast<unsigned char>(hi * 16 + lo);
  }
  ptf::PtfParams p;
  std::memcpy(&p, bytes, sizeof p);
  if (p.network_count < 0 || p.network_count > ptf::kMaxNetworks)
    return fail(where, "params: bad network_count");
  return p;
}

Result<Viewpoint> parse_viewpoint(const json& j, const std::string& where) {
  if (!j.is_object()) return fail(where, "expected an object");
  Viewpoint vp;
  WIFIXR_TRY_ASSIGN(vp.stage, parse_stage(j, where));
  if (j.contains("walking") && !j["walking"].is_null()) {
    WIFIXR_TRY_ASSIGN(vp.walking, parse_stage(j["walking"], where + ": walking"));
  }
  if (!j.contains("networks") || !j["networks"].is_array()) return fail(where, "networks: expected an array");
  for (const json& n : j["networks"]) {
    if (!n.is_string()) return fail(where, "networks: expected strings");
    vp.networks.push_back(n.get<std::string>());
  }
  if (!j.contains("params_hex") || !j["params_hex"].is_string())
    return fail(where, "params_hex: expected a string");
  WIFIXR_TRY_ASSIGN(vp.params, from_hex(j["params_hex"].get<std::string>(), where));
  return vp;
}
}  // namespace

std::string viewpoints_json(const std::vector<Viewpoint>& list) {
  ojson vps = ojson::array();
  for (const Viewpoint& vp : list) {
    ojson v = stage_json(vp.stage);
    v["walking"] = vp.walking ? stage_json(*vp.walking) : ojson(nullptr);
    v["networks"] = vp.networks;
    v["params_hex"] = to_hex(vp.params);
    vps.push_back(std::move(v));
  }
  const ojson doc{{"format", "wifixr-viewpoints"},
                  {"version", 1},
                  {"params_bytes", sizeof(ptf::PtfParams)},
                  {"viewpoints", std::move(vps)}};
  return doc.dump(2) + "\n";
}

Result<std::vector<Viewpoint>> parse_viewpoints(const std::string& name, const std::string& text) {
  WIFIXR_TRY(json_nesting_ok(name, text));
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return fail(name, "not valid JSON");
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
