// @brief Baked layers file: round trip, atomic write, and rejection of truncated/corrupt/foreign files.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "assets/bake/layers.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

BakedLayers example() {
  BakedLayers L;
  L.origin = {38.9869, -76.9426, 10.0};
  L.grid = {-20.0, -10.0, 2.0, 21, 11};
  L.mask_distance_m = 25.0;
  set_geographic_bounds(L);
  for (int l = 0; l < 2; ++l) {
    LayerInfo li;
    li.key = l == 0 ? "eduroam/ch6" : "<hidden> 00:11:22:33:44:55/ch11";
    li.ssid = l == 0 ? "edu\xff\xfe" : "";  // not UTF-8 on purpose
    li.bssids = {0x001122334455ull + static_cast<unsigned>(l), 0xa0b0c0d0e0f0ull};
    li.band = Band::k2g4;
    li.channel = l == 0 ? 6 : 11;
    li.security = Security::kWpa2;
    li.sample_count = 1234 + static_cast<unsigned>(l);
    li.min_dbm = -95.5f;
    li.max_dbm = -31.25f;
    li.method = "grid-thin-plate";
    li.smoothing_m2 = 30.0;
    L.layers.push_back(li);
  }
  for (std::size_t c = 0; c < 2 * L.grid.count(); ++c) {
    L.values_dbm.push_back(-90.0f + 0.01f * static_cast<float>(c));
    L.distance_m.push_back(0.5f * static_cast<float>(c % 97));
  }
  return L;
}

fs::path out(const char* name) {
  return fs::path(WIFIXR_TEST_OUTPUT_DIR) / name;
}

std::vector<char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spit(const fs::path& p, const std::vector<char>& b) {
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  o.write(b.data(), static_cast<std::streamsize>(b.size()));
}

}  // namespace

TEST(LayersFile, RoundTripKeepsEverything) {
  const BakedLayers a = example();
  const fs::path p = out("roundtrip.wfl");
  ASSERT_TRUE(write_layers(p, a).ok());
  auto r = read_layers(p);
  ASSERT_TRUE(r.ok()) << r.error().message();
  const BakedLayers& b = r.value();
  EXPECT_EQ(b.grid.nx, 21);
  EXPECT_EQ(b.grid.ny, 11);
  EXPECT_DOUBLE_EQ(b.grid.x0_m, -20.0);
  EXPECT_DOUBLE_EQ(b.grid.cell_m, 2.0);
  EXPECT_DOUBLE_EQ(b.origin.lat_deg, 38.9869);
  EXPECT_DOUBLE_EQ(b.origin.height_m, 10.0);
  EXPECT_DOUBLE_EQ(b.south_deg, a.south_deg);
  EXPECT_DOUBLE_EQ(b.east_deg, a.east_deg);
  EXPECT_LT(b.south_deg, 38.9869);
  EXPECT_GT(b.north_deg, 38.9869);
  EXPECT_DOUBLE_EQ(b.mask_distance_m, 25.0);
  ASSERT_EQ(b.layers.size(), 2u);
  EXPECT_EQ(b.layers[0].key, "eduroam/ch6");
  EXPECT_EQ(b.layers[0].ssid, "edu\xff\xfe");
  EXPECT_EQ(b.layers[1].ssid, "");
  EXPECT_EQ(b.layers[1].bssids, a.layers[1].bssids);
  EXPECT_EQ(b.layers[1].channel, 11);
  EXPECT_EQ(b.layers[0].band, Band::k2g4);
  EXPECT_EQ(b.layers[0].security, Security::kWpa2);
  EXPECT_EQ(b.layers[1].sample_count, 1235u);
  EXPECT_FLOAT_EQ(b.layers[0].max_dbm, -31.25f);
  EXPECT_EQ(b.layers[0].method, "grid-thin-plate");
  EXPECT_EQ(b.values_dbm, a.values_dbm);
  EXPECT_EQ(b.distance_m, a.distance_m);
  EXPECT_FLOAT_EQ(b.values(1)[0], a.values_dbm[a.grid.count()]);
  // Atomic write leaves no temporary file behind.
  for (const auto& e : fs::directory_iterator(p.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("roundtrip.wfl.tmp"), std::string::npos);
  }
}

