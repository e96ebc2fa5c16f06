// @brief Configuration loading: one table of options read from JSON and from WIFIXR_SIM_* variables.
#include "config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/json_guard.hpp"
#include "common/parse.hpp"
#include "common/read_file.hpp"

namespace wifixr::sim {
namespace {

using Setter = std::function<bool(SimConfig&, const std::string&, std::string&)>;

struct Option {
  const char* key;
  Setter set;
};

// A finite number (blanks and '+' allowed) or a count of bare digits; false leaves `out` as it was.
template <typename T>
bool parse_into(const std::string& s, T& out, const NumberSyntax& syntax) {
  const auto v = parse_number<T>(s, {}, syntax);
  if (v) out = *v;
  return v.ok();
}
bool parse_double(const std::string& s, double& out) {
  return parse_into(s, out, {});
}
bool parse_u64(const std::string& s, uint64_t& out) {
  return parse_into(s, out, {.trim = false, .plus = false});
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

Setter u32_opt(uint32_t SimConfig::*field, uint64_t lo, uint64_t hi) {
  return [=](SimConfig& c, const std::string& v, std::string& err) {
    uint64_t x = 0;
    if (!parse_u64(v, x) || x < lo || x > hi) {
      err =
          "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + v + "'";
      return false;
    }
    c.*field = static_cast<uint32_t>(x);
    return true;
  };
}

Setter u64_opt(uint64_t SimConfig::*field) {
  return [=](SimConfig& c, const std::string& v, std::string& err) {
    uint64_t x = 0;
    if (!parse_u64(v, x)) {
      err = "expected a non-negative integer, got '" + v + "'";
      return false;
    }
    c.*field = x;
    return true;
  };
}

Setter double_opt(double SimConfig::*field, double lo, double hi) {
  return [=](SimConfig& c, const std::string& v, std::string& err) {
    double x = 0;
    if (!parse_double(v, x) || x < lo || x > hi) {
      std::ostringstream os;
      os << "expected a number in [" << lo << ", " << hi << "], got '" << v << "'";
      err = os.str();
      return false;
    }
    c.*field = x;
    return true;
  };
}

Setter fov_opt(FovDeg SimConfig::*field) {
  return [=](SimConfig& c, const std::string& v, std::string& err) {
    auto parts = split(v, ',');
    double a[4];
    bool ok = parts.size() == 4;
    for (size_t i = 0; ok && i < 4; ++i) ok = parse_double(parts[i], a[i]) && std::abs(a[i]) < 89.0;
    // left < right and down < up, or the frustum is empty.
    if (!ok || !(a[0] < a[1]) || !(a[3] < a[2])) {
      err =
          "expected 'left,right,up,down' degrees with left<right, down<up, each within +-89, got '" + v + "'";
      return false;
    }
    c.*field = FovDeg{a[0], a[1], a[2], a[3]};
    return true;
  };
}

template <class E>
Setter enum_opt(E SimConfig::*field, std::vector<std::pair<const char*, E>> names) {
  return [=](SimConfig& c, const std::string& v, std::string& err) {
    std::string all;
    for (const auto& [n, e] : names) {
      if (v == n) {
        c.*field = e;
        return true;
      }
      all += std::string(all.empty() ? "" : "|") + n;
    }
    err = "expected one of " + all + ", got '" + v + "'";
    return false;
  };
}

Setter string_opt(std::string SimConfig::*field) {
  return [=](SimConfig& c, const std::string& v, std::string&) {
    c.*field = v;
    return true;
  };
}

const std::vector<Option>& options() {
  static const std::vector<Option> table = {
      {"eye_width_px", u32_opt(&SimConfig::eye_width_px, 16, 16384)},
      {"eye_height_px", u32_opt(&SimConfig::eye_height_px, 16, 16384)},
      {"max_eye_width_px", u32_opt(&SimConfig::max_eye_width_px, 16, 16384)},
      {"max_eye_height_px", u32_opt(&SimConfig::max_eye_height_px, 16, 16384)},
      {"max_samples", u32_opt(&SimConfig::max_samples, 1, 64)},
      {"refresh_hz", double_opt(&SimConfig::refresh_hz, 1.0, 1000.0)},
      {"left_fov_deg", fov_opt(&SimConfig::left_fov_deg)},
      {"right_fov_deg", fov_opt(&SimConfig::right_fov_deg)},
      {"ipd_m", double_opt(&SimConfig::ipd_m, 0.0, 0.2)},
      {"eye_height_m", double_opt(&SimConfig::eye_height_m, 0.0, 3.0)},
      {"stage_width_m", double_opt(&SimConfig::stage_width_m, 0.1, 1000.0)},
      {"stage_depth_m", double_opt(&SimConfig::stage_depth_m, 0.1, 1000.0)},
      {"interaction_profile", string_opt(&SimConfig::interaction_profile)},
      {"mode", enum_opt<DriveMode>(&SimConfig::mode,
                                   {{"headless", DriveMode::kHeadless}, {"window", DriveMode::kWindow}})},
      {"pacing", enum_opt<Pacing>(&SimConfig::pacing, {{"clock", Pacing::kClock}, {"fast", Pacing::kFast}})},
      {"path_file", string_opt(&SimConfig::path_file)},
      {"script_timing",
       enum_opt<ScriptTiming>(&SimConfig::script_timing,
                              {{"per_frame", ScriptTiming::kPerFrame}, {"by_time", ScriptTiming::kByTime}})},
      {"window_eyes", enum_opt<WindowEyes>(&SimConfig::window_eyes, {{"both", WindowEyes::kBoth},
                                                                     {"left", WindowEyes::kLeft},
                                                                     {"right", WindowEyes::kRight}})},
      {"window_width_px", u32_opt(&SimConfig::window_width_px, 64, 8192)},
      {"window_height_px", u32_opt(&SimConfig::window_height_px, 64, 8192)},
      {"capture_dir", string_opt(&SimConfig::capture_dir)},
      {"screenshot_dir", string_opt(&SimConfig::screenshot_dir)},
      {"capture_every", u32_opt(&SimConfig::capture_every, 0, 1u << 30)},
      {"capture_frames",
       [](SimConfig& c, const std::string& v, std::string& err) {
         c.capture_frames.clear();
         if (v.empty()) return true;
         for (const auto& p : split(v, ',')) {
           uint64_t x = 0;
           if (!parse_u64(p, x)) {
             err = "expected a comma-separated list of frame indices, got '" + v + "'";
             return false;
           }
           c.capture_frames.push_back(x);
         }
         return true;
       }},
      {"png_compression",
       [](SimConfig& c, const std::string& v, std::string& err) {
         uint64_t x = 0;
         if (!parse_u64(v, x) || x > 9) {
           err = "expected an integer in [0, 9], got '" + v + "'";
           return false;
         }
         c.png_compression = static_cast<int>(x);
         return true;
       }},
      {"exit_after_frames", u64_opt(&SimConfig::exit_after_frames)},
      {"exit_after_s", double_opt(&SimConfig::exit_after_s, 0.0, 1e9)},
      {"lose_after_frames", u64_opt(&SimConfig::lose_after_frames)},
  };
  return table;
}

std::string env_name(const char* key) {
  std::string n = "WIFIXR_SIM_";
  for (const char* p = key; *p; ++p) n += static_cast<char>(std::toupper(static_cast<unsigned char>(*p)));
  return n;
}

std::string json_to_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + json_to_text(v[i]);
    return s;
  }
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) {
    std::ostringstream os;
    os.precision(17);
    os << v.get<double>();
    return os.str();
  }
  return "<" + std::string(v.type_name()) + ">";
}

