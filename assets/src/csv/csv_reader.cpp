// @brief CsvReader: RFC 4180 state machine over fixed-size blocks.
#include "assets/csv/csv_reader.hpp"

#include <cstring>

namespace wifixr::assets {

namespace {
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
}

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
  end_ = std::fread(buffer_.data(), 1, buffer_.size(), file_.get());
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
  auto field = [&]() -> std::string& {
    if (record.fields.size() <= nfields) record.fields.emplace_back();
    return record.fields[nfields];
  };
  field().clear();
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
          while (pos_ < end_ && data[pos_] != ',' && data[pos_] != '\n') ++pos_;
          if (pos_ > start) {
            field().append(data + start, pos_ - start);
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
            field().clear();
            state = State::kFieldStart;
            continue;
          }
          // End of the physical line and of the record.
          ++pos_;
          ++line_;
          line_has_bytes = false;
          std::string& last = field();
          if (!last.empty() && last.back() == '\r') last.pop_back();
          if (nfields == 0 && last.empty() && !quoted_any) {  // blank line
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
          while (pos_ < end_ && data[pos_] != '"' && data[pos_] != '\n') ++pos_;
          if (pos_ > start) {
            field().append(data + start, pos_ - start);
            record_bytes += pos_ - start;
            line_has_bytes = true;
          }
          if (record_bytes > options_.max_record_bytes) return too_long();
          if (pos_ == end_) continue;
          if (data[pos_] == '\n') {  // a quoted field continues on the next physical line
            std::string& f = field();
            if (!f.empty() && f.back() == '\r') f.pop_back();
            f += '\n';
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
            field() += '"';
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
  std::string& last = field();
  if (!last.empty() && last.back() == '\r') last.pop_back();
  if (nfields == 0 && last.empty() && !quoted_any) return false;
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
