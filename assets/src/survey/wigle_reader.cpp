// @brief WiGLE 1.4/1.6 and Kismet-export CSV → samples, with per-reason rejection accounting.
#include "assets/survey/wigle_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include "assets/csv/csv_reader.hpp"
#include "common/parse.hpp"

namespace wifixr::assets {

namespace {

constexpr std::int64_t kYear2000UnixS = 946684800;
constexpr std::size_t kMaxSurveyRecordBytes = 64 * 1024;  // WiGLE rows are ~150 bytes

[[gnu::always_inline]] inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

bool icontains(std::string_view hay, std::string_view needle) {
  if (needle.size() > hay.size()) return false;
  for (std::size_t i = 0; i + needle.size() <= hay.size(); ++i) {
    if (iequals(hay.substr(i, needle.size()), needle)) return true;
  }
  return false;
}

// Whole-field number parses; "nan"/"inf" are accepted, callers check finiteness.
std::optional<double> parse_double(std::string_view s) {
  const auto v = parse_number<double>(s, {}, {.finite = false});
  if (!v) return std::nullopt;
  return *v;
}

std::optional<long long> parse_int(std::string_view s) {
  if (const auto v = parse_number<long long>(s)) return *v;
  // "6.0" style integers
  auto d = parse_double(s);
  if (d && std::isfinite(*d) && std::floor(*d) == *d && std::fabs(*d) < 1e9)
    return static_cast<long long>(*d);
  return std::nullopt;
}

// Value of each byte as a hex digit, 0xFF for a non-digit.
constexpr std::array<std::uint8_t, 256> kHexValue = [] {
  std::array<std::uint8_t, 256> t{};
  for (auto& v : t) v = 0xFF;
  for (int c = 0; c < 10; ++c) t[static_cast<std::size_t>('0' + c)] = static_cast<std::uint8_t>(c);
  for (int c = 0; c < 6; ++c) {
    t[static_cast<std::size_t>('a' + c)] = static_cast<std::uint8_t>(10 + c);
    t[static_cast<std::size_t>('A' + c)] = static_cast<std::uint8_t>(10 + c);
  }
  return t;
}();

std::string printable_excerpt(std::string_view s, std::size_t max_chars = 60) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && out.size() < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (s.size() > max_chars) out += "...";
  return out;
}

enum Col {
  kMac,
  kSsid,
  kAuth,
  kFirstSeen,
  kChannel,
  kFrequency,
  kRssi,
  kLat,
  kLon,
  kAlt,
  kAcc,
  kType,
  kColCount
};
const std::vector<std::string_view> kColumnNames = {"MAC",
                                                    "SSID",
                                                    "AuthMode",
                                                    "FirstSeen",
                                                    "Channel",
                                                    "Frequency",
                                                    "RSSI",
                                                    "CurrentLatitude",
                                                    "CurrentLongitude",
                                                    "AltitudeMeters",
                                                    "AccuracyMeters",
                                                    "Type"};

// Facts from a file's version and column lines, shared by every chunk of its rows.
struct Layout {
  SurveyFile info;
  std::string file_name;  // for "file:line" messages
  std::vector<int> col;
  std::size_t header_fields = 0;
  bool has_frequency_col = false;
  bool decode = false;
};

// Version and column lines.
Result<Layout> read_header(CsvReader& reader, const SurveyReadOptions& options) {
  Layout layout;
  SurveyFile& info = layout.info;
  info.path = reader.path();
  layout.file_name = reader.path().filename().string();
  if (layout.file_name.empty()) layout.file_name = reader.path().string();
  const std::string where = reader.path().string();

  CsvRecord record;
  auto first = reader.next(record);
  if (!first.ok()) return fail(first.error().where, "not a WiGLE survey CSV: " + first.error().reason);
  if (!first.value()) return fail(where, "empty file (not a WiGLE survey CSV)");

  const std::string_view f0 = trim(record.fields[0]);
  const bool has_version_line = f0.rfind("WigleWifi-", 0) == 0;
  if (has_version_line) {
    info.version = std::string(f0.substr(10));
    for (std::size_t i = 1; i < record.fields.size(); ++i) {
      std::string_view kv = record.fields[i];
      auto eq = kv.find('=');
      if (eq == std::string_view::npos) continue;
      auto key = kv.substr(0, eq);
      auto value = kv.substr(eq + 1);
      if (key == "appRelease") info.app_release = std::string(value);
      if (key == "model") info.model = std::string(value);
      if (icontains(value, "kismet")) info.kismet = true;
    }
    auto header = reader.next(record);
    if (!header.ok()) return fail(header.error().where, "not a WiGLE survey CSV: " + header.error().reason);
    if (!header.value()) return fail(where, "WiGLE version line but no column line (header only, no data)");
  }
  layout.col = find_columns(record, kColumnNames);
  std::string missing;
  for (int c : {kMac, kRssi, kLat, kLon}) {
    if (layout.col[static_cast<std::size_t>(c)] < 0)
      missing += (missing.empty() ? "" : ", ") + std::string(kColumnNames[static_cast<std::size_t>(c)]);
  }
  if (!missing.empty()) {
    if (!has_version_line) {
      return fail(
          where + ":" + std::to_string(record.line),
          "not a WiGLE survey CSV: expected a version line such as 'WigleWifi-1.6,appRelease=...' or a "
          "column line with MAC,RSSI,CurrentLatitude,CurrentLongitude; found '" +
              printable_excerpt(record.fields[0]) + "'");
    }
    return fail(where + ":" + std::to_string(record.line),
                "WiGLE column line lacks required column(s): " + missing);
  }
  layout.header_fields = record.fields.size();
  layout.has_frequency_col = layout.col[kFrequency] >= 0;
  layout.decode = options.octal_escapes == OctalEscapes::kAlways ||
                  (options.octal_escapes == OctalEscapes::kAuto && info.kismet);
  return layout;
}

// A byte range of one file's data rows (starting at a line start), parsed on its own. Line
// numbers inside `part` count from the range's first line.
struct Chunk {
  std::size_t begin = 0, end = 0;  // offsets in the file
  Survey part;
  std::size_t lines = 0;  // physical lines read (when stopped: before the failing record)
  std::size_t bytes = 0;  // bytes read from `begin` (when stopped: to the failing record)
  bool cut = false;       // stopped in a quoted field that may run on past `end`
  bool failed = false;    // a CSV framing error stopped it: the file's rows end there
};

// Data rows of one chunk into chunk.part.
class RowParser {
 public:
  RowParser(const Layout& layout, const SurveyReadOptions& options, std::uint32_t file_index, Chunk& chunk)
      : layout_(layout),
        options_(options),
        file_index_(file_index),
        chunk_(chunk),
        stats_(chunk.part.stats) {}

