// @brief User settings: the JSON file, its checks and the broken file's setting aside.
#include "user_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/float_text.hpp"
#include "common/json_guard.hpp"
#include "common/read_file.hpp"

namespace wifixr::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

int line_at(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(byte), '\n'));
}

// The line of the first `"key"` in the text (1 when it cannot be found).
int line_of_key(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\"");
  return at == std::string::npos ? 1 : line_at(text, at);
}

struct Checker {
  const std::string& name;
  const std::string& text;
  Error error(const std::string& key, const std::string& reason) const {
    return fail(name + ":" + std::to_string(line_of_key(text, key)), reason);
  }
};

Status read_comfort(const Checker& c, const json& j, ComfortSettings& out) {
  if (!j.is_object())
    return c.error("comfort", "\"comfort\" must be an object, not " + std::string(j.type_name()));
  for (const auto& [key, value] : j.items()) {
    const std::string where = "comfort." + key;
    if (key == "vignette" || key == "teleport_fade") {
      if (!value.is_boolean()) return c.error(key, where + " must be true or false");
      (key == "vignette" ? out.vignette : out.teleport_fade) = value.get<bool>();
    } else if (key == "vignette_strength") {
      if (!value.is_number() || value.get<double>() < 0.0 || value.get<double>() > 1.0)
        return c.error(key, where + " must be a number from 0 to 1");
      out.vignette_strength = value.get<float>();
    } else if (key == "snap_turn_deg") {
      if (!value.is_number() || value.get<double>() < 10.0 || value.get<double>() > 90.0)
        return c.error(key, where + " must be a number of degrees from 10 to 90");
      out.snap_turn_deg = value.get<float>();
    } else if (key == "turn") {
      if (!value.is_string() || (value != "snap" && value != "smooth"))
        return c.error(key, where + " must be \"snap\" or \"smooth\"");
      out.smooth_turn = value == "smooth";
    } else {
      return c.error(key, "unknown setting \"" + where +
                              "\" (known: vignette, vignette_strength, "
                              "teleport_fade, turn, snap_turn_deg)");
    }
  }
  return Ok{};
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char s[32];
  std::strftime(s, sizeof s, "%Y%m%d-%H%M%S", &tm);
  return s;
}

}  // namespace

fs::path user_settings_path() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return fs::path(x) / "wifixr" / "settings.json";
  if (const char* h = std::getenv("HOME"); h && *h)
    return fs::path(h) / ".config" / "wifixr" / "settings.json";
  return {};
}

Result<UserSettings> parse_user_settings(const std::string& name, const std::string& text) {
  WIFIXR_TRY(json_nesting_ok(name, text));
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return fail(name + ":" + std::to_string(line_at(text, e.byte == 0 ? 0 : e.byte - 1)),
                "not valid JSON: " + what);
  } catch (const json::exception& e) {
    return fail(name + ":1", std::string("not valid JSON: ") + e.what());
  }
  const Checker c{name, text};
  if (!j.is_object())
    return fail(name + ":1", "the settings must be a JSON object, not " + std::string(j.type_name()));
  UserSettings out;
  for (const auto& [key, value] : j.items()) {
    if (key == "version") {
      if (value != 1) return c.error(key, "unsupported settings version (this wifixr reads version 1)");
    } else if (key == "comfort") {
      WIFIXR_TRY(read_comfort(c, value, out.comfort));
    } else {
      return c.error(key, "unknown setting \"" + key + "\" (known: version, comfort)");
    }
  }
  return out;
}

std::string user_settings_json(const UserSettings& s) {
  const ComfortSettings& c = s.comfort;
  json j = {{"version", 1},
            {"comfort",
             {{"vignette", c.vignette},
              {"vignette_strength", shortest_decimal(c.vignette_strength)},
              {"teleport_fade", c.teleport_fade},
              {"turn", c.smooth_turn ? "smooth" : "snap"},
              {"snap_turn_deg", shortest_decimal(c.snap_turn_deg)}}}};
  return j.dump(2) + "\n";
}

LoadedSettings load_user_settings(const fs::path& path) {
  LoadedSettings out;
  if (path.empty()) return out;
  const auto text = read_file(path, "settings file");
  if (!text.ok() && text.error().kind == ErrorKind::kNotFound) return out;  // first start: defaults
  if (!text.ok()) {
    out.may_save = false;
    out.warning = text.error().message() + "; using default settings (not saving over it)";
    return out;
  }
  auto parsed = parse_user_settings(path.string(), *text);
  if (parsed.ok()) {
    out.settings = *parsed;
    return out;
  }
  out.warning = parsed.error().message() + "; using default settings";
  const auto aside = set_aside_broken_file(path, timestamp());
  if (!aside.ok()) {
    out.may_save = false;
    out.warning += " (" + aside.error().reason + "; settings will not be saved over it)";
  } else {
    out.set_aside = *aside;
    out.warning += "; the broken file was kept as " + aside->string();
  }
  return out;
}

Status save_user_settings(const fs::path& path, const UserSettings& settings) {
  if (path.empty()) return fail("settings", "no settings file (neither XDG_CONFIG_HOME nor HOME is set)");
  return write_file_atomic(path, user_settings_json(settings));
}

}  // namespace wifixr::app
