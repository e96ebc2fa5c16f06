// @brief Every reader survives truncated and corrupted input: it returns features or an Error
// with a message, never crashes (run under ASan/UBSan with the other unit tests).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "assets/import/cityjson.hpp"
#include "assets/import/footprints.hpp"

using namespace wifixr::assets;

namespace {

std::string read(const std::string& name) {
  std::ifstream in(std::filesystem::path(WIFIXR_SOURCE_DIR) / "tests/import/data" / name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const char* kOsm = R"(<?xml version="1.0"?>
<osm version="0.6"><node id="1" lat="38.98" lon="-76.94"/><node id="2" lat="38.981" lon="-76.94"/>
<node id="3" lat="38.981" lon="-76.941"/><way id="9"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="1"/>
<tag k="building" v="yes"/><tag k="name" v="A &amp; B &#x263A;"/></way>
<relation id="5"><member type="way" ref="9" role="outer"/><tag k="type" v="multipolygon"/></relation></osm>)";

/// Calls `parse` on every prefix (in steps) and on copies with bytes overwritten.
template <typename Parse>
void torture(const std::string& text, Parse parse) {
  std::uint64_t state = 12345;
  auto next = [&] { return state = state * 6364136223846793005ull + 1442695040888963407ull; };
  const std::size_t step = std::max<std::size_t>(1, text.size() / 300);
  for (std::size_t n = 0; n <= text.size(); n += step) parse(text.substr(0, n));
  const char junk[] = {'"', '[', ']', '{', '}', ',', '<', '>', '/', '&', '9', '-', 'e', '\0', '\n'};
  for (int k = 0; k < 400; ++k) {
    std::string t = text;
    for (int j = 0; j < 3; ++j) t[std::size_t(next() >> 33) % t.size()] = junk[(next() >> 33) % sizeof junk];
    parse(t);
  }
}

}  // namespace

TEST(Robustness, GeoJsonReaderNeverCrashes) {
  std::size_t errors = 0;
  torture(read("small_campus.geojson"), [&](const std::string& t) {
    auto r = parse_geojson("x.geojson", t);
    if (!r.ok()) {
      EXPECT_FALSE(r.error().message().empty());
      ++errors;
    }
  });
  EXPECT_GT(errors, 0u);  // truncations must have been caught, not read as empty collections
}

TEST(Robustness, OsmReaderNeverCrashes) {
  std::size_t errors = 0;
  torture(kOsm, [&](const std::string& t) {
    auto r = parse_osm_xml("x.osm", t);
    if (!r.ok()) {
      EXPECT_NE(r.error().message().find("x.osm"), std::string::npos);
      ++errors;
    }
  });
  EXPECT_GT(errors, 0u);
}

TEST(Robustness, CityJsonReaderNeverCrashes) {
  std::size_t errors = 0;
  torture(read("rd_new.city.json"), [&](const std::string& t) {
    auto r = parse_cityjson("x.city.json", t, Crs::parse("EPSG:32631").value());
    if (!r.ok()) ++errors;
  });
  EXPECT_GT(errors, 0u);
}
