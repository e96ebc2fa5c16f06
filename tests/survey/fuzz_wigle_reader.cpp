// @brief libFuzzer target: arbitrary bytes through the CSV reader and the WiGLE survey reader.
// Built only with clang (scripts/fuzz.sh); any crash, leak or sanitizer report is a failure.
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
  auto survey = read_survey_bytes("fuzz.csv", bytes, opt);
  if (survey.ok()) {
    (void)format_summary(survey.value());
    auto samples = survey->samples;
    merge_duplicate_samples(samples);
    (void)group_networks(samples, NetworkKey::kSsidChannel, {});
  }
  return 0;
}