TEST(LayersFile, MemoryMappedReadSeesTheSameData) {
  const BakedLayers a = example();
  const fs::path p = out("mapped.wfl");
  ASSERT_TRUE(write_layers(p, a).ok());
  auto m = map_layers(p);
  ASSERT_TRUE(m.ok()) << m.error().message();
  MappedLayers moved = std::move(m.value());
  EXPECT_EQ(moved.info().layers.size(), 2u);
  EXPECT_EQ(moved.info().layers[1].key, a.layers[1].key);
  EXPECT_TRUE(moved.info().values_dbm.empty());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(moved.values()) % 64, 0u);
  for (std::size_t c = 0; c < a.values_dbm.size(); ++c) {
    ASSERT_EQ(moved.values()[c], a.values_dbm[c]);
    ASSERT_EQ(moved.distances()[c], a.distance_m[c]);
  }
  auto v = slurp(p);
  v.resize(v.size() - 1);
  spit(p, v);
  auto bad = map_layers(p);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("truncated"), std::string::npos);
}

TEST(LayersFile, TruncatedCorruptedAndForeignFilesAreRejected) {
  const fs::path p = out("damaged.wfl");
  ASSERT_TRUE(write_layers(p, example()).ok());
  const auto good = slurp(p);

  auto expect_error = [&](const std::vector<char>& bytes, const char* needle) {
    spit(p, bytes);
    auto r = read_layers(p);
    ASSERT_FALSE(r.ok()) << needle;
    EXPECT_NE(r.error().message().find(needle), std::string::npos) << r.error().message();
    EXPECT_NE(r.error().message().find("damaged.wfl"), std::string::npos);
  };
  expect_error(std::vector<char>(good.begin(), good.begin() + static_cast<long>(good.size() / 2)),
               "truncated");
  expect_error(std::vector<char>(good.begin(), good.begin() + 100), "truncated");
  expect_error({}, "not a wifixr layers file");
  auto flipped = good;
  flipped[flipped.size() - 7] ^= 0x10;  // one bit in the distance data
  expect_error(flipped, "CRC-32 mismatch");
  auto meta = good;
  meta[200] ^= 0x01;
  expect_error(meta, "CRC-32 mismatch");
  auto version = good;
  version[8] = 9;
  expect_error(version, "unsupported layers file version 9");
  auto longer = good;
  longer.push_back('x');
  expect_error(longer, "trailing data");
  std::vector<char> text = {'W', 'i', 'g', 'l', 'e'};
  expect_error(text, "not a wifixr layers file");
  EXPECT_FALSE(read_layers(out("no_such_file.wfl")).ok());
}

// Issue 22 (messages): a metadata field of the wrong type surfaced as nlohmann's raw
// "[json.exception.type_error.302] ..." naming neither the layer nor the field.
TEST(LayersFile, MetadataTypeErrorNamesTheLayerAndField) {
  const fs::path p = out("typed.wfl");
  ASSERT_TRUE(write_layers(p, example()).ok());
  auto bytes = slurp(p);
  const std::string text(bytes.begin(), bytes.end());
  const auto at = text.find("\"method\":\"");
  ASSERT_NE(at, std::string::npos);
  // The method string becomes a number of the same length: valid JSON, wrong type.
  const std::size_t value = at + 9;  // the opening quote of the method string
  const std::size_t close = text.find('"', value + 1);
  ASSERT_NE(close, std::string::npos);
  for (std::size_t k = value; k <= close; ++k) bytes[k] = k == value ? '1' : ' ';
  // Re-stamp the CRC (computed over the file with the CRC field as four zero bytes).
  const char zero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crc32(std::as_bytes(std::span(bytes.data(), 184)));
  crc = crc32(std::as_bytes(std::span(zero, 4)), crc);
  crc = crc32(std::as_bytes(std::span(bytes.data() + 188, bytes.size() - 188)), crc);
  std::memcpy(bytes.data() + 184, &crc, 4);
  spit(p, bytes);
  auto r = read_layers(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("typed.wfl: metadata: layer 0: field 'method' has the wrong type"),
            std::string::npos)
      << r.error().message();
  EXPECT_EQ(r.error().message().find("json.exception"), std::string::npos) << r.error().message();
}

TEST(LayersFile, InconsistentInputIsNotWrittenAndOldFileSurvives) {
  const fs::path p = out("keep.wfl");
  ASSERT_TRUE(write_layers(p, example()).ok());
  const auto before = slurp(p);
  BakedLayers bad = example();
  bad.values_dbm.pop_back();
  EXPECT_FALSE(write_layers(p, bad).ok());
  BakedLayers none = example();
  none.layers.clear();
  EXPECT_FALSE(write_layers(p, none).ok());
  EXPECT_EQ(slurp(p), before);
}

TEST(LayersFile, Crc32MatchesTheStandardCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(std::as_bytes(std::span(s, 9))), 0xCBF43926u);
}
