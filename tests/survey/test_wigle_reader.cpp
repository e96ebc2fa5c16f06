// @brief WiGLE/Kismet reader: every quirk of real files, exact counts, exact parsed values.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "assets/survey/wigle_reader.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

fs::path data(const char* name) {
  return fs::path(WIFIXR_TEST_DATA_DIR) / "survey" / name;
}

const Sample* find(const Survey& s, const char* bssid) {
  const Bssid b = *parse_bssid(bssid);
  for (const auto& x : s.samples) {
    if (x.bssid == b) return &x;
  }
  return nullptr;
}

// The same reading: every field a row of any format gives (not where it came from).
bool same_reading(const Sample& x, const Sample& y) {
  return x.bssid == y.bssid && x.ssid == y.ssid && x.security == y.security &&
         x.time_unix_s == y.time_unix_s && x.channel == y.channel && x.frequency_mhz == y.frequency_mhz &&
         x.band == y.band && x.rssi_dbm == y.rssi_dbm && x.lat_deg == y.lat_deg && x.lon_deg == y.lon_deg &&
         x.altitude_m == y.altitude_m && x.accuracy_m == y.accuracy_m;
}

std::uint64_t rejected(const Survey& s, const char* key) {
  auto it = s.stats.rejected.find(key);
  return it == s.stats.rejected.end() ? 0 : it->second;
}

}  // namespace

TEST(WigleReader, QuirksFileCountsEveryRow) {
  auto r = read_surveys({data("wigle16_quirks.csv")});
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Survey& s = r.value();
  ASSERT_EQ(s.files.size(), 1u);
  EXPECT_EQ(s.files[0].version, "1.6");
  EXPECT_FALSE(s.files[0].kismet);
  EXPECT_EQ(s.stats.rows, 24u);
  EXPECT_EQ(s.stats.kept, 9u);
  EXPECT_EQ(s.samples.size(), 9u);
  EXPECT_EQ(s.stats.skipped_non_wifi, 4u);
  EXPECT_EQ(s.stats.non_wifi_by_type.at("BLE"), 1u);
  EXPECT_EQ(s.stats.non_wifi_by_type.at("BT"), 1u);
  EXPECT_EQ(s.stats.non_wifi_by_type.at("GSM"), 1u);
  EXPECT_EQ(s.stats.non_wifi_by_type.at("LTE"), 1u);
  EXPECT_EQ(s.stats.rejected_total(), 11u);
  EXPECT_EQ(rejected(s, "rssi_out_of_range"), 2u);
  EXPECT_EQ(rejected(s, "bad_position"), 2u);
  EXPECT_EQ(rejected(s, "no_gps_fix"), 1u);
  EXPECT_EQ(rejected(s, "poor_accuracy"), 1u);
  EXPECT_EQ(rejected(s, "bad_time"), 1u);
  EXPECT_EQ(rejected(s, "bad_bssid"), 1u);
  EXPECT_EQ(rejected(s, "field_count"), 1u);
  EXPECT_EQ(rejected(s, "bad_rssi"), 1u);
  EXPECT_EQ(rejected(s, "bad_channel"), 1u);
  EXPECT_EQ(s.stats.channel_corrected, 2u);
  EXPECT_EQ(s.stats.time_unknown, 1u);
  // First examples carry file:line and the reason.
  ASSERT_GE(s.stats.examples.size(), 2u);
  EXPECT_EQ(s.stats.examples[0].where, "wigle16_quirks.csv:14");
  EXPECT_EQ(s.stats.examples[0].reason, "rssi_out_of_range: 12");
  EXPECT_EQ(s.stats.examples[1].where, "wigle16_quirks.csv:15");
}

