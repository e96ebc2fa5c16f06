// @brief Private helpers of the importers: the JSON parse of assets (json_text.hpp) in their namespace.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "common/json_guard.hpp"
#include "common/read_file.hpp"
#include "common/result.hpp"
#include "json_text.hpp"

namespace wifixr::assets::import_detail {

using json_detail::json_type;
using json_detail::parse_json;

}  // namespace wifixr::assets::import_detail