  void rows(CsvReader& reader, bool at_file_end) {
    CsvRowView record;
    std::vector<Sample>& samples = chunk_.part.samples;
    for (;;) {
      auto got = reader.next(record);
      if (!got.ok() && reader.skipped_open_quote()) {  // one row lost, not the rest of the file
        ++stats_.rows;
        reject(reader.line(), "unclosed_quote", got.error().reason);
        continue;
      }
      if (!got.ok()) {
        stop_at_csv_error(reader, at_file_end, got.error());
        return;
      }
      if (!got.value()) break;
      ++stats_.rows;
      if (!wanted(record)) continue;
      Sample s;
      if (!parse_sample(record, s)) continue;
      samples.push_back(std::move(s));
      ++stats_.kept;
    }
    chunk_.lines = reader.line();
    chunk_.bytes = reader.bytes_read();
  }

 private:
  [[gnu::always_inline]] std::string_view field(const CsvRowView& row, int c) const {
    const int i = layout_.col[static_cast<std::size_t>(c)];
    return i < 0 ? std::string_view() : row.fields[static_cast<std::size_t>(i)];
  }

  // A framing error ends the chunk: cut (the caller parses it again, longer) when it stopped in
  // a quoted field that may run on past the chunk, else the end of the file's rows.
  void stop_at_csv_error(const CsvReader& reader, bool at_file_end, const Error& error) {
    chunk_.lines = reader.line();
    chunk_.bytes = reader.bytes_read();
    if (!at_file_end && reader.stopped_in_quotes()) {
      chunk_.cut = true;
      return;
    }
    // The rest of the file cannot be framed into rows: count it and stop this file.
    chunk_.failed = true;
    ++stats_.rows;
    reject(reader.line() + 1, "csv_error", error.reason);
  }

  // False for a row with the wrong field count (rejected) or of another type than WiFi (counted).
  bool wanted(const CsvRowView& row) {
    if (row.fields.size() != layout_.header_fields) {
      return reject(row.line, "field_count",
                    std::to_string(row.fields.size()) + " fields, column line has " +
                        std::to_string(layout_.header_fields));
    }
    const std::string_view type = trim(field(row, kType));
    if (!type.empty() && type != "WIFI" && !iequals(type, "WIFI")) {
      ++stats_.skipped_non_wifi;
      std::string t(type.substr(0, 16));
      for (auto& ch : t) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      ++stats_.non_wifi_by_type[t];
      return false;
    }
    return true;
  }

