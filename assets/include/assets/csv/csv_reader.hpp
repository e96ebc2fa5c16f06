/// @brief Streaming RFC 4180 CSV reader with 1-based line numbers, for every CSV wifixr reads.
///
/// Handles quoted fields with commas, doubled quotes and embedded newlines, CRLF or LF endings,
/// a UTF-8 BOM, and blank lines (skipped). It does not interpret values.
///
/// Input is read in 1 MiB blocks (never a whole line at once), so a file with no line end does
/// not make the reader allocate without bound: a record longer than `max_record_bytes` is an
/// Error naming the line where it starts. Not thread-safe; one reader per thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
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

struct CsvOptions {
  /// Longest record accepted, in bytes (quotes and separators included).
  std::size_t max_record_bytes = std::size_t{1} << 20;
};

class CsvReader {
 public:
  /// Opens `path`; fails with "cannot open" when it does not exist or is unreadable.
  static Result<CsvReader> open(const std::filesystem::path& path, CsvOptions options = {});
  /// Opens `path` and starts reading at byte `offset`, which must be the start of a line
  /// (line numbers then count from that line as 1; no BOM check).
  static Result<CsvReader> open_at(const std::filesystem::path& path, std::uint64_t offset,
                                   CsvOptions options = {});
  /// Reads from a copy of `bytes`; `name` stands in for the path in error messages.
  static CsvReader from_memory(std::string name, std::string_view bytes, CsvOptions options = {});

  CsvReader(CsvReader&&) noexcept = default;
  CsvReader& operator=(CsvReader&&) noexcept = default;
  ~CsvReader() = default;

  /// The next non-blank record, std::nullopt at end of file. A quote left open at end of
  /// file, a read error or an over-long record yields an Error naming the record's first line.
  Result<std::optional<CsvRecord>> next();

  /// Same as next() but fills `record` in place, reusing its strings' storage (the fast path
  /// for large files). Returns false at end of file; `record` is then unspecified.
  Result<bool> next(CsvRecord& record);

  /// Treat byte `end_offset` of the input as its end (for splitting a file between threads).
  /// Must not be before bytes_read().
  void limit_to(std::uint64_t end_offset);

  /// Line number of the last physical line read (1-based).
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Bytes consumed from the input so far (for progress and throughput figures).
  [[nodiscard]] std::uint64_t bytes_read() const { return consumed_ + pos_; }

 private:
  CsvReader() = default;
  bool refill();  // false at end of input or on read error (sets read_error_)

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::vector<char> buffer_;  // file data block, or the whole in-memory input
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t consumed_ = 0;  // bytes before buffer_[0]
  std::uint64_t limit_ = 0;     // 0: read to the end of the input
  bool memory_ = false;
  bool read_error_ = false;
  bool started_ = false;  // BOM check done
  std::size_t line_ = 0;
  CsvOptions options_;
};

/// Index of each wanted column name in a header record (exact match after trimming spaces);
/// -1 where absent.
std::vector<int> find_columns(const CsvRecord& header, const std::vector<std::string_view>& names);

}  // namespace wifixr::assets
