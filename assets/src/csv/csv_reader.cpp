// @brief CsvReader: one RFC 4180 record scanner over a contiguous byte range (a file block kept
// whole across refills, or memory). Unquoted lines take a 16-bytes-at-a-time path.
#include "assets/csv/csv_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/read_file.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wifixr::assets {

namespace {
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
}  // namespace

Result<CsvReader> CsvReader::open(const std::filesystem::path& path, CsvOptions options) {
  CsvReader reader;
  reader.path_ = path;
  reader.options_ = options;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return fail(path.string(), "cannot open file: it is a directory");
  reader.file_.reset(std::fopen(path.c_str(), "rb"));
  if (!reader.file_) return fail(path.string(), std::string("cannot open file: ") + std::strerror(errno));
  reader.buffer_.resize(kBlockBytes);
  reader.data_ = reader.buffer_.data();
  return reader;
}

CsvReader CsvReader::from_memory(std::string name, std::string_view bytes, CsvOptions options) {
  CsvReader reader;
  reader.path_ = std::move(name);
  reader.options_ = options;
  reader.buffer_.assign(bytes.begin(), bytes.end());
  reader.data_ = reader.buffer_.data();
  reader.end_ = reader.buffer_.size();
  reader.eof_ = true;
  return reader;
}

CsvReader CsvReader::over(std::filesystem::path name, std::string_view bytes, CsvOptions options,
                          bool at_file_start) {
  CsvReader reader;
  reader.path_ = std::move(name);
  reader.options_ = options;
  reader.data_ = bytes.data();
  reader.end_ = bytes.size();
  reader.eof_ = true;
  reader.started_ = !at_file_start;
  return reader;
}

bool CsvReader::refill() {
  if (!file_ || eof_) return false;
  if (pos_ > 0) {  // keep the unfinished record at the front
    std::memmove(buffer_.data(), buffer_.data() + pos_, end_ - pos_);
    consumed_ += pos_;
    end_ -= pos_;
    pos_ = 0;
  }
  if (buffer_.size() - end_ < kBlockBytes) buffer_.resize(end_ + kBlockBytes);
  data_ = buffer_.data();
  const std::size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_.get());
  if (n == 0) {
    eof_ = true;
    if (std::ferror(file_.get())) read_error_ = true;
    return false;
  }
  end_ += n;
  return true;
}

void CsvReader::commit(std::size_t new_pos, std::size_t lines) {
  pos_ = new_pos;
  line_ += lines;
}

CsvReader::Scan CsvReader::too_long(Error& error, std::size_t line) const {
  error = fail(path_.string() + ":" + std::to_string(line),
               "record longer than " + std::to_string(options_.max_record_bytes) +
                   " bytes (binary data, a missing line end or an unclosed quote?)");
  return Scan::kError;
}

namespace {

// Cuts d[pos, limit) at commas into `fields` up to the first line end or quote, and returns
// where that stop is (`limit` when there is none). `start` becomes the start of the field the
// stop is in.
[[gnu::always_inline]] inline std::size_t split_at_commas(const char* d, std::size_t pos, std::size_t limit,
                                                          std::vector<std::string_view>& fields,
                                                          std::size_t& start) {
  start = pos;
  std::size_t i = pos;
  auto emit = [&](std::size_t comma) __attribute__((always_inline)) {
    fields.emplace_back(d + start, comma - start);
    start = comma + 1;
  };
#if defined(__SSE2__)
  const __m128i comma = _mm_set1_epi8(','), newline = _mm_set1_epi8('\n'), quote = _mm_set1_epi8('"');
  for (; i + 16 <= limit; i += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(d + i));
    auto stops = static_cast<unsigned>(
        _mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(v, newline), _mm_cmpeq_epi8(v, quote))));
    auto commas = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(v, comma)));
    if (stops) {
      const auto b = static_cast<unsigned>(__builtin_ctz(stops));
      commas &= (1u << b) - 1u;
      for (; commas; commas &= commas - 1) emit(i + static_cast<std::size_t>(__builtin_ctz(commas)));
      return i + b;
    }
    for (; commas; commas &= commas - 1) emit(i + static_cast<std::size_t>(__builtin_ctz(commas)));
  }
#endif
  for (; i < limit; ++i) {
    const char c = d[i];
    if (c == ',') {
      emit(i);
    } else if (c == '\n' || c == '"') {
      return i;
    }
  }
  return limit;
}

}  // namespace