  // One WiFi row into `s`; false when a cell rejects the row.
  bool parse_sample(const CsvRowView& row, Sample& s) {
    const std::size_t line = row.line;
    auto bssid = parse_bssid(trim(field(row, kMac)));
    if (!bssid) return reject(line, "bad_bssid", field(row, kMac));
    s.bssid = *bssid;
    auto rssi = parse_double(field(row, kRssi));
    if (!rssi || !std::isfinite(*rssi)) return reject(line, "bad_rssi", field(row, kRssi));
    if (*rssi < -130.0 || *rssi > 0.0) return reject(line, "rssi_out_of_range", field(row, kRssi));
    s.rssi_dbm = *rssi;
    if (!read_position(row, s) || !read_time(row, s) || !read_channel(row, s)) return false;
    const std::string_view ssid = field(row, kSsid);
    if (layout_.decode) {
      s.ssid = decode_octal_escapes(ssid);
    } else {
      s.ssid.assign(ssid);
    }
    const std::string_view auth = trim(field(row, kAuth));
    if (auth != last_auth_) {  // AuthMode repeats row after row: classify each text once
      last_auth_.assign(auth);
      last_security_ = security_from_authmode(auth);
    }
    s.security = last_security_;
    s.file_index = file_index_;
    s.line =
        static_cast<std::uint32_t>(std::min<std::size_t>(line, std::numeric_limits<std::uint32_t>::max()));
    return true;
  }

  // The cell of column `c` as a finite number, or nullopt when it is blank; false (the row
  // rejected as `bad_key`) when it is neither.
  [[gnu::always_inline]] bool optional_number(const CsvRowView& row, int c, const char* bad_key,
                                              std::optional<double>& out) {
    out.reset();
    if (trim(field(row, c)).empty()) return true;
    out = parse_double(field(row, c));
    if (!out || !std::isfinite(*out)) return reject(row.line, bad_key, field(row, c));
    return true;
  }

  // Latitude and longitude, altitude and accuracy.
  bool read_position(const CsvRowView& row, Sample& s) {
    const std::size_t line = row.line;
    auto lat = parse_double(field(row, kLat));
    auto lon = parse_double(field(row, kLon));
    if (!lat || !lon || !std::isfinite(*lat) || !std::isfinite(*lon) || std::fabs(*lat) > 90.0 ||
        std::fabs(*lon) > 180.0) {
      return reject(line, "bad_position",
                    std::string(field(row, kLat)) + "," + std::string(field(row, kLon)));
    }
    if (*lat == 0.0 && *lon == 0.0) return reject(line, "no_gps_fix", "0,0");
    s.lat_deg = *lat;
    s.lon_deg = *lon;
    std::optional<double> alt, acc;
    if (!optional_number(row, kAlt, "bad_altitude", alt)) return false;
    if (alt) s.altitude_m = *alt;
    if (!optional_number(row, kAcc, "bad_accuracy", acc)) return false;
    if (acc) {
      if (*acc > options_.max_accuracy_m) return reject(line, "poor_accuracy", field(row, kAcc));
      s.accuracy_m = *acc >= 0.0 ? *acc : -1.0;
    }
    return true;
  }

  bool read_time(const CsvRowView& row, Sample& s) {
    const std::string_view when = trim(field(row, kFirstSeen));
    if (!when.empty()) {
      auto t = parse_utc_timestamp(when);
      if (!t) return reject(row.line, "bad_time", when);
      if (*t >= kYear2000UnixS) {
        s.time_unix_s = *t;
        s.time_known = true;
      }
    }
    if (!s.time_known) ++stats_.time_unknown;
    return true;
  }

  // Channel and band: a valid frequency wins over the channel column.
  bool read_channel(const CsvRowView& row, Sample& s) {
    const std::string_view chan_text = trim(field(row, kChannel));
    bool chan_garbage = false;
    int channel = 0;
    if (!chan_text.empty()) {
      auto c = parse_int(chan_text);
      if (!c) {
        chan_garbage = true;
      } else if (*c > 0 && *c < 1000) {
        channel = static_cast<int>(*c);
      } else if (*c >= 1000 && !layout_.has_frequency_col && *c < 100000) {
        s.frequency_mhz = static_cast<int>(*c);  // Kismet-style frequency in the Channel column
      }
    }
    if (layout_.has_frequency_col) {
      auto f = parse_int(field(row, kFrequency));
      if (f && *f > 0 && *f < 100000) s.frequency_mhz = static_cast<int>(*f);
    }
    std::optional<ChannelInfo> from_freq;
    if (s.frequency_mhz > 0) from_freq = channel_from_frequency(s.frequency_mhz);
    if (from_freq) {
      if (chan_garbage || (channel != 0 && channel != from_freq->channel)) ++stats_.channel_corrected;
      s.channel = from_freq->channel;
      s.band = from_freq->band;
    } else if (chan_garbage) {
      return reject(row.line, "bad_channel", chan_text);
    } else {
      s.channel = channel;
      s.band = band_from_channel(channel);
      if (s.band == Band::k2g4) s.frequency_mhz = channel == 14 ? 2484 : 2407 + 5 * channel;
      if (s.band == Band::k5g) s.frequency_mhz = 5000 + 5 * channel;
    }
    return true;
  }

