/// @brief JSON text parsed behind the nesting guard, with a syntax error that names the file, line
/// and column (nlohmann's own wording): every JSON input (manifest, importers, viewpoints, ...).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "common/json_guard.hpp"
#include "common/result.hpp"

namespace wifixr {

/// Parses `text`; errors: nesting deeper than the guard allows, or "NAME: not valid JSON: syntax
/// error while parsing ... at line L, column C: ...".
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

}  // namespace wifixr