TEST(WigleReader, QuirksFileParsedValues) {
  auto r = read_surveys({data("wigle16_quirks.csv")});
  ASSERT_TRUE(r.ok()) << r.error().message();
  const Survey& s = r.value();

  const Sample* a = find(s, "aa:bb:cc:00:00:01");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->ssid, "CampusNet");
  EXPECT_EQ(a->channel, 6);
  EXPECT_EQ(a->frequency_mhz, 2437);
  EXPECT_EQ(a->band, Band::k2g4);
  EXPECT_EQ(a->security, Security::kWpa2);
  EXPECT_DOUBLE_EQ(a->rssi_dbm, -61.0);
  EXPECT_DOUBLE_EQ(a->lat_deg, 38.987);
  EXPECT_DOUBLE_EQ(a->lon_deg, -76.942);
  EXPECT_DOUBLE_EQ(a->altitude_m, 30.5);
  EXPECT_DOUBLE_EQ(a->accuracy_m, 5.0);
  EXPECT_TRUE(a->time_known);
  EXPECT_EQ(a->time_unix_s, 1647270566);  // 2022-03-14 15:09:26 UTC
  EXPECT_EQ(a->line, 3u);

  const Sample* b = find(s, "aa:bb:cc:00:00:02");  // upper-case MAC, quoted SSID, decimal RSSI
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(format_bssid(b->bssid), "aa:bb:cc:00:00:02");
  EXPECT_EQ(b->ssid, "Cafe, \"Best\" WiFi");
  EXPECT_DOUBLE_EQ(b->rssi_dbm, -73.0);
  EXPECT_EQ(b->channel, 1);

  const Sample* hidden = find(s, "aa:bb:cc:00:00:03");  // empty SSID, Channel -1
  ASSERT_NE(hidden, nullptr);
  EXPECT_EQ(hidden->ssid, "");
  EXPECT_EQ(hidden->channel, 6);

  const Sample* corrected = find(s, "aa:bb:cc:00:00:04");  // Channel 3 vs 2462 MHz, AuthMode []
  ASSERT_NE(corrected, nullptr);
  EXPECT_EQ(corrected->channel, 11);
  EXPECT_EQ(corrected->security, Security::kOpen);

  const Sample* five = find(s, "aa:bb:cc:00:00:05");  // no Channel, 5180 MHz
  ASSERT_NE(five, nullptr);
  EXPECT_EQ(five->channel, 36);
  EXPECT_EQ(five->band, Band::k5g);
  EXPECT_EQ(five->security, Security::kWpa3);
  EXPECT_DOUBLE_EQ(five->rssi_dbm, -67.5);

  const Sample* six = find(s, "aa:bb:cc:00:00:06");
  ASSERT_NE(six, nullptr);
  EXPECT_EQ(six->channel, 5);
  EXPECT_EQ(six->band, Band::k6g);

  const Sample* old = find(s, "aa:bb:cc:00:00:07");  // 1970 timestamp
  ASSERT_NE(old, nullptr);
  EXPECT_FALSE(old->time_known);
  EXPECT_EQ(old->security, Security::kWep);

  const Sample* multi = find(s, "aa:bb:cc:00:00:11");  // quoted newline in SSID
  ASSERT_NE(multi, nullptr);
  EXPECT_EQ(multi->ssid, "Multi\nline");
  EXPECT_EQ(multi->line, 24u);

  const Sample* garbage_channel = find(s, "aa:bb:cc:00:00:12");
  ASSERT_NE(garbage_channel, nullptr);
  EXPECT_EQ(garbage_channel->channel, 1);

  EXPECT_EQ(find(s, "aa:bb:cc:00:00:08"), nullptr);
  EXPECT_EQ(find(s, "aa:bb:cc:00:00:13"), nullptr);
}

TEST(WigleReader, AccuracyThresholdIsAnOption) {
  SurveyReadOptions opt;
  opt.max_accuracy_m = 4.0;
  auto r = read_surveys({data("wigle16_quirks.csv")}, opt);
  ASSERT_TRUE(r.ok());
  // Kept rows with accuracy 5, 4.5, 6, 6, 8, 5, 5 now fail; 3, 3 remain. The accuracy check
  // comes before the time and channel checks, so rows 20 and 27 (accuracy 5) move too.
  EXPECT_EQ(r->stats.kept, 2u);
  EXPECT_EQ(rejected(r.value(), "poor_accuracy"), 10u);
  EXPECT_EQ(rejected(r.value(), "bad_time"), 0u);
}

TEST(WigleReader, Version14And16AndShuffledColumnsGiveTheSameSamples) {
  auto v14 = read_surveys({data("same_data_v14.csv")});
  auto v16 = read_surveys({data("same_data_v16.csv")});
  auto shuffled = read_surveys({data("same_data_shuffled.csv")});
  ASSERT_TRUE(v14.ok() && v16.ok() && shuffled.ok());
  ASSERT_EQ(v14->samples.size(), 4u);
  EXPECT_EQ(v14->stats.skipped_non_wifi, 1u);
  for (const Survey* other : {&v16.value(), &shuffled.value()}) {
    ASSERT_EQ(other->samples.size(), v14->samples.size());
    for (std::size_t i = 0; i < v14->samples.size(); ++i)
      EXPECT_TRUE(same_reading(v14->samples[i], other->samples[i]))
          << "sample " << i << " (lines " << v14->samples[i].line << ", " << other->samples[i].line << ")";
  }
  EXPECT_EQ(v14->samples[2].ssid, "Lab, 2nd floor");
  EXPECT_EQ(v14->samples[3].band, Band::k5g);
  EXPECT_EQ(v14->samples[3].frequency_mhz, 5180);
}