  // Counts the row as rejected for `key` (with an example while there is room); false, so a
  // parse step can `return reject(...)`.
  bool reject(std::size_t line, const char* key, std::string_view detail) {
    ++stats_.rejected[key];
    if (stats_.examples.size() < options_.max_examples) {
      std::string reason = key;
      if (!detail.empty()) reason += ": " + printable_excerpt(detail);
      stats_.examples.push_back({layout_.file_name + ":" + std::to_string(line), line, std::move(reason)});
    }
    return false;
  }

  const Layout& layout_;
  const SurveyReadOptions& options_;
  std::uint32_t file_index_;
  Chunk& chunk_;
  SurveyStats& stats_;
  std::string last_auth_ = "\x01";  // never a real AuthMode
  Security last_security_ = Security::kUnknown;
};

// Adds `part`'s counts and examples (line numbers relative to `line_offset`) to `into`, and
// moves its samples to the end of `into.samples` (leaving part.samples empty, its capacity kept
// for reuse unless it became into.samples).
void merge_part(Survey& into, Survey& part, std::size_t line_offset, const std::string& file_name,
                std::size_t max_examples) {
  SurveyStats& a = into.stats;
  const SurveyStats& b = part.stats;
  a.rows += b.rows;
  a.kept += b.kept;
  a.skipped_non_wifi += b.skipped_non_wifi;
  for (const auto& [k, v] : b.non_wifi_by_type) a.non_wifi_by_type[k] += v;
  for (const auto& [k, v] : b.rejected) a.rejected[k] += v;
  a.channel_corrected += b.channel_corrected;
  a.time_unknown += b.time_unknown;
  for (const auto& e : b.examples) {
    if (a.examples.size() >= max_examples) break;
    const std::size_t line = e.line + line_offset;
    a.examples.push_back({file_name + ":" + std::to_string(line), line, e.reason});
  }
  const auto offset = static_cast<std::uint32_t>(line_offset);
  if (into.samples.empty() && into.samples.capacity() < part.samples.size()) {
    into.samples = std::move(part.samples);
    if (offset != 0) {
      for (auto& s : into.samples) s.line += offset;
    }
  } else {
    for (auto& s : part.samples) {
      s.line += offset;
      into.samples.push_back(std::move(s));
    }
  }
  part.samples.clear();
}

// Read-only memory map of a regular file; empty when it cannot be mapped.
class FileMap {
 public:
  explicit FileMap(const std::filesystem::path& path) {
    struct stat by_name {};
    if (::stat(path.c_str(), &by_name) != 0 || !S_ISREG(by_name.st_mode)) return;  // never open a FIFO here
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
      regular_ = true;
      size_ = static_cast<std::size_t>(st.st_size);
      if (size_ > 0) {
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) {
          regular_ = false;
        } else {
          base_ = p;
        }
      }
    }
    ::close(fd);
  }
  ~FileMap() {
    if (base_) ::munmap(base_, size_);
  }
  FileMap(const FileMap&) = delete;
  FileMap& operator=(const FileMap&) = delete;
  [[nodiscard]] bool ok() const { return regular_; }
  [[nodiscard]] std::string_view bytes() const {
    return base_ ? std::string_view(static_cast<const char*>(base_), size_) : std::string_view();
  }

 private:
  void* base_ = nullptr;
  std::size_t size_ = 0;
  bool regular_ = false;
};

// The data rows bytes[data_start, end) cut into chunks of about options.chunk_bytes (one chunk
// below options.parallel_min_bytes or with one thread), each starting after a line end.
std::vector<Chunk> split_into_chunks(std::string_view bytes, std::size_t data_start,
                                     const SurveyReadOptions& options) {
  const std::size_t size = bytes.size();
  const std::size_t n = size - data_start;
  std::size_t count = 1;
  if (options.threads >= 2 && n >= options.parallel_min_bytes && n > 0)
    count = static_cast<std::size_t>(std::max<std::uint64_t>(
        1, (n + options.chunk_bytes - 1) / std::max<std::uint64_t>(1, options.chunk_bytes)));
  std::vector<Chunk> chunks;
  std::size_t begin = data_start;
  for (std::size_t k = 1; k < count; ++k) {
    // Split just after a line end found near the even split point (a split inside a quoted
    // field is repaired by the merge). No line end within a record's length: no split there.
    const std::size_t at = data_start + n / count * k + n % count * k / count;
    if (at <= begin) continue;
    const void* nl = std::memchr(bytes.data() + at, '\n', std::min(size - at, kMaxSurveyRecordBytes + 1));
    if (!nl) continue;
    const std::size_t split = static_cast<std::size_t>(static_cast<const char*>(nl) - bytes.data()) + 1;
    if (split >= size) break;
    chunks.emplace_back().begin = begin;
    chunks.back().end = split;
    begin = split;
  }
  chunks.emplace_back().begin = begin;
  chunks.back().end = size;
  return chunks;
}

