// @brief CsvReader: RFC 4180 state machine over std::getline.
#include "assets/csv/csv_reader.hpp"

namespace wifixr::assets {

Result<CsvReader> CsvReader::open(const std::filesystem::path& path) {
  CsvReader reader;
  reader.path_ = path;
  reader.in_.open(path, std::ios::binary);
  if (!reader.in_) return fail(path.string(), "cannot open file");
  return reader;
}

Result<std::optional<CsvRecord>> CsvReader::next() {
  std::string physical;
  while (std::getline(in_, physical)) {
    ++line_;
    if (line_ == 1 && physical.rfind("\xEF\xBB\xBF", 0) == 0) physical.erase(0, 3);
    if (!physical.empty() && physical.back() == '\r') physical.pop_back();
    if (physical.empty()) continue;

    CsvRecord record;
    record.line = line_;
    std::string field;
    bool in_quotes = false;
    bool field_was_quoted = false;
    for (;;) {
      for (std::size_t i = 0; i < physical.size(); ++i) {
        const char c = physical[i];
        if (in_quotes) {
          if (c == '"') {
            if (i + 1 < physical.size() && physical[i + 1] == '"') {
              field += '"';
              ++i;
            } else {
              in_quotes = false;
            }
          } else {
            field += c;
          }
        } else if (c == '"' && (field.empty() && !field_was_quoted)) {
          in_quotes = true;
          field_was_quoted = true;
        } else if (c == ',') {
          record.fields.push_back(std::move(field));
          field.clear();
          field_was_quoted = false;
        } else {
          field += c;
        }
      }
      if (!in_quotes) break;
      // A quoted field continues on the next physical line.
      if (!std::getline(in_, physical)) {
        return fail(path_.string() + ":" + std::to_string(record.line), "quoted field is never closed");
      }
      ++line_;
      if (!physical.empty() && physical.back() == '\r') physical.pop_back();
      field += '\n';
    }
    record.fields.push_back(std::move(field));
    return std::optional<CsvRecord>(std::move(record));
  }
  return std::optional<CsvRecord>();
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