TEST(WigleReader, KismetOctalEscapesAndFrequencyInChannelColumn) {
  auto r = read_surveys({data("kismet_export.csv")});
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_TRUE(r->files[0].kismet);
  ASSERT_EQ(r->samples.size(), 3u);
  EXPECT_EQ(r->samples[0].ssid, "Caf\xC3\xA9 Libre");
  EXPECT_EQ(r->samples[1].ssid, "Joe\xE2\x80\x99s Lab");
  EXPECT_EQ(r->samples[1].channel, 6);
  EXPECT_EQ(r->samples[1].frequency_mhz, 2437);
  EXPECT_EQ(r->samples[2].ssid, "back\\slash \\q");
  EXPECT_EQ(r->samples[2].channel, 149);
  EXPECT_EQ(r->samples[2].band, Band::k5g);
  // Escapes are left alone when asked to.
  SurveyReadOptions never;
  never.octal_escapes = OctalEscapes::kNever;
  auto raw = read_surveys({data("kismet_export.csv")}, never);
  ASSERT_TRUE(raw.ok());
  EXPECT_EQ(raw->samples[0].ssid, "Caf\\303\\251 Libre");
}

TEST(WigleReader, CrlfLineEndsAndBlankLines) {
  auto r = read_surveys({data("crlf.csv")});
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->samples.size(), 2u);
  EXPECT_EQ(r->samples[0].ssid, "CRLF net");
  EXPECT_EQ(r->samples[1].ssid, "CR\nLF");
  EXPECT_EQ(r->samples[1].line, 5u);
  EXPECT_EQ(r->samples[1].channel, 11);
}

TEST(WigleReader, SeveralFilesAtOnce) {
  auto r = read_surveys({data("same_data_v14.csv"), data("wigle16_quirks.csv")});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->files.size(), 2u);
  EXPECT_EQ(r->stats.kept, 13u);
  EXPECT_EQ(r->samples.front().file_index, 0u);
  EXPECT_EQ(r->samples.back().file_index, 1u);
  const std::string summary = format_summary(r.value());
  EXPECT_NE(summary.find("rows read: 29"), std::string::npos) << summary;
  EXPECT_NE(summary.find("kept: 13"), std::string::npos) << summary;
  EXPECT_NE(summary.find("rejected: 11"), std::string::npos) << summary;
  EXPECT_NE(summary.find("wigle16_quirks.csv:14: rssi_out_of_range: 12"), std::string::npos) << summary;
  EXPECT_NE(summary.find("BSSIDs: 13"), std::string::npos) << summary;
  EXPECT_NE(summary.find("time span: 2019-05-02 14:00:01 to 2022-03-14 15:09:37 UTC"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("bounding box: lat [38.986901, 38.987900]"), std::string::npos) << summary;
}

TEST(WigleReader, NotASurveyGivesOneClearError) {
  struct Case {
    const char* file;
    const char* needle;
  };
  for (const Case& c :
       {Case{"wrong_header.csv", "not a WiGLE survey CSV"},
        Case{"binary_garbage.bin", "not a WiGLE survey CSV"}, Case{"version_only.csv", "no column line"},
        Case{"missing_column.csv", "lacks required column(s): RSSI"}}) {
    auto r = read_surveys({data(c.file)});
    ASSERT_FALSE(r.ok()) << c.file;
    EXPECT_NE(r.error().message().find(c.needle), std::string::npos) << r.error().message();
    EXPECT_NE(r.error().message().find(c.file), std::string::npos) << r.error().message();
  }
  auto missing = read_surveys({data("does_not_exist.csv")});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().reason.find("cannot open"), std::string::npos);
  // One bad file among good ones fails the read: nothing partial comes back.
  auto mixed = read_surveys({data("same_data_v14.csv"), data("wrong_header.csv")});
  EXPECT_FALSE(mixed.ok());
}