// One record starting at pos_ (blank lines before it are skipped). The record must end within
// max_record_bytes of its start; kNeedMore means more input is needed to tell (block mode).
CsvReader::Scan CsvReader::scan(CsvRowView& row, Error& error) {
  const char* d = data_;
  const std::size_t max = options_.max_record_bytes;
  std::size_t pos = pos_;
  std::size_t blank = 0;  // blank lines skipped
  for (;;) {
    if (pos == end_) {
      commit(pos, blank);
      return eof_ ? Scan::kEnd : Scan::kNeedMore;
    }
    const std::size_t limit = pos + std::min(end_ - pos, max + 1);  // never look further
    row.fields.clear();
    std::size_t start = pos;
    const std::size_t i = split_at_commas(d, pos, limit, row.fields, start);
    const bool stopped = i < limit;
    if (stopped && d[i] == '"') return scan_quoted(row, error, pos, blank);
    if (!stopped && (limit - pos > max || !eof_)) {  // else: the last line, without a line end
      commit(pos, blank);
      return limit - pos > max ? too_long(error, line_ + 1) : Scan::kNeedMore;
    }
    std::size_t last_end = i;
    if (last_end > start && d[last_end - 1] == '\r') --last_end;
    const std::size_t next = i < end_ ? i + 1 : i;
    if (row.fields.empty() && last_end == start) {  // blank line
      pos = next;
      ++blank;
      continue;
    }
    row.fields.emplace_back(d + start, last_end - start);
    row.line = line_ + blank + 1;
    commit(next, blank + 1);
    return Scan::kRecord;
  }
}

void CsvReader::views_at_cuts(CsvRowView& row) const {
  row.fields.clear();
  std::size_t from = 0;
  for (std::size_t cut : cuts_) {
    row.fields.emplace_back(row.unquoted.data() + from, cut - from);
    from = cut;
  }
}

// An unclosed quote, not a field: reject this record, go on after the line the quote opened on.
CsvReader::Scan CsvReader::reject_open_quote(Error& error, std::size_t open_at, std::size_t line_at_open,
                                             std::size_t lines_to_skip) {
  const void* nl = std::memchr(data_ + open_at, '\n', end_ - open_at);
  const std::size_t after = nl ? std::size_t(static_cast<const char*>(nl) - data_) + 1 : end_;
  commit(after, lines_to_skip);
  skipped_open_quote_ = true;
  error = fail(path_.string() + ":" + std::to_string(line_at_open),
               "unclosed quote? a quoted field runs over a line end for more than " +
                   std::to_string(options_.max_multiline_field_bytes) + " bytes; the row is rejected");
  return Scan::kError;
}

