// @brief CsvReader: RFC 4180 state machine over fixed-size blocks.
#include "assets/csv/csv_reader.hpp"

#include <algorithm>
#include <cstring>

namespace wifixr::assets {

namespace {
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

// Index of the first `a` or `b` in p[0, n), or n. Eight bytes at a time (SWAR zero-byte test:
// the lowest flagged byte is always a true match, so ctz gives the right index).
std::size_t find_either(const char* p, std::size_t n, char a, char b) {
  constexpr std::uint64_t kOnes = 0x0101010101010101ull, kHigh = 0x8080808080808080ull;
  const std::uint64_t ma = kOnes * static_cast<std::uint8_t>(a), mb = kOnes * static_cast<std::uint8_t>(b);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    const std::uint64_t x = w ^ ma, y = w ^ mb;
    const std::uint64_t t = (((x - kOnes) & ~x) | ((y - kOnes) & ~y)) & kHigh;
    if (t) return i + static_cast<std::size_t>(__builtin_ctzll(t) >> 3);
  }
  for (; i < n; ++i) {
    if (p[i] == a || p[i] == b) return i;
  }
  return n;
}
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
  return reader;
}

Result<CsvReader> CsvReader::open_at(const std::filesystem::path& path, std::uint64_t offset,
                                     CsvOptions options) {
  auto r = open(path, options);
  if (!r.ok()) return r;
  if (std::fseek(r->file_.get(), static_cast<long>(offset), SEEK_SET) != 0)
    return fail(path.string(), "cannot seek");
  r->consumed_ = offset;
  r->started_ = true;
  return r;
}

void CsvReader::limit_to(std::uint64_t end_offset) {
  limit_ = end_offset;
  if (consumed_ + end_ > limit_) end_ = static_cast<std::size_t>(limit_ - consumed_);
}

CsvReader CsvReader::from_memory(std::string name, std::string_view bytes, CsvOptions options) {
  CsvReader reader;
  reader.path_ = std::move(name);
  reader.options_ = options;
  reader.memory_ = true;
  reader.buffer_.assign(bytes.begin(), bytes.end());
  reader.end_ = reader.buffer_.size();
  return reader;
}

bool CsvReader::refill() {
  if (memory_ || !file_) return false;
  consumed_ += end_;
  pos_ = 0;
  std::size_t want = buffer_.size();
  if (limit_ != 0)
    want = static_cast<std::size_t>(std::min<std::uint64_t>(want, limit_ - std::min(limit_, consumed_)));
  end_ = want == 0 ? 0 : std::fread(buffer_.data(), 1, want, file_.get());
  if (end_ == 0) {
    if (std::ferror(file_.get())) read_error_ = true;
    return false;
  }
  return true;
}

Result<std::optional<CsvRecord>> CsvReader::next() {
  CsvRecord record;
  auto got = next(record);
  if (!got.ok()) return got.error();
  if (!got.value()) return std::optional<CsvRecord>();
  return std::optional<CsvRecord>(std::move(record));
}

Result<bool> CsvReader::next(CsvRecord& record) {
  enum class State { kFieldStart, kUnquoted, kQuoted, kQuoteInQuoted };
  if (!started_) {
    started_ = true;
    if (pos_ == end_) refill();
    // A BOM split across blocks cannot happen: blocks are 1 MiB and the BOM is at offset 0.
    if (end_ - pos_ >= 3 && std::memcmp(buffer_.data() + pos_, "\xEF\xBB\xBF", 3) == 0) pos_ += 3;
  }

  std::size_t nfields = 0;
  // The field being filled; slots beyond the previous record's count are added on demand.
  auto slot = [&](std::size_t k) -> std::string* {
    if (record.fields.size() <= k) record.fields.emplace_back();
    return &record.fields[k];
  };
  std::string* cur = slot(0);
  cur->clear();
  State state = State::kFieldStart;
  bool quoted_any = false;      // the current record has a quoted field
  bool line_has_bytes = false;  // a partial physical line is pending
  std::size_t record_bytes = 0;
  record.line = line_ + 1;

  auto too_long = [&]() {
    return fail(path_.string() + ":" + std::to_string(record.line),
                "record longer than " + std::to_string(options_.max_record_bytes) +
                    " bytes (binary data, a missing line end or an unclosed quote?)");
  };

  for (;;) {
    if (pos_ == end_ && !refill()) break;
    const char* data = buffer_.data();
    while (pos_ < end_) {
      const char c = data[pos_];
      switch (state) {
        case State::kFieldStart:
          if (c == '"') {
            state = State::kQuoted;
            quoted_any = true;
            ++pos_;
            ++record_bytes;
            line_has_bytes = true;
            continue;
          }
          state = State::kUnquoted;
          [[fallthrough]];
        case State::kUnquoted: {
          std::size_t start = pos_;
          pos_ += find_either(data + pos_, end_ - pos_, ',', '\n');
          if (pos_ > start) {
            cur->append(data + start, pos_ - start);
            record_bytes += pos_ - start;
            line_has_bytes = true;
          }
          if (record_bytes > options_.max_record_bytes) return too_long();
          if (pos_ == end_) continue;
          if (data[pos_] == ',') {
            ++pos_;
            ++record_bytes;
            line_has_bytes = true;
            ++nfields;
            cur = slot(nfields);
            cur->clear();
            state = State::kFieldStart;
            continue;
          }
          // End of the physical line and of the record.
          ++pos_;
          ++line_;
          line_has_bytes = false;
          if (!cur->empty() && cur->back() == '\r') cur->pop_back();
          if (nfields == 0 && cur->empty() && !quoted_any) {  // blank line
            record.line = line_ + 1;
            record_bytes = 0;
            state = State::kFieldStart;
            continue;
          }
          record.fields.resize(nfields + 1);
          return true;
        }
        case State::kQuoted: {
          std::size_t start = pos_;
          pos_ += find_either(data + pos_, end_ - pos_, '"', '\n');
          if (pos_ > start) {
            cur->append(data + start, pos_ - start);
            record_bytes += pos_ - start;
            line_has_bytes = true;
          }
          if (record_bytes > options_.max_record_bytes) return too_long();
          if (pos_ == end_) continue;
          if (data[pos_] == '\n') {  // a quoted field continues on the next physical line
            if (!cur->empty() && cur->back() == '\r') cur->pop_back();
            *cur += '\n';
            ++line_;
            line_has_bytes = false;
          } else {
            state = State::kQuoteInQuoted;
            line_has_bytes = true;
          }
          ++pos_;
          ++record_bytes;
          continue;
        }
        case State::kQuoteInQuoted:
          if (c == '"') {
            *cur += '"';
            ++pos_;
            ++record_bytes;
            state = State::kQuoted;
          } else {
            state = State::kUnquoted;  // text after a closing quote is kept literally
          }
          continue;
      }
    }
  }
  if (read_error_) return fail(path_.string() + ":" + std::to_string(record.line), "read error");
  if (line_has_bytes) ++line_;
  if (state == State::kQuoted) {
    return fail(path_.string() + ":" + std::to_string(record.line), "quoted field is never closed");
  }
  if (!cur->empty() && cur->back() == '\r') cur->pop_back();
  if (nfields == 0 && cur->empty() && !quoted_any) return false;
  record.fields.resize(nfields + 1);
  return true;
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

}  // namespace wifixr::assets
