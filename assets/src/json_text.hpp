// @brief Private to assets: the JSON parse (common/json_parse.hpp) and type names for messages,
// in the namespace the manifest and the importers use.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "common/json_parse.hpp"

namespace wifixr::assets::json_detail {

using ::wifixr::parse_json;  // common/json_parse.hpp

/// A JSON value's type in words, for messages.
inline std::string json_type(const nlohmann::json& j) {
  return j.type_name();
}

}  // namespace wifixr::assets::json_detail