TEST(WigleReader, EmptyHeaderOnlyAndAllRejected) {
  const fs::path empty = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "survey_empty.csv";
  { std::ofstream(empty).flush(); }
  auto e = read_surveys({empty});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().reason.find("empty file"), std::string::npos);

  auto h = read_surveys({data("header_only.csv")});
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h->stats.rows, 0u);
  EXPECT_TRUE(h->samples.empty());

  auto a = read_surveys({data("all_rejected.csv")});
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->stats.rows, 3u);
  EXPECT_EQ(a->stats.kept, 0u);
  EXPECT_EQ(rejected(a.value(), "no_gps_fix"), 1u);
  EXPECT_EQ(rejected(a.value(), "rssi_out_of_range"), 1u);
  EXPECT_EQ(rejected(a.value(), "poor_accuracy"), 1u);
  EXPECT_NE(format_summary(a.value()).find("bounding box: none"), std::string::npos);
}

TEST(WigleReader, TenGigabyteLineWithoutNewlineIsRejectedQuickly) {
  // A sparse 10 GB file of NUL bytes: the reader must stop at its record limit, not allocate.
  const fs::path big = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "survey_10gb_line.csv";
  {
    std::ofstream out(big, std::ios::binary | std::ios::trunc);
    out << "WigleWifi-1.6,appRelease=2.70\n";
  }
  ASSERT_EQ(::truncate(big.c_str(), 10LL * 1024 * 1024 * 1024), 0);
  auto r = read_surveys({big});
  fs::remove(big);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("record longer than"), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find(":2"), std::string::npos) << r.error().message();
}

TEST(WigleReader, TruncatedQuoteMidFileIsCountedNotSilentlyDropped) {
  const std::string text =
      "WigleWifi-1.4,appRelease=2.26\n"
      "MAC,SSID,AuthMode,FirstSeen,Channel,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
      "AccuracyMeters,Type\n"
      "10:20:30:40:50:01,ok,[ESS],2019-05-02 14:00:01,1,-52,38.98,-76.94,0,3,WIFI\n"
      "10:20:30:40:50:02,\"never closed,[ESS],2019-05-02 14:00:01,1,-52,38.98,-76.94,0,3,WIFI\n";
  auto r = read_survey_bytes("mem.csv", text);
  ASSERT_TRUE(r.ok()) << r.error().message();
  EXPECT_EQ(r->stats.kept, 1u);
  EXPECT_EQ(rejected(r.value(), "unclosed_quote"), 1u);
  ASSERT_EQ(r->stats.examples.size(), 1u);
  EXPECT_EQ(r->stats.examples[0].where, "mem.csv:4");
  EXPECT_NE(r->stats.examples[0].reason.find("unclosed quote"), std::string::npos);
  // Without the field limit, the old framing error for the rest of the file.
  SurveyReadOptions unlimited;
  unlimited.max_multiline_field_bytes = 0;
  auto u = read_survey_bytes("mem.csv", text, unlimited);
  ASSERT_TRUE(u.ok()) << u.error().message();
  EXPECT_EQ(rejected(u.value(), "csv_error"), 1u);
}

// Issue 22, item 16: an unclosed quote in the SSID once swallowed the next row silently (the
// merged record even had the right field count). Now that row is rejected with its line and the
// next row is read; a real SSID with a newline in it is still one field.
TEST(WigleReader, UnclosedQuoteRejectsItsRowNotTheNext) {
  const std::string text =
      "WigleWifi-1.4,appRelease=2.26\n"
      "MAC,SSID,AuthMode,FirstSeen,Channel,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
      "AccuracyMeters,Type\n"
      "10:20:30:40:50:01,\"two\nlines\",[ESS],2019-05-02 14:00:01,1,-52,38.98,-76.94,0,3,WIFI\n"
      "10:20:30:40:50:02,\"unclosed,[ESS],2019-05-02 14:00:01,1,-52,38.98,-76.94,0,3,WIFI\n"
      "10:20:30:40:50:03,\"quoted\",[ESS],2019-05-02 14:00:01,1,-53,38.98,-76.94,0,3,WIFI\n"
      "10:20:30:40:50:04,plain,[ESS],2019-05-02 14:00:01,1,-54,38.98,-76.94,0,3,WIFI\n";
  for (int threads : {1, 2}) {
    SurveyReadOptions o;
    o.threads = threads;
    o.parallel_min_bytes = threads > 1 ? 1 : o.parallel_min_bytes;
    o.chunk_bytes = 100;
    auto r = read_survey_bytes("mem.csv", text, o);
    ASSERT_TRUE(r.ok()) << r.error().message();
    EXPECT_EQ(r->stats.rows, 4u);
    EXPECT_EQ(r->stats.kept, 3u);
    EXPECT_EQ(rejected(r.value(), "unclosed_quote"), 1u);
    ASSERT_EQ(r->stats.examples.size(), 1u);
    EXPECT_EQ(r->stats.examples[0].where, "mem.csv:5");
    const Sample* two = find(r.value(), "10:20:30:40:50:01");
    ASSERT_NE(two, nullptr);
    EXPECT_EQ(two->ssid, "two\nlines");
    EXPECT_NE(find(r.value(), "10:20:30:40:50:03"), nullptr);
    EXPECT_NE(find(r.value(), "10:20:30:40:50:04"), nullptr);
  }
}