// threads − 1 helpers parse chunks ahead (at most `window` beyond the merged ones, reusing the
// merged chunks' sample buffers) while one thread merges them in order, so each sample is
// copied once; the merging thread parses a chunk itself whenever the next one is not ready.
class ChunkPool {
 public:
  ChunkPool(std::vector<Chunk>& chunks, int threads, std::function<void(Chunk&)> parse)
      : chunks_(chunks),
        parse_(std::move(parse)),
        window_(2 * (std::min<std::size_t>(chunks.size(), static_cast<std::size_t>(threads)) - 1) + 4),
        done_(chunks.size(), 0) {
    const std::size_t helpers = std::min<std::size_t>(chunks.size(), static_cast<std::size_t>(threads)) - 1;
    for (std::size_t t = 0; t < helpers; ++t) pool_.emplace_back([this] { work(); });
  }
  ~ChunkPool() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    for (auto& t : pool_) t.join();
  }
  ChunkPool(const ChunkPool&) = delete;
  ChunkPool& operator=(const ChunkPool&) = delete;

  // Until chunk k is parsed, helping meanwhile.
  void await(std::size_t k) {
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        if (done_[k]) return;
      }
      if (!help()) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return done_[k] != 0; });
        return;
      }
    }
  }

  // Chunk k is merged: its sample buffer is free for reuse, and a failed chunk stops the rest.
  void merged(std::size_t k) {
    {
      std::lock_guard lock(mutex_);
      merged_ = k + 1;
      spare_.push_back(std::move(chunks_[k].part.samples));
      stop_ = chunks_[k].failed;
    }
    changed_.notify_all();
  }

 private:
  void run(std::size_t k) {  // chunk k, claimed by this thread
    {
      std::lock_guard lock(mutex_);
      if (!spare_.empty()) {
        chunks_[k].part.samples = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    parse_(chunks_[k]);
    {
      std::lock_guard lock(mutex_);
      done_[k] = 1;
    }
    changed_.notify_all();
  }

  void work() {
    for (std::size_t k; (k = next_.fetch_add(1)) < chunks_.size();) {
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return stop_ || k < merged_ + window_; });
        if (stop_) return;
      }
      run(k);
    }
  }

  // The merging thread claims the next unclaimed chunk if it lies within the window.
  bool help() {
    std::size_t k = next_.load();
    while (k < chunks_.size()) {
      {
        std::lock_guard lock(mutex_);
        if (stop_ || k >= merged_ + window_) return false;
      }
      if (next_.compare_exchange_weak(k, k + 1)) {
        run(k);
        return true;
      }
    }
    return false;
  }

  std::vector<Chunk>& chunks_;
  std::function<void(Chunk&)> parse_;
  const std::size_t window_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<char> done_;
  std::size_t merged_ = 0;
  bool stop_ = false;
  std::vector<std::vector<Sample>> spare_;
  std::atomic<std::size_t> next_{0};
  std::vector<std::thread> pool_;  // last: the helpers start once the rest is set up
};

// Chunk d parsed again from `begin`, where the record cut at its start ended (its sample
// buffer kept).
void reparse_from(Chunk& d, std::size_t begin, const std::function<void(Chunk&)>& parse) {
  std::vector<Sample> buffer = std::move(d.part.samples);
  buffer.clear();
  const std::size_t end = d.end;
  d = Chunk{};
  d.begin = begin;
  d.end = end;
  d.part.samples = std::move(buffer);
  parse(d);
}