bool is_eye_size_key(const std::string& key) {
  return key == "eye_width_px" || key == "eye_height_px";
}

bool load_file(SimConfig& out, const std::string& path, bool& eye_size_set, std::string& error) {
  auto text = wifixr::read_file(path, "configuration file");
  if (!text.ok()) {
    error = text.error().message();
    return false;
  }
  if (auto deep = wifixr::json_nesting_ok(path, *text); !deep.ok()) {
    error = deep.error().message();
    return false;
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    // The library's message names line and column.
    error = path + ": " + e.what();
    return false;
  }
  if (!doc.is_object()) {
    error = path + ": the top level must be a JSON object";
    return false;
  }
  for (const auto& [key, value] : doc.items()) {
    const auto& opts = options();
    const std::string& name = key;  // clang before 16 cannot capture a structured binding (fuzz build)
    auto it = std::find_if(opts.begin(), opts.end(), [&](const Option& o) { return name == o.key; });
    if (it == opts.end()) {
      error = path + ": unknown key '" + key + "'";
      return false;
    }
    std::string why;
    if (!it->set(out, json_to_text(value), why)) {
      error = path + ": key '" + key + "': " + why;
      return false;
    }
    eye_size_set |= is_eye_size_key(key);
  }
  return true;
}

}  // namespace

bool load_config(SimConfig& out, std::string& error) {
  out = SimConfig{};
  bool eye_size_set = false;
  if (const char* file = std::getenv("WIFIXR_SIM_CONFIG"); file && *file) {
    if (!load_file(out, file, eye_size_set, error)) return false;
  }
  for (const auto& o : options()) {
    std::string name = env_name(o.key);
    const char* v = std::getenv(name.c_str());
    if (!v) continue;
    std::string why;
    if (!o.set(out, v, why)) {
      error = name + ": " + why;
      return false;
    }
    eye_size_set |= is_eye_size_key(o.key);
  }
  if (out.mode == DriveMode::kWindow && !eye_size_set) {
    // The window's per-eye size, within the limits the size options have.
    const uint32_t w = out.window_eyes == WindowEyes::kBoth ? out.window_width_px / 2 : out.window_width_px;
    out.eye_width_px = std::clamp<uint32_t>(w, 16, out.max_eye_width_px);
    out.eye_height_px = std::clamp<uint32_t>(out.window_height_px, 16, out.max_eye_height_px);
  }
  if (out.eye_width_px > out.max_eye_width_px || out.eye_height_px > out.max_eye_height_px) {
    error = "eye_width_px/eye_height_px: the recommended size exceeds max_eye_width_px/max_eye_height_px";
    return false;
  }
  return true;
}

}  // namespace wifixr::sim
