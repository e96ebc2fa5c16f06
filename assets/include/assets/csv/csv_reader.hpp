/// @brief Streaming RFC 4180 CSV reader with 1-based line numbers, for every CSV wifixr reads.
///
/// Handles quoted fields with commas, doubled quotes and embedded newlines, CRLF or LF endings,
/// a UTF-8 BOM, and blank lines (skipped). It does not interpret values.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace wifixr::assets {

/// One parsed record and the line on which it starts.
struct CsvRecord {
  std::size_t line = 0;
  std::vector<std::string> fields;
};

class CsvReader {
 public:
  /// Opens `path`; fails with "cannot open" when it does not exist or is unreadable.
  static Result<CsvReader> open(const std::filesystem::path& path);

  /// The next non-blank record, std::nullopt at end of file. A quote left open at end of
  /// file yields an Error naming the line where the field started.
  Result<std::optional<CsvRecord>> next();

  /// Line number of the last physical line read (1-based).
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

/// Index of each wanted column name in a header record (exact match after trimming spaces);
/// -1 where absent.
std::vector<int> find_columns(const CsvRecord& header, const std::vector<std::string_view>& names);

}  // namespace wifixr::assets