// One file's rows in `bytes` after the header, in chunks parsed by up to options.threads
// threads and merged in file order; the same samples, counts and messages as one pass.
void read_rows(const Layout& layout, std::string_view bytes, std::size_t data_start, std::size_t header_lines,
               std::uint32_t index, const SurveyReadOptions& options, Survey& survey) {
  const std::size_t size = bytes.size();
  std::vector<Chunk> chunks = split_into_chunks(bytes, data_start, options);
  const std::function<void(Chunk&)> parse = [&](Chunk& c) {
    auto reader =
        CsvReader::over(layout.info.path, bytes.substr(c.begin, c.end - c.begin),
                        CsvOptions{kMaxSurveyRecordBytes, options.max_multiline_field_bytes}, false);
    c.part.samples.reserve((c.end - c.begin) / 100 + 16);
    RowParser(layout, options, index, c).rows(reader, c.end == size);
  };
  std::size_t line_offset = header_lines;
  if (chunks.size() == 1) {
    parse(chunks[0]);
    merge_part(survey, chunks[0].part, line_offset, layout.file_name, options.max_examples);
    survey.stats.bytes += chunks[0].begin + chunks[0].bytes;
    return;
  }
  std::size_t bytes_end = data_start;
  {
    ChunkPool pool(chunks, options.threads, parse);
    for (std::size_t k = 0; k < chunks.size(); ++k) {
      Chunk& c = chunks[k];
      pool.await(k);
      if (k == 0) {  // room for all, estimated from the first chunk (reserving touches no page)
        const double per_byte =
            static_cast<double>(c.part.samples.size() + 1) / static_cast<double>(c.end - c.begin);
        survey.samples.reserve(
            survey.samples.size() +
            static_cast<std::size_t>(1.1 * per_byte * static_cast<double>(size - data_start)) + 1024);
      }
      merge_part(survey, c.part, line_offset, layout.file_name, options.max_examples);
      line_offset += c.lines;
      bytes_end = c.begin + c.bytes;
      pool.merged(k);
      if (c.failed) break;
      if (c.cut) {  // its last record runs on into the next chunk: parse that again from there
        pool.await(k + 1);
        reparse_from(chunks[k + 1], c.begin + c.bytes, parse);
      }
    }
  }
  survey.stats.bytes += bytes_end;
}

// Flags `file` as a WiGLE server export when its samples (samples[first..]) look like one: enough
// of them, every BSSID once, and mostly unknown channels or FirstSeen times over months.
void classify_file(SurveyFile& file, const std::vector<Sample>& samples, std::size_t first) {
  const std::size_t n = samples.size() - first;
  if (n < kServerExportMinSamples) return;
  std::vector<Bssid> bssids;
  bssids.reserve(n);
  std::size_t unknown_channel = 0;
  std::int64_t t0 = std::numeric_limits<std::int64_t>::max(), t1 = std::numeric_limits<std::int64_t>::min();
  for (std::size_t i = first; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    bssids.push_back(s.bssid);
    if (s.channel <= 0) ++unknown_channel;
    if (s.time_known) {
      t0 = std::min(t0, s.time_unix_s);
      t1 = std::max(t1, s.time_unix_s);
    }
  }
  std::sort(bssids.begin(), bssids.end());
  if (std::adjacent_find(bssids.begin(), bssids.end()) != bssids.end()) return;  // a walk repeats APs
  constexpr std::int64_t kMonthS = 30 * 86400;
  const bool mostly_unknown = unknown_channel * 10 >= n * 9;
  const bool spread = t0 <= t1 && t1 - t0 > kMonthS;
  if (!mostly_unknown && !spread) return;
  file.server_export = true;
  file.server_export_reason = std::to_string(n) + " rows, each BSSID once";
  if (mostly_unknown) {
    file.server_export_reason +=
        ", " + std::to_string(unknown_channel * 100 / n) + "% with an unknown channel";
  }
  if (spread) file.server_export_reason += ", FirstSeen over " + std::to_string((t1 - t0) / 86400) + " days";
}

// One file: header, then its rows (memory-mapped; read in blocks when it cannot be mapped).
Status read_file(const std::filesystem::path& path, std::uint32_t index, const SurveyReadOptions& options,
                 Survey& survey) {
  const FileMap map(path);
  if (map.ok()) {
    auto reader = CsvReader::over(path, map.bytes(),
                                  CsvOptions{kMaxSurveyRecordBytes, options.max_multiline_field_bytes});
    WIFIXR_TRY_ASSIGN(auto layout, read_header(reader, options));
    survey.files.push_back(layout.info);
    const std::size_t first = survey.samples.size();
    read_rows(layout, map.bytes(), reader.bytes_read(), reader.line(), index, options, survey);
    classify_file(survey.files.back(), survey.samples, first);
    return Ok{};
  }
  // A pipe, a device, ...: read in blocks.
  const CsvOptions blocks{kMaxSurveyRecordBytes, options.max_multiline_field_bytes};
  WIFIXR_TRY_ASSIGN(auto reader, CsvReader::open(path, blocks));
  WIFIXR_TRY_ASSIGN(auto layout, read_header(reader, options));
  survey.files.push_back(layout.info);
  const std::size_t first = survey.samples.size();
  Chunk all;
  RowParser(layout, options, index, all).rows(reader, true);
  merge_part(survey, all.part, 0, layout.file_name, options.max_examples);
  classify_file(survey.files.back(), survey.samples, first);
  survey.stats.bytes += reader.bytes_read();
  return Ok{};
}

}  // namespace