TEST(WigleReader, Helpers) {
  EXPECT_EQ(parse_utc_timestamp("1970-01-01 00:00:00"), 0);
  EXPECT_EQ(parse_utc_timestamp("2000-02-29 12:00:00"), 951825600);
  EXPECT_FALSE(parse_utc_timestamp("2001-02-29 12:00:00"));
  EXPECT_FALSE(parse_utc_timestamp("2022-03-14T15:09"));
  EXPECT_EQ(channel_from_frequency(2484)->channel, 14);
  EXPECT_EQ(channel_from_frequency(5825)->channel, 165);
  EXPECT_EQ(channel_from_frequency(6115)->channel, 33);
  EXPECT_FALSE(channel_from_frequency(2450));
  EXPECT_FALSE(parse_bssid("310410_5b2_27a1"));
  EXPECT_EQ(format_bssid(*parse_bssid("AA-BB-CC-DD-EE-0F")), "aa:bb:cc:dd:ee:0f");
  EXPECT_EQ(decode_octal_escapes("a\\101b\\\\c\\9"), "aAb\\c\\9");
  EXPECT_EQ(decode_octal_escapes("end\\10"), "end\\10");
}

namespace {

// A few MB of WiGLE 1.6 rows with kept, rejected and non-WiFi rows; `middle` goes in the middle.
fs::path write_big(const char* name, const std::string& middle) {
  const fs::path p = fs::path(WIFIXR_TEST_OUTPUT_DIR) / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << "WigleWifi-1.6,appRelease=2.70,model=Pixel 6\n"
         "MAC,SSID,AuthMode,FirstSeen,Channel,Frequency,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
         "AccuracyMeters,RCOIs,MfgrId,Type\n";
  auto rows = [&](int from, int to) {
    for (int k = from; k < to; ++k) {
      char line[256];
      const int kind = k % 50;
      std::snprintf(line, sizeof line,
                    "aa:bb:cc:%02x:%02x:%02x,%s,[WPA2-PSK-CCMP][ESS],2022-03-14 "
                    "15:%02d:%02d,6,2437,%s,38.98%04d,-76.94%04d,30,%s,,,%s\n",
                    (k >> 16) & 0xff, (k >> 8) & 0xff, k & 0xff,
                    kind == 7 ? "\"a, \"\"quoted\"\" one\"" : "net", (k / 60) % 60, k % 60,
                    kind == 3 ? "12" : "-61", k % 10000, (k * 7) % 10000, kind == 5 ? "40" : "5",
                    kind == 9 ? "BLE" : "WIFI");
      out << line;
    }
  };
  rows(0, 30000);
  out << middle;
  rows(30000, 60000);
  return p;
}

// Every field of every sample, every count and every example (with its file:line) equal.
void expect_identical(const Survey& a, const Survey& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const Sample& x = a.samples[i];
    const Sample& y = b.samples[i];
    ASSERT_TRUE(same_reading(x, y) && x.file_index == y.file_index && x.line == y.line &&
                x.time_known == y.time_known)
        << "sample " << i << " (line " << x.line << " vs " << y.line << ")";
  }
  EXPECT_EQ(a.stats.rows, b.stats.rows);
  EXPECT_EQ(a.stats.kept, b.stats.kept);
  EXPECT_EQ(a.stats.skipped_non_wifi, b.stats.skipped_non_wifi);
  EXPECT_EQ(a.stats.non_wifi_by_type, b.stats.non_wifi_by_type);
  EXPECT_EQ(a.stats.rejected, b.stats.rejected);
  EXPECT_EQ(a.stats.channel_corrected, b.stats.channel_corrected);
  EXPECT_EQ(a.stats.time_unknown, b.stats.time_unknown);
  EXPECT_EQ(a.stats.bytes, b.stats.bytes);
  ASSERT_EQ(a.stats.examples.size(), b.stats.examples.size());
  for (std::size_t i = 0; i < a.stats.examples.size(); ++i) {
    EXPECT_EQ(a.stats.examples[i].where, b.stats.examples[i].where);
    EXPECT_EQ(a.stats.examples[i].reason, b.stats.examples[i].reason);
  }
  EXPECT_EQ(format_summary(a), format_summary(b));
}

}  // namespace

