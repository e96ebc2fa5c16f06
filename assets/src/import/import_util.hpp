// @brief Private helpers of the importers: whole-file reads and JSON parsing with line numbers.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "common/json_guard.hpp"
#include "common/result.hpp"
#include "common/text_file.hpp"

namespace wifixr::assets::import_detail {

/// Import inputs (a city's OSM extract, a map image) may be large: capped at 1 GiB, not 16 MiB.
inline Result<std::string> read_text_file(const std::filesystem::path& path) {
  return wifixr::read_text_file(path, "file", std::size_t{1} << 30);
}

/// Parses JSON; a syntax error names the line and column (nlohmann's own wording).
inline Result<nlohmann::json> parse_json(const std::string& name, const std::string& text) {
  if (auto deep = json_nesting_ok(name, text); !deep.ok()) return deep.error();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return fail(name, "not valid JSON: " + what);
  }
}

/// A JSON value's type in words, for messages.
inline std::string json_type(const nlohmann::json& j) { return j.type_name(); }

}  // namespace wifixr::assets::import_detail

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

namespace wifixr::assets::import_detail {

/// The whole field (spaces trimmed, a leading '+' allowed) as a finite number; `why` says why not.
inline std::optional<double> parse_number(std::string_view s, std::string& why) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.empty()) {
    why = "empty";
    return std::nullopt;
  }
  const char* first = s.data();
  if (*first == '+') ++first;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
    why = "not a number: '" + std::string(s.substr(0, 40)) + "'";
    return std::nullopt;
  }
  return v;
}

}  // namespace wifixr::assets::import_detail