std::uint64_t SurveyStats::rejected_total() const {
  std::uint64_t n = 0;
  for (const auto& [k, v] : rejected) n += v;
  return n;
}

std::optional<Bssid> parse_bssid(std::string_view t) {
  if (t.size() != 17) return std::nullopt;
  const char sep = t[2];
  if (sep != ':' && sep != '-') return std::nullopt;
  Bssid out = 0;
  unsigned bad = 0;  // any non-digit or wrong separator, checked once at the end
  for (std::size_t p = 0; p < 18; p += 3) {
    const unsigned hi = kHexValue[static_cast<unsigned char>(t[p])];
    const unsigned lo = kHexValue[static_cast<unsigned char>(t[p + 1])];
    bad |= (hi | lo) & 0xF0u;
    if (p > 0) bad |= static_cast<unsigned>(t[p - 1] != sep);
    out = (out << 8) | static_cast<Bssid>(hi * 16 + lo);
  }
  if (bad) return std::nullopt;
  return out;
}

std::string decode_octal_escapes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  auto is_oct = [](char c) { return c >= '0' && c <= '7'; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 3 < text.size() && is_oct(text[i + 1]) && is_oct(text[i + 2]) &&
        is_oct(text[i + 3])) {
      const int v = (text[i + 1] - '0') * 64 + (text[i + 2] - '0') * 8 + (text[i + 3] - '0');
      if (v <= 0xFF) {
        out += static_cast<char>(v);
        i += 3;
        continue;
      }
    }
    if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '\\') {
      out += '\\';
      ++i;
      continue;
    }
    out += text[i];
  }
  return out;
}