// `p` read in one thread and in parallel chunks however small the file; every example kept and
// multi-line fields unbounded (the big files carry a 30 kB field on purpose).
std::pair<wifixr::Result<Survey>, wifixr::Result<Survey>> read_serial_and_parallel(const fs::path& p) {
  SurveyReadOptions one, two;
  one.threads = 1;
  two.parallel_min_bytes = 1;
  one.max_examples = two.max_examples = 100000;
  one.max_multiline_field_bytes = two.max_multiline_field_bytes = 0;
  return {read_surveys({p}, one), read_surveys({p}, two)};
}

TEST(WigleReader, TwoThreadParseEqualsOneThread) {
  const fs::path p = write_big("survey_big.csv", "");
  auto [a, b] = read_serial_and_parallel(p);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->stats.rows, 60000u);
  EXPECT_EQ(a->stats.kept, 60000u - 3 * 1200u);
  EXPECT_EQ(a->stats.rejected.at("rssi_out_of_range"), 1200u);
  EXPECT_EQ(a->samples.back().line, 60002u);
  expect_identical(a.value(), b.value(), "");
  fs::remove(p);
}

TEST(WigleReader, SplitInsideAQuotedFieldIsFinishedByTheNextChunk) {
  std::string ssid = "\"";
  for (int k = 0; k < 1000; ++k) ssid += "line " + std::to_string(k) + " of a long quoted SSID\n";
  ssid += "\"";
  const std::string middle =
      "aa:bb:cc:dd:ee:ff," + ssid + ",[ESS],2022-03-14 15:00:00,6,2437,-50,38.98,-76.94,30,5,,,WIFI\n";
  const fs::path p = write_big("survey_big_quote.csv", middle);
  auto [a, b] = read_serial_and_parallel(p);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->stats.rows, 60001u);
  EXPECT_EQ(a->stats.rejected.count("csv_error"), 0u);
  bool found = false;
  for (const auto& s : b->samples) found = found || (s.bssid == 0xaabbccddeeffull && s.ssid.size() > 30000);
  EXPECT_TRUE(found);
  expect_identical(a.value(), b.value(), "");
  fs::remove(p);
}

