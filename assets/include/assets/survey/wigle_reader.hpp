/// @brief Reads WiGLE CSV survey files (versions 1.4 and 1.6, Kismet's WiGLE export) into samples.
///
/// Format: line 1 is a version line (`WigleWifi-1.4,appRelease=...`), line 2 the column line;
/// columns are found by header name, never by position. Required columns: MAC, RSSI,
/// CurrentLatitude, CurrentLongitude. Optional: SSID, AuthMode, FirstSeen, Channel, Frequency,
/// AltitudeMeters, AccuracyMeters, Type (absent → every row is WIFI). A file whose first line is
/// the column line (no version line) is accepted too.
///
/// Row rules (each rejected row is counted by reason, the first few are kept with file:line):
///  - `Type` other than WIFI (BT, BLE, GSM, LTE, ...) → skipped and counted per type (not an
///    error: such rows are not WiFi samples).
///  - Field count differing from the column line → `field_count`.
///  - MAC not six hex octets → `bad_bssid`; RSSI not a number → `bad_rssi`; outside
///    [−130, 0] dBm → `rssi_out_of_range`; latitude/longitude not a finite number or outside
///    [−90, 90] / [−180, 180] → `bad_position`; exactly (0, 0) → `no_gps_fix`;
///    AccuracyMeters above the threshold → `poor_accuracy`; FirstSeen present but not
///    `yyyy-MM-dd HH:mm:ss` → `bad_time`; Channel text that is not an integer and no usable
///    Frequency → `bad_channel`.
///  - Frequency (MHz) wins over Channel: channel and band are derived from it and a Channel that
///    disagrees is corrected (counted as `channel_corrected`, row kept). `Channel` −1, 0 or empty
///    means unknown. A Channel value above 1000 in a file without a Frequency column is taken as
///    a frequency in MHz (some Kismet exports do this). Without a frequency, a 2.4 or 5 GHz
///    channel gives its centre frequency, so 1.4 and 1.6 files of one survey give equal samples.
///  - Kismet's backslash-octal escapes in SSIDs (`\342\200\231`) are decoded when the version
///    line names Kismet (or always/never, by option).
///  - FirstSeen before 2000-01-01 (e.g. 1970) keeps the row with `time_known = false`.
///
/// WiGLE server exports. A file downloaded from WiGLE's web site (search results, "my uploads")
/// holds one row per network, at the place its best reading was logged, usually with `Channel`
/// −1, and no header field is known to mark it, so its rows must tell. It is read like any other
/// file (not refused), but `SurveyFile::server_export` says it looks like one when the file's
/// kept WiFi samples number at least `kServerExportMinSamples`, no BSSID appears in two of them,
/// and either at least 90% of them have an unknown channel or their known FirstSeen times span
/// more than 30 days. A walk logs each access point again and again as the phone moves, so it
/// repeats BSSIDs within a few scans; its channels are known and its times lie within hours.
/// Callers say so: `format_summary` prints a line, `wifixr bake` a warning (layers baked from
/// such a file show where networks were best heard, not their coverage).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "assets/survey/sample.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

enum class OctalEscapes { kAuto, kAlways, kNever };

struct SurveyReadOptions {
  double max_accuracy_m = 25.0;  ///< drop samples with a worse (larger) GPS accuracy
  OctalEscapes octal_escapes = OctalEscapes::kAuto;
  std::size_t max_examples = 8;  ///< rejected rows remembered with file:line and reason
  /// Files are memory-mapped. The data rows of a file of at least `parallel_min_bytes` are cut
  /// into chunks of about `chunk_bytes` (each starting after a line end) that `threads`
  /// threads parse, merged in file order. A chunk whose last record is a quoted field running
  /// on past its end (a quoted newline at the cut) is finished by parsing the next chunk again
  /// from that record. Samples, counts, examples and their file:line are identical for any
  /// thread count and chunk size (tested).
  int threads = 2;
  std::uint64_t parallel_min_bytes = std::uint64_t{16} << 20;
  std::uint64_t chunk_bytes = std::uint64_t{8} << 20;
  /// A quoted field may hold a line break (an SSID with a newline), but no survey field is
  /// longer than an SSID's 32 bytes: a quoted "field" that crosses a line end and grows past
  /// this many bytes is an unclosed quote swallowing the next rows. Its row is rejected
  /// ("unclosed_quote", with its line) and reading goes on at the next line. 0: no limit.
  std::size_t max_multiline_field_bytes = 64;
};