// A record with a quote from `pos` (after `blank` blank lines): the RFC 4180 state machine,
// fields unquoted into row.unquoted.
CsvReader::Scan CsvReader::scan_quoted(CsvRowView& row, Error& error, std::size_t pos, std::size_t blank) {
  const char* d = data_;
  const std::size_t max = options_.max_record_bytes;
  enum class State { kFieldStart, kUnquoted, kQuoted, kQuoteInQuoted };
  const std::size_t first_line = line_ + blank + 1;
  const std::size_t limit = pos + std::min(end_ - pos, max + 1);
  std::string& out = row.unquoted;
  out.clear();
  std::vector<std::size_t>& cuts = cuts_;  // end of each field in `out`
  cuts.clear();
  State state = State::kFieldStart;
  std::size_t lines = 0;
  std::size_t i = pos;
  bool ended = false;
  bool quoted_newline = false;                   // the current quoted field has crossed a line end
  std::size_t open_at = pos, lines_at_open = 0;  // where the current quoted field opened
  const std::size_t multiline_max = options_.max_multiline_field_bytes;
  auto field_begin = [&] { return cuts.empty() ? std::size_t{0} : cuts.back(); };
  auto over_multiline = [&] {
    return multiline_max > 0 && state == State::kQuoted && quoted_newline &&
           out.size() - field_begin() > multiline_max;
  };
  auto reject = [&] {
    return reject_open_quote(error, open_at, first_line + lines_at_open, blank + lines_at_open + 1);
  };
  auto run_until = [&](char x, char y) {  // append input up to the next x or y (or the limit)
    std::size_t j = i;
    while (j < limit && d[j] != x && d[j] != y) ++j;
    out.append(d + i, j - i);
    i = j;
    return i < limit;
  };
  while (i < limit && !ended) {
    switch (state) {
      case State::kFieldStart:
        if (d[i] == '"') {
          state = State::kQuoted;
          quoted_newline = false;
          open_at = i;
          lines_at_open = lines;
          ++i;
          break;
        }
        state = State::kUnquoted;
        [[fallthrough]];
      case State::kUnquoted:
        if (!run_until(',', '\n')) break;
        if (d[i] == ',') {
          cuts.push_back(out.size());
          state = State::kFieldStart;
        } else {
          ended = true;
        }
        ++i;
        break;
      case State::kQuoted: {
        const bool found = run_until('"', '\n');
        if (over_multiline()) return reject();
        if (!found) break;
        if (d[i] == '"') {
          state = State::kQuoteInQuoted;
        } else {  // the field continues on the next physical line
          if (out.size() > field_begin() && out.back() == '\r') out.pop_back();
          out += '\n';
          ++lines;
          quoted_newline = true;
        }
        ++i;
        break;
      }
      case State::kQuoteInQuoted:
        if (d[i] == '"') {
          out += '"';
          state = State::kQuoted;
          ++i;
        } else {
          state = State::kUnquoted;  // text after a closing quote is kept literally
        }
        break;
    }
  }
  if (!ended && over_multiline()) return reject();
  if (!ended && (limit - pos > max || !eof_ || state == State::kQuoted)) {
    commit(pos, blank);
    if (limit - pos > max) return too_long(error, first_line);
    if (!eof_) return Scan::kNeedMore;
    stopped_in_quotes_ = true;
    error = fail(path_.string() + ":" + std::to_string(first_line), "quoted field is never closed");
    return Scan::kError;
  }
  ++lines;  // the record's last physical line
  if (out.size() > field_begin() && out.back() == '\r') out.pop_back();
  cuts.push_back(out.size());
  views_at_cuts(row);
  row.line = first_line;
  commit(i, blank + lines);
  return Scan::kRecord;
}

Result<bool> CsvReader::next(CsvRowView& row) {
  if (!started_) {
    started_ = true;
    while (end_ - pos_ < 3 && refill()) {
    }
    if (end_ - pos_ >= 3 && std::memcmp(data_ + pos_, "\xEF\xBB\xBF", 3) == 0) pos_ += 3;
  }
  stopped_in_quotes_ = false;
  skipped_open_quote_ = false;
  for (;;) {
    Error error;
    switch (scan(row, error)) {
      case Scan::kRecord:
        return true;
      case Scan::kEnd:
        if (read_error_) return fail(path_.string() + ":" + std::to_string(line_ + 1), "read error");
        return false;
      case Scan::kNeedMore:
        refill();  // at end of file sets eof_, and the next scan finishes the record
        continue;
      case Scan::kError:
        return error;
    }
  }
}

Result<bool> CsvReader::next(CsvRecord& record) {
  auto got = next(scratch_);
  if (!got.ok() || !got.value()) return got;
  record.line = scratch_.line;
  record.fields.resize(scratch_.fields.size());
  for (std::size_t k = 0; k < scratch_.fields.size(); ++k) record.fields[k].assign(scratch_.fields[k]);
  return true;
}

Result<std::optional<CsvRecord>> CsvReader::next() {
  CsvRecord record;
  WIFIXR_TRY_ASSIGN(const bool got, next(record));
  if (!got) return std::optional<CsvRecord>();
  return std::optional<CsvRecord>(std::move(record));
}

std::vector<int> find_columns(const CsvRecord& header, const std::vector<std::string_view>& names) {
  auto trim = [](std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  };
  std::vector<int> out(names.size(), -1);
  for (std::size_t n = 0; n < names.size(); ++n) {
    for (std::size_t i = 0; i < header.fields.size(); ++i) {
      if (trim(header.fields[i]) == names[n]) {
        out[n] = static_cast<int>(i);
        break;
      }
    }
  }
  return out;
}

Result<CsvWithHeader> read_csv_with_header(const std::filesystem::path& path, const std::string& what,
                                           std::size_t max_bytes) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, what, max_bytes));
  CsvReader reader = CsvReader::from_memory(path.string(), text);
  WIFIXR_TRY_ASSIGN(auto header, reader.next());
  if (!header) return fail(path.string(), "file is empty (expected a header line)");
  return CsvWithHeader{std::move(reader), std::move(*header)};
}

}  // namespace wifixr::assets