namespace {

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

// The chunked parallel parse against one pass, on the quirks file repeated with quoted
// newlines (one longer than a chunk), CRLF and blank lines, for chunk sizes that cut records
// everywhere, including inside quoted fields; and with an unclosed quote near the end.
TEST(WigleReader, ChunkedParallelParseEqualsOnePassOnQuirks) {
  const std::string quirks = file_text(data("wigle16_quirks.csv"));
  const std::size_t header_end = quirks.find('\n', quirks.find('\n') + 1) + 1;
  const std::string rows = quirks.substr(header_end);
  std::string long_ssid = "\"";
  for (int k = 0; k < 40; ++k) long_ssid += "part " + std::to_string(k) + ", \"\"quoted\"\"\r\n";
  long_ssid += "\"";
  std::string text = quirks.substr(0, header_end);
  for (int r = 0; r < 6; ++r) {
    text += rows;
    text += "\r\n\n";
    text += "aa:bb:cc:00:01:0" + std::to_string(r) + "," + long_ssid +
            ",[WPA2-PSK-CCMP][ESS],2022-03-14 15:10:00,6,2437,-58,38.9880,-76.9430,31,5,,,WIFI\r\n";
  }
  const std::string first_row = rows.substr(0, rows.find('\n') + 1);  // has no quote
  const std::string unclosed =
      text +
      "aa:bb:cc:00:02:00,\"never closed,[ESS],2022-03-14 15:11:00,6,2437,-50,38.98,-76.94,31,5,,,WIFI\n" +
      first_row + first_row + first_row;

  SurveyReadOptions one;
  one.threads = 1;
  one.max_examples = 1000;
  // The framing machinery itself, so without the multi-line field limit (the long quoted SSID
  // is 40 lines on purpose); the identity also holds with the default limit, which rejects it.
  for (std::size_t limit : {std::size_t{0}, SurveyReadOptions{}.max_multiline_field_bytes}) {
    one.max_multiline_field_bytes = limit;
    for (const std::string* input : std::initializer_list<const std::string*>{&text, &unclosed}) {
      auto serial = read_survey_bytes("quirks_x6.csv", *input, one);
      ASSERT_TRUE(serial.ok()) << serial.error().message();
      for (int threads : {2, 3}) {
        for (std::uint64_t chunk : {1u, 7u, 64u, 333u, 1000u, 4096u}) {
          SurveyReadOptions many = one;
          many.threads = threads;
          many.parallel_min_bytes = 1;
          many.chunk_bytes = chunk;
          auto parallel = read_survey_bytes("quirks_x6.csv", *input, many);
          ASSERT_TRUE(parallel.ok());
          expect_identical(serial.value(), parallel.value(),
                           (input == &text ? "complete" : "unclosed") + std::string(", threads ") +
                               std::to_string(threads) + ", chunk " + std::to_string(chunk) + ", limit " +
                               std::to_string(limit));
        }
      }
    }
  }
  one.max_multiline_field_bytes = 0;

  // The one-pass figures themselves: 6 × the quirks file's counts plus the 6 long quoted rows.
  auto serial = read_survey_bytes("quirks_x6.csv", text, one);
  auto quirks_only = read_surveys({data("wigle16_quirks.csv")}, one);
  ASSERT_TRUE(serial.ok() && quirks_only.ok());
  EXPECT_EQ(serial->stats.rows, 6 * quirks_only->stats.rows + 6);
  EXPECT_EQ(serial->stats.kept, 6 * quirks_only->stats.kept + 6);
  const Sample* longest = find(serial.value(), "aa:bb:cc:00:01:05");
  ASSERT_NE(longest, nullptr);
  EXPECT_EQ(longest->ssid.substr(0, 23), "part 0, \"quoted\"\npart 1");  // CRLF inside quotes → LF
  EXPECT_EQ(std::count(longest->ssid.begin(), longest->ssid.end(), '\n'), 40);
  // Its line: 2 header lines, then per repeat the quirks rows (+1 for the quoted newline in
  // them), 2 blank lines and the 41-line record.
  const std::size_t per_repeat =
      static_cast<std::size_t>(std::count(rows.begin(), rows.end(), '\n')) + 2 + 41;
  EXPECT_EQ(longest->line, 2 + 5 * per_repeat + per_repeat - 41 + 1);
  auto stopped = read_survey_bytes("quirks_x6.csv", unclosed, one);
  ASSERT_TRUE(stopped.ok());
  EXPECT_EQ(rejected(stopped.value(), "csv_error"), 1u);
  EXPECT_EQ(stopped->stats.kept, serial->stats.kept);  // rows after the open quote are not guessed at
  const std::string where = stopped->stats.examples.back().where;
  EXPECT_EQ(where, "quirks_x6.csv:" + std::to_string(2 + 6 * per_repeat + 1));
  EXPECT_NE(stopped->stats.examples.back().reason.find("never closed"), std::string::npos);
}

// A mapped file and the same bytes in memory, split or not, read alike (file path and
// memory path share the chunked parser; a pipe goes through the block reader).
TEST(WigleReader, MappedFileMemoryAndPipeReadAlike) {
  const fs::path p = data("wigle16_quirks.csv");
  const std::string text = file_text(p);
  SurveyReadOptions split;
  split.parallel_min_bytes = 1;
  split.chunk_bytes = 100;
  auto mapped = read_surveys({p}, split);
  auto memory = read_survey_bytes("wigle16_quirks.csv", text);
  ASSERT_TRUE(mapped.ok() && memory.ok());
  expect_identical(mapped.value(), memory.value(), "mapped vs memory");
  const fs::path fifo = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "survey_fifo.csv";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
  auto piped = read_surveys({fifo});
  writer.join();
  fs::remove(fifo);
  ASSERT_TRUE(piped.ok()) << piped.error().message();
  auto memory_named = read_survey_bytes("survey_fifo.csv", text);
  ASSERT_TRUE(memory_named.ok());
  expect_identical(piped.value(), memory_named.value(), "pipe vs memory");
}

// The server-export rule, file by file: the flag goes to the file that looks like one, each
// condition is needed, and a walk (or a file too small to tell) is never flagged.
TEST(WigleReader, ServerExportIsFlaggedPerFile) {
  auto r = read_surveys({data("same_data_v14.csv"), data("wigle_server_export.csv"),
                         data("wigle16_quirks.csv"), data("walk_unknown_channel.csv")});
  ASSERT_TRUE(r.ok()) << r.error().message();
  ASSERT_EQ(r->files.size(), 4u);
  EXPECT_FALSE(r->files[0].server_export);
  EXPECT_TRUE(r->files[1].server_export);
  EXPECT_NE(r->files[1].server_export_reason.find("12 rows, each BSSID once, 100% with an unknown channel"),
            std::string::npos)
      << r->files[1].server_export_reason;
  EXPECT_NE(r->files[1].server_export_reason.find("FirstSeen over"), std::string::npos);
  EXPECT_FALSE(r->files[2].server_export);  // every BSSID once too, but only 6 WiFi rows kept
  EXPECT_FALSE(r->files[3].server_export);  // channel unknown on half the rows, but BSSIDs repeat
  EXPECT_TRUE(r->files[3].server_export_reason.empty());
  // The rows are read all the same: a flagged file is not refused.
  EXPECT_EQ(
      std::count_if(r->samples.begin(), r->samples.end(), [](const Sample& s) { return s.file_index == 1; }),
      12);

  const std::string header =
      "WigleWifi-1.6,appRelease=2.70\n"
      "MAC,SSID,AuthMode,FirstSeen,Channel,Frequency,RSSI,CurrentLatitude,CurrentLongitude,AltitudeMeters,"
      "AccuracyMeters,Type\n";
  // n rows, each BSSID once; FirstSeen on one day, or one a month when `months`.
  auto rows = [&](int n, const char* channel, const char* frequency, bool months) {
    std::string text = header;
    for (int i = 0; i < n; ++i) {
      char line[200];
      std::snprintf(
          line, sizeof line,
          "40:00:00:00:00:%02x,Net%d,[ESS],2023-%02d-01 10:00:%02d,%s,%s,-60,38.98%02d,-76.94,0,4,WIFI\n", i,
          i, months ? 1 + i % 12 : 1, i, channel, frequency, i);
      text += line;
    }
    return text;
  };
  // Channels known and times within a day: each BSSID once is not enough on its own.
  auto known = read_survey_bytes("known.csv", rows(12, "6", "2437", false));
  ASSERT_TRUE(known.ok());
  EXPECT_FALSE(known->files[0].server_export);
  // Unknown channels alone (times within a day) are enough once every BSSID appears once.
  auto unknown = read_survey_bytes("unknown.csv", rows(12, "-1", "", false));
  ASSERT_TRUE(unknown.ok());
  EXPECT_TRUE(unknown->files[0].server_export);
  EXPECT_EQ(unknown->files[0].server_export_reason.find("FirstSeen"), std::string::npos);
  // Known channels but FirstSeen over eleven months is enough too.
  auto spread = read_survey_bytes("spread.csv", rows(12, "6", "2437", true));
  ASSERT_TRUE(spread.ok());
  EXPECT_TRUE(spread->files[0].server_export);
  EXPECT_NE(spread->files[0].server_export_reason.find("FirstSeen over 334 days"), std::string::npos)
      << spread->files[0].server_export_reason;
  // Nine rows are too few to tell.
  auto small = read_survey_bytes("small.csv", rows(9, "-1", "", false));
  ASSERT_TRUE(small.ok());
  EXPECT_FALSE(small->files[0].server_export);
  // format_summary names the file and says it is not a walk.
  const std::string summary = format_summary(unknown.value());
  EXPECT_NE(summary.find("unknown.csv looks like a WiGLE server export"), std::string::npos) << summary;
  EXPECT_NE(summary.find("not a walk"), std::string::npos) << summary;
  EXPECT_EQ(format_summary(known.value()).find("server export"), std::string::npos);
}

// A hidden SSID counts as one network per BSSID in the summary, as group_networks counts it.
TEST(WigleReader, SummaryCountsHiddenNetworksPerBssid) {
  auto r = read_surveys({data("wigle_server_export.csv")});
  ASSERT_TRUE(r.ok());
  const std::string summary = format_summary(r.value());
  EXPECT_NE(summary.find("networks (ssid+channel): 8 (3 of them hidden SSIDs"), std::string::npos) << summary;
}