std::optional<std::int64_t> parse_utc_timestamp(std::string_view t) {
  // yyyy-MM-dd HH:mm:ss, optionally with fractional seconds which are dropped.
  if (t.size() < 19) return std::nullopt;
  auto digits = [&](std::size_t pos, std::size_t n) -> int {
    int v = 0;
    for (std::size_t i = pos; i < pos + n; ++i) {
      if (t[i] < '0' || t[i] > '9') return -1;
      v = v * 10 + (t[i] - '0');
    }
    return v;
  };
  if (t[4] != '-' || t[7] != '-' || (t[10] != ' ' && t[10] != 'T') || t[13] != ':' || t[16] != ':')
    return std::nullopt;
  if (t.size() > 19) {
    if (t[19] != '.') return std::nullopt;
    for (std::size_t i = 20; i < t.size(); ++i) {
      if (t[i] < '0' || t[i] > '9') return std::nullopt;
    }
  }
  const int y = digits(0, 4), mo = digits(5, 2), d = digits(8, 2), h = digits(11, 2), mi = digits(14, 2),
            s = digits(17, 2);
  if (y < 0 || mo < 1 || mo > 12 || d < 1 || h < 0 || h > 23 || mi < 0 || mi > 59 || s < 0 || s > 60)
    return std::nullopt;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  const int dim = kDays[mo - 1] + (mo == 2 && leap ? 1 : 0);
  if (d > dim) return std::nullopt;
  // Days from civil (H. Hinnant's algorithm).
  const int yy = y - (mo <= 2 ? 1 : 0);
  const int era = (yy >= 0 ? yy : yy - 399) / 400;
  const int yoe = yy - era * 400;
  const int doy = (153 * (mo + (mo > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const std::int64_t days = static_cast<std::int64_t>(era) * 146097 + doe - 719468;
  return days * 86400 + h * 3600 + mi * 60 + s;
}

Result<Survey> read_surveys(const std::vector<std::filesystem::path>& paths,
                            const SurveyReadOptions& options) {
  Survey survey;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    WIFIXR_TRY(read_file(paths[i], static_cast<std::uint32_t>(i), options, survey));
  }
  return survey;
}

Result<Survey> read_survey_bytes(const std::string& name, std::string_view bytes,
                                 const SurveyReadOptions& options) {
  Survey survey;
  auto reader =
      CsvReader::over(name, bytes, CsvOptions{kMaxSurveyRecordBytes, options.max_multiline_field_bytes});
  WIFIXR_TRY_ASSIGN(auto layout, read_header(reader, options));
  survey.files.push_back(layout.info);
  read_rows(layout, bytes, reader.bytes_read(), reader.line(), 0, options, survey);
  classify_file(survey.files.back(), survey.samples, 0);
  return survey;
}

std::string server_export_message(const SurveyFile& file) {
  return file.path.string() + " looks like a WiGLE server export (" + file.server_export_reason +
         "): one row per network, its best fix; it is not a walk, a bake from it shows where networks were "
         "best heard, not their coverage";
}

std::string format_summary(const Survey& survey) {
  const SurveyStats& st = survey.stats;
  std::ostringstream o;
  o << "files: " << survey.files.size() << " (";
  for (std::size_t i = 0; i < survey.files.size(); ++i) {
    const auto& f = survey.files[i];
    o << (i ? ", " : "") << f.path.filename().string() << " WiGLE "
      << (f.version.empty() ? "(no version line)" : f.version) << (f.kismet ? " Kismet" : "");
  }
  o << ")\n";
  for (const auto& f : survey.files) {
    if (f.server_export) o << "note: " << server_export_message(f) << "\n";
  }
  o << "rows read: " << st.rows << "\n";
  o << "kept: " << st.kept << "\n";
  o << "skipped (not WiFi): " << st.skipped_non_wifi;
  if (!st.non_wifi_by_type.empty()) {
    o << " (";
    bool first = true;
    for (const auto& [t, n] : st.non_wifi_by_type) {
      o << (first ? "" : ", ") << t << " " << n;
      first = false;
    }
    o << ")";
  }
  o << "\n";
  o << "rejected: " << st.rejected_total() << "\n";
  for (const auto& [reason, n] : st.rejected) o << "  " << reason << ": " << n << "\n";
  if (!st.examples.empty()) {
    o << "first rejected rows:\n";
    for (const auto& e : st.examples) o << "  " << e.where << ": " << e.reason << "\n";
  }
  o << "channel corrected from frequency: " << st.channel_corrected << "\n";
  o << "samples without a usable time: " << st.time_unknown << "\n";
  std::set<Bssid> bssids;
  std::set<std::string> ssids;
  // Keyed as group_networks keys ssid+channel: a hidden SSID is one network per BSSID.
  std::set<std::pair<std::string, int>> ssid_channel;
  std::size_t hidden = 0;
  double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
  std::int64_t t0 = std::numeric_limits<std::int64_t>::max(), t1 = std::numeric_limits<std::int64_t>::min();
  for (const auto& s : survey.samples) {
    bssids.insert(s.bssid);
    ssids.insert(s.ssid);
    if (s.ssid.empty()) {
      hidden += ssid_channel.emplace("<hidden> " + format_bssid(s.bssid), s.channel).second ? 1 : 0;
    } else {
      ssid_channel.emplace(s.ssid, s.channel);
    }
    lat0 = std::min(lat0, s.lat_deg);
    lat1 = std::max(lat1, s.lat_deg);
    lon0 = std::min(lon0, s.lon_deg);
    lon1 = std::max(lon1, s.lon_deg);
    if (s.time_known) {
      t0 = std::min(t0, s.time_unix_s);
      t1 = std::max(t1, s.time_unix_s);
    }
  }
  o << "BSSIDs: " << bssids.size() << "\n";
  o << "SSIDs: " << ssids.size() << "\n";
  o << "networks (ssid+channel): " << ssid_channel.size();
  if (hidden > 0) o << " (" << hidden << " of them hidden SSIDs, one network per BSSID and channel)";
  o << "\n";
  char buf[160];
  if (!survey.samples.empty()) {
    std::snprintf(buf, sizeof buf, "bounding box: lat [%.6f, %.6f] lon [%.6f, %.6f] deg\n", lat0, lat1, lon0,
                  lon1);
    o << buf;
  } else {
    o << "bounding box: none (no samples kept)\n";
  }
  if (t0 <= t1) {
    auto fmt = [](std::int64_t t) {
      const std::int64_t days = t >= 0 ? t / 86400 : (t - 86399) / 86400;
      const std::int64_t secs = t - days * 86400;
      // civil from days (H. Hinnant)
      const std::int64_t z = days + 719468;
      const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
      const std::int64_t doe = z - era * 146097;
      const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
      const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
      const std::int64_t mp = (5 * doy + 2) / 153;
      const std::int64_t d = doy - (153 * mp + 2) / 5 + 1;
      const std::int64_t m = mp < 10 ? mp + 3 : mp - 9;
      const std::int64_t y = yoe + era * 400 + (m <= 2 ? 1 : 0);
      char b[128];
      std::snprintf(b, sizeof b, "%04lld-%02lld-%02lld %02lld:%02lld:%02lld", static_cast<long long>(y),
                    static_cast<long long>(m), static_cast<long long>(d), static_cast<long long>(secs / 3600),
                    static_cast<long long>(secs / 60 % 60), static_cast<long long>(secs % 60));
      return std::string(b);
    };
    o << "time span: " << fmt(t0) << " to " << fmt(t1) << " UTC (" << (t1 - t0) << " s)\n";
  } else {
    o << "time span: unknown\n";
  }
  return o.str();
}

}  // namespace wifixr::assets
