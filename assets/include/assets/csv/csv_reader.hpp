/// @brief Streaming RFC 4180 CSV reader with 1-based line numbers, for every CSV wifixr reads.
///
/// Handles quoted fields with commas, doubled quotes and embedded newlines, CRLF or LF endings,
/// a UTF-8 BOM, and blank lines (skipped). It does not interpret values.
///
/// Two sources, one parser: a file read in 1 MiB blocks (never a whole line at once), or bytes
/// in memory (a copy, or a caller-owned view such as a memory-mapped file). A record longer
/// than `max_record_bytes` is an Error naming the line where it starts, found after looking at
/// no more than that many bytes, so a file with no line end costs neither memory nor time.
///
/// Records come either as owned strings (`CsvRecord`) or zero-copy (`CsvRowView`: fields point
/// into the input, or into the view's own storage for quoted fields). Not thread-safe; one
/// reader per thread (several readers may share one caller-owned view).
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

/// One parsed record without copies. `fields` point into the reader's input or into
/// `unquoted` (quoted fields, with their quotes and doubled quotes resolved); they stay valid
/// until the next call on the same reader with the same view.
struct CsvRowView {
  std::size_t line = 0;
  std::vector<std::string_view> fields;
  std::string unquoted;
};

struct CsvOptions {
  /// Longest record accepted, in bytes (quotes and separators included, line end excluded).
  std::size_t max_record_bytes = std::size_t{1} << 20;
  /// Longest quoted field, in bytes after unquoting, that may span a line break; 0 = no limit.
  /// An unclosed quote otherwise swallows the following rows into one field (and the record may
  /// even have the right field count). A quoted field that crosses a line end and grows past
  /// this is an Error for that record only: skipped_open_quote() is then true and reading goes
  /// on at the line after the one where the field opened.
  std::size_t max_multiline_field_bytes = 0;
};

class CsvReader {
 public:
  /// Opens `path`; fails with "cannot open" when it does not exist or is unreadable.
  static Result<CsvReader> open(const std::filesystem::path& path, CsvOptions options = {});
  /// Reads from a copy of `bytes`; `name` stands in for the path in error messages.
  static CsvReader from_memory(std::string name, std::string_view bytes, CsvOptions options = {});
  /// Reads `bytes` in place; they must outlive the reader. `at_file_start` = false for a slice
  /// that starts at a line start inside a file: no BOM check, lines count from that slice.
  static CsvReader over(std::filesystem::path name, std::string_view bytes, CsvOptions options = {},
                        bool at_file_start = true);

  CsvReader(CsvReader&&) noexcept = default;
  CsvReader& operator=(CsvReader&&) noexcept = default;
  ~CsvReader() = default;

  /// The next non-blank record, std::nullopt at end of input. A quote left open at end of
  /// input, a read error or an over-long record yields an Error naming the record's first line;
  /// the reader then stays at the start of that record (see line(), bytes_read()).
  Result<std::optional<CsvRecord>> next();

  /// Same as next() but fills `record` in place, reusing its strings' storage. Returns false at
  /// end of input; `record` is then unspecified.
  Result<bool> next(CsvRecord& record);

  /// Same, zero-copy (the fast path for large files).
  Result<bool> next(CsvRowView& row);

  /// Lines fully read so far: after a record, its last line; after an Error, the line before
  /// the failing record.
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Bytes consumed from the input so far (after an Error: up to the failing record's start).
  [[nodiscard]] std::uint64_t bytes_read() const { return consumed_ + pos_; }
  /// True when the last Error was a quoted field still open at the end of the input (for a
  /// slice of a file: the slice may have been cut inside that field).
  [[nodiscard]] bool stopped_in_quotes() const { return stopped_in_quotes_; }
  /// True when the last Error was a record rejected by max_multiline_field_bytes; unlike other
  /// Errors the reader has moved past it (line() is the line where the open quote was).
  [[nodiscard]] bool skipped_open_quote() const { return skipped_open_quote_; }

 private:
  CsvReader() = default;
  enum class Scan { kRecord, kEnd, kNeedMore, kError };
  Scan scan(CsvRowView& row, Error& error);
  // The rest of a record that has a quote in it, from `pos` after `blank` blank lines.
  Scan scan_quoted(CsvRowView& row, Error& error, std::size_t pos, std::size_t blank);
  Scan too_long(Error& error, std::size_t line) const;
  Scan reject_open_quote(Error& error, std::size_t open_at, std::size_t line_at_open,
                         std::size_t lines_to_skip);
  void views_at_cuts(CsvRowView& row) const;            // row.fields: row.unquoted cut at cuts_
  void commit(std::size_t new_pos, std::size_t lines);  // the scan consumed up to new_pos, `lines` lines
  bool refill();  // block mode: keep [pos_, end_), append the next block; false at end of file

  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::vector<char> buffer_;    // block-mode data, or the copied in-memory input
  const char* data_ = nullptr;  // current bytes: buffer_ or the caller's view
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t consumed_ = 0;  // bytes before data_[0]
  bool eof_ = false;            // no bytes beyond end_
  bool read_error_ = false;
  bool started_ = false;  // BOM check done
  bool stopped_in_quotes_ = false;
  bool skipped_open_quote_ = false;
  std::size_t line_ = 0;
  CsvOptions options_;
  CsvRowView scratch_;             // for next(CsvRecord&)
  std::vector<std::size_t> cuts_;  // field ends while unquoting a record
};

/// Index of each wanted column name in a header record (exact match after trimming spaces);
/// -1 where absent.
std::vector<int> find_columns(const CsvRecord& header, const std::vector<std::string_view>& names);

/// A CSV file held in memory and its first record, the header; `reader` stands at the first
/// data record.
struct CsvWithHeader {
  CsvReader reader;
  CsvRecord header;
};

/// Reads the small CSV file `path` whole through read_file() (regular files only, at most
/// `max_bytes`; `what` names the file in its errors), then its header record. An empty file is
/// the Error "<path>: file is empty (expected a header line)"; a header the reader refuses
/// (an unclosed quote, too long) is the reader's Error.
Result<CsvWithHeader> read_csv_with_header(const std::filesystem::path& path, const std::string& what,
                                           std::size_t max_bytes);

}  // namespace wifixr::assets
