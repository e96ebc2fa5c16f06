// @brief Private to assets: JSON text parsed with the nesting guard and a message that names the
// file, line and column (the manifest, the importers and every other JSON input of assets).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "common/json_guard.hpp"
#include "common/result.hpp"

namespace wifixr::assets::json_detail {

/// Parses JSON; a syntax error names the line and column (nlohmann's own wording) after `name`.
inline Result<nlohmann::json> parse_json(const std::string& name, const std::string& text) {
  WIFIXR_TRY(json_nesting_ok(name, text));
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return fail(name, "not valid JSON: " + what);
  }
}

/// A JSON value's type in words, for messages.
inline std::string json_type(const nlohmann::json& j) {
  return j.type_name();
}

}  // namespace wifixr::assets::json_detail
