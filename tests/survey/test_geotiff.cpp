// @brief GeoTIFF export opens in GDAL (gdalinfo) with the right size, CRS, bounds and nodata.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "assets/export/geotiff.hpp"

namespace fs = std::filesystem;
using namespace wifixr::assets;

namespace {

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

BakedLayers layers() {
  BakedLayers L;
  L.origin = {38.9869, -76.9426, 0.0};
  L.grid = {-100.0, -60.0, 2.0, 101, 61};  // 200 m × 120 m
  L.mask_distance_m = 30.0;
  set_geographic_bounds(L);
  LayerInfo li;
  li.key = "eduroam/ch6";
  li.ssid = "eduroam";
  L.layers.push_back(li);
  for (int j = 0; j < L.grid.ny; ++j) {
    for (int i = 0; i < L.grid.nx; ++i) {
      L.values_dbm.push_back(-50.0f - 0.1f * static_cast<float>(i));
      L.distance_m.push_back(i < 50 ? 1.0f : 100.0f);  // east half far from data → nodata
    }
  }
  return L;
}

}  // namespace

TEST(GeoTiff, GdalinfoReadsSizeCrsBoundsAndNodata) {
  const BakedLayers L = layers();
  const fs::path dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "geotiff";
  fs::remove_all(dir);
  auto files = write_geotiffs(dir, L);
  ASSERT_TRUE(files.ok()) << files.error().message();
  ASSERT_EQ(files->size(), 1u);
  EXPECT_EQ(files->front().filename(), "00_eduroam_ch6.tif");

  const std::string text =
      run("GDAL_PAM_ENABLED=NO gdalinfo -json -stats '" + files->front().string() + "' 2>&1");
  auto info = nlohmann::json::parse(text, nullptr, false);
  ASSERT_FALSE(info.is_discarded()) << "gdalinfo output is not JSON (is gdal-bin installed?):\n" << text;
  // Size: about 200 m / 2 m by 120 m / 2 m pixels.
  const int w = info["size"][0].get<int>(), h = info["size"][1].get<int>();
  EXPECT_NEAR(w, 100, 2);
  EXPECT_NEAR(h, 60, 2);
  // CRS: EPSG:4326.
  const std::string wkt = info["coordinateSystem"]["wkt"].get<std::string>();
  EXPECT_NE(wkt.find("WGS 84"), std::string::npos) << wkt;
  EXPECT_NE(wkt.find("ID[\"EPSG\",4326]"), std::string::npos) << wkt;
  // Bounds: corners at the layer's geographic bounds (to within a pixel).
  const auto ul = info["cornerCoordinates"]["upperLeft"], lr = info["cornerCoordinates"]["lowerRight"];
  const double px_lon = (L.east_deg - L.west_deg) / 100.0, px_lat = (L.north_deg - L.south_deg) / 60.0;
  EXPECT_NEAR(ul[0].get<double>(), L.west_deg, 1e-6);  // gdalinfo prints 7 decimals
  EXPECT_NEAR(ul[1].get<double>(), L.north_deg, 1e-6);
  EXPECT_NEAR(lr[0].get<double>(), L.east_deg, 2 * px_lon);
  EXPECT_NEAR(lr[1].get<double>(), L.south_deg, 2 * px_lat);
  // Band: float32 with nodata; statistics only over valid (masked-in) pixels: −50 … −55 dBm.
  const auto band = info["bands"][0];
  EXPECT_EQ(band["type"].get<std::string>(), "Float32");
  EXPECT_DOUBLE_EQ(band["noDataValue"].get<double>(), -9999.0);
  EXPECT_NEAR(band["minimum"].get<double>(), -55.0, 0.3);
  EXPECT_NEAR(band["maximum"].get<double>(), -50.0, 0.3);
}

TEST(GeoTiff, FileNamesAreSanitised) {
  EXPECT_EQ(sanitise_file_name("Lab, Net \"B\"/ch9"), "Lab__Net__B__ch9");
  EXPECT_EQ(sanitise_file_name(""), "layer");
}