/// One rejected row, for the summary ("file:line: reason").
struct RejectedRow {
  std::string where;  ///< "file:line"
  std::size_t line = 0;
  std::string reason;  ///< reason key plus detail, e.g. "rssi_out_of_range: 12"
};

/// Counts for one read (one or several files). `rows` counts data rows (after the header).
struct SurveyStats {
  std::uint64_t rows = 0;
  std::uint64_t kept = 0;
  std::uint64_t skipped_non_wifi = 0;
  std::map<std::string, std::uint64_t> non_wifi_by_type;  ///< "BT" → 12, ...
  std::map<std::string, std::uint64_t> rejected;          ///< reason key → count
  std::uint64_t channel_corrected = 0;
  std::uint64_t time_unknown = 0;
  std::uint64_t bytes = 0;
  std::vector<RejectedRow> examples;
  [[nodiscard]] std::uint64_t rejected_total() const;
};

/// A file needs at least this many kept WiFi samples before it can look like a server export.
inline constexpr std::size_t kServerExportMinSamples = 10;

/// Per-file facts from the version line, and what the file's rows look like.
struct SurveyFile {
  std::filesystem::path path;
  std::string version;      ///< "1.4", "1.6", or "" without a version line
  std::string app_release;  ///< e.g. "2.70" or "Kismet2023..."
  std::string model;
  bool kismet = false;
  /// Looks like a WiGLE server export, not a walk (rule in the comment at the top of this file).
  bool server_export = false;
  /// Why, for messages: "12 rows, each BSSID once, 100% with an unknown channel"; "" otherwise.
  std::string server_export_reason;
};

struct Survey {
  std::vector<SurveyFile> files;
  std::vector<Sample> samples;  ///< in file order, then line order
  SurveyStats stats;
};

/// Reads every file in order. A file that cannot be opened, is empty, or whose first lines are
/// not a WiGLE version/column line fails the whole read with one clear Error naming the file
/// (nothing partial is returned). A file with no usable rows is not an error here: callers check
/// `samples.empty()` and print the summary.
Result<Survey> read_surveys(const std::vector<std::filesystem::path>& paths,
                            const SurveyReadOptions& options = {});

/// Same for in-memory bytes (tests, fuzzing); `name` is used as the file name in messages.
Result<Survey> read_survey_bytes(const std::string& name, std::string_view bytes,
                                 const SurveyReadOptions& options = {});

/// Human-readable summary: rows read, kept, skipped, rejected by reason with the first
/// examples, a line per file that looks like a WiGLE server export, BSSIDs, SSIDs, networks by
/// ssid+channel (counted as `group_networks` counts them: each hidden BSSID is its own network,
/// so the number equals `survey-info`'s listing), bounding box and time span of the kept samples.
std::string format_summary(const Survey& survey);

/// "FILE looks like a WiGLE server export (REASON): ..." for a file flagged `server_export`, the
/// text that `format_summary` and `wifixr bake` print.
std::string server_export_message(const SurveyFile& file);

/// Decodes backslash-octal escapes (`\ooo`, exactly three octal digits) and `\\`; anything else
/// is kept as written.
std::string decode_octal_escapes(std::string_view text);

/// Parses `yyyy-MM-dd HH:mm:ss` (UTC) to Unix seconds; nullopt when malformed.
std::optional<std::int64_t> parse_utc_timestamp(std::string_view text);

/// Parses a MAC/BSSID written as six two-digit hex octets separated by ':' or '-' (either
/// case); nullopt otherwise (e.g. a GSM cell id such as "310_410_5b2_27a1").
std::optional<Bssid> parse_bssid(std::string_view text);

}  // namespace wifixr::assets
