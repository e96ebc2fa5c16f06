// @brief Private helpers of the importers: whole-file reads and JSON parsing with line numbers.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "common/result.hpp"

namespace wifixr::assets::import_detail {

inline Result<std::string> read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return fail(path.string(), "file does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path.string(), "cannot open for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return fail(path.string(), "read error");
  return text;
}

/// Parses JSON; a syntax error names the line and column (nlohmann's own wording).
inline Result<nlohmann::json> parse_json(const std::string& name, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return fail(name, "not valid JSON: " + what);
  }
}

/// A JSON value's type in words, for messages.
inline std::string json_type(const nlohmann::json& j) { return j.type_name(); }

}  // namespace wifixr::assets::import_detail
