// @brief GeoTIFF writer (libtiff + libgeotiff): EPSG:4326 float32 with GDAL_NODATA.
#include "assets/export/geotiff.hpp"

#include <geotiff/geo_normalize.h>
#include <geotiff/geotiff.h>
#include <geotiff/geovalues.h>
#include <geotiff/xtiffio.h>
#include <tiffio.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

#include "assets/bake/bake.hpp"
#include "common/atomic_file.hpp"

namespace wifixr::assets {

std::string sanitise_file_name(const std::string& key) {
  std::string out;
  for (unsigned char c : key) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    out += ok ? static_cast<char>(c) : '_';
  }
  return out.empty() ? "layer" : out;
}

Status write_layer_geotiff(const std::filesystem::path& path, const BakedLayers& L, std::size_t layer,
                           const GeoTiffOptions& opt) {
  const std::string where = path.string();
  if (layer >= L.layers.size()) return fail(where, "no such layer");
  const EnuFrame frame(L.origin);
  // Degrees per metre at the origin, from the ENU frame itself.
  const GeoPoint east = frame.to_geo({L.grid.cell_m, 0.0, 0.0}),
                 north = frame.to_geo({0.0, L.grid.cell_m, 0.0});
  const double dlon = east.lon_deg - L.origin.lon_deg, dlat = north.lat_deg - L.origin.lat_deg;
  if (!(dlon > 0) || !(dlat > 0)) return fail(where, "degenerate grid");
  const int width = std::max(1, static_cast<int>(std::ceil((L.east_deg - L.west_deg) / dlon)));
  const int height = std::max(1, static_cast<int>(std::ceil((L.north_deg - L.south_deg) / dlat)));
  const GridSpec& g = L.grid;
  const double x1 = g.x_m(g.nx - 1), y1 = g.y_m(g.ny - 1);
  const float* values = L.values(layer);
  const float* dist = L.distances(layer);

  // The same target rules as every other output (common/atomic_file.hpp).
  WIFIXR_TRY_ASSIGN(const std::filesystem::path target, resolve_output_file(path, "GeoTIFF"));
  std::vector<std::filesystem::path> created;
  if (target.has_parent_path()) {
    if (Status s = create_output_dirs(target.parent_path(), created); !s.ok()) return s;
  }
  std::filesystem::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  std::filesystem::remove(tmp, ec);  // a stale temp (or a link planted there) is never written through
  TIFF* tif = XTIFFOpen(tmp.c_str(), "w");
  if (!tif) {
    remove_created_dirs(created);
    return fail(where, "cannot create GeoTIFF");
  }
  auto abandon = [&](const std::string& why) {
    XTIFFClose(tif);
    std::filesystem::remove(tmp, ec);
    remove_created_dirs(created);
    return fail(where, why);
  };
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(width));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(height));
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 32);
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, 1);
  const std::string desc = "wifixr layer " + L.layers[layer].key + " (dBm)";
  TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, desc.c_str());
  char nodata[64];
  std::snprintf(nodata, sizeof nodata, "%g", static_cast<double>(opt.nodata));
  // libtiff defines GDAL's nodata tag number but does not register it: do so for this file.
  if (!TIFFFindField(tif, TIFFTAG_GDAL_NODATA, TIFF_ANY)) {
    static const TIFFFieldInfo kNodata[] = {
        {TIFFTAG_GDAL_NODATA, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("GDALNoDataValue")}};
    TIFFMergeFieldInfo(tif, kNodata, 1);
  }
  if (!TIFFSetField(tif, TIFFTAG_GDAL_NODATA, nodata)) return abandon("cannot set the nodata tag");
  double scale[3] = {dlon, dlat, 0.0};
  TIFFSetField(tif, TIFFTAG_GEOPIXELSCALE, 3, scale);
  double tie[6] = {0.0, 0.0, 0.0, L.west_deg, L.north_deg, 0.0};
  TIFFSetField(tif, TIFFTAG_GEOTIEPOINTS, 6, tie);
  GTIF* gt = GTIFNew(tif);
  if (!gt) return abandon("cannot create GeoTIFF keys");
  GTIFKeySet(gt, GTModelTypeGeoKey, TYPE_SHORT, 1, ModelTypeGeographic);
  GTIFKeySet(gt, GTRasterTypeGeoKey, TYPE_SHORT, 1, RasterPixelIsArea);
  GTIFKeySet(gt, GeographicTypeGeoKey, TYPE_SHORT, 1, GCS_WGS_84);
  GTIFKeySet(gt, GeogAngularUnitsGeoKey, TYPE_SHORT, 1, Angular_Degree);
  GTIFWriteKeys(gt);
  GTIFFree(gt);

  std::vector<float> row(static_cast<std::size_t>(width));
  for (int r = 0; r < height; ++r) {
    const double lat = L.north_deg - (r + 0.5) * dlat;
    for (int c = 0; c < width; ++c) {
      const double lon = L.west_deg + (c + 0.5) * dlon;
      const auto p = frame.to_enu({lat, lon, L.origin.height_m});
      float v = opt.nodata;
      if (p.x >= g.x0_m && p.x <= x1 && p.y >= g.y0_m && p.y <= y1) {
        const double d = sample_grid(g, dist, p.x, p.y);
        if (!opt.mask || L.mask_distance_m <= 0.0 || d <= L.mask_distance_m) {
          v = static_cast<float>(sample_grid(g, values, p.x, p.y));
        }
      }
      row[static_cast<std::size_t>(c)] = v;
    }
    if (TIFFWriteScanline(tif, row.data(), static_cast<std::uint32_t>(r), 0) < 0)
      return abandon("write failed");
  }
  XTIFFClose(tif);
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    remove_created_dirs(created);
    return fail(where, "cannot rename the temporary file into place: " + why);
  }
  return Ok{};
}

Result<std::vector<std::filesystem::path>> write_geotiffs(const std::filesystem::path& dir,
                                                          const BakedLayers& L, const GeoTiffOptions& opt) {
  std::vector<std::filesystem::path> out;
  for (std::size_t l = 0; l < L.layers.size(); ++l) {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "%02zu_", l);
    const auto p = dir / (prefix + sanitise_file_name(L.layers[l].key) + ".tif");
    WIFIXR_TRY(write_layer_geotiff(p, L, l, opt));
    out.push_back(p);
  }
  return out;
}

}  // namespace wifixr::assets
