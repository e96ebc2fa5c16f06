// @brief libFuzzer target: arbitrary bytes through the CSV reader and the WiGLE survey reader.
// Built only with clang (scripts/fuzz.sh); any crash, leak or sanitizer report is a failure, and
// so is a chunked parallel parse that differs from the one-pass parse.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "assets/csv/csv_reader.hpp"
#include "assets/survey/networks.hpp"
#include "assets/survey/wigle_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::assets;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  {
    auto reader = CsvReader::from_memory("fuzz.csv", bytes, CsvOptions{4096});
    CsvRecord record;
    for (int guard = 0; guard < 100000; ++guard) {
      auto got = reader.next(record);
      if (!got.ok() || !got.value()) break;
    }
  }
  SurveyReadOptions opt;
  opt.octal_escapes = OctalEscapes::kAlways;
  opt.threads = 1;
  auto survey = read_survey_bytes("fuzz.csv", bytes, opt);
  // The chunked parallel parse, cut every few bytes (inside quoted fields too), must give the
  // same result as one pass.
  SurveyReadOptions split = opt;
  split.threads = 2;
  split.parallel_min_bytes = 1;
  split.chunk_bytes = 1 + size % 97;
  auto chunked = read_survey_bytes("fuzz.csv", bytes, split);
  if (survey.ok() != chunked.ok()) __builtin_trap();
  if (survey.ok()) {
    const Survey& a = survey.value();
    const Survey& b = chunked.value();
    if (a.samples.size() != b.samples.size() || a.stats.rows != b.stats.rows ||
        a.stats.kept != b.stats.kept || a.stats.rejected != b.stats.rejected ||
        a.stats.bytes != b.stats.bytes || a.stats.examples.size() != b.stats.examples.size() ||
        format_summary(a) != format_summary(b))
      __builtin_trap();
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
      const Sample& x = a.samples[i];
      const Sample& y = b.samples[i];
      if (x.bssid != y.bssid || x.ssid != y.ssid || x.line != y.line || x.rssi_dbm != y.rssi_dbm ||
          x.channel != y.channel || x.time_unix_s != y.time_unix_s)
        __builtin_trap();
    }
  }
  if (survey.ok()) {
    (void)format_summary(survey.value());
    auto samples = survey->samples;
    merge_duplicate_samples(samples);
    (void)group_networks(samples, NetworkKey::kSsidChannel, {});
  }
  return 0;
}
