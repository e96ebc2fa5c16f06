/// @brief GeoTIFF export of baked layers for GIS tools (QGIS, GDAL): one float32 file per layer.
///
/// Each file is a single-band float32 GeoTIFF in EPSG:4326 (WGS84 lat/lon, pixel-is-area),
/// north-up, with GDAL_NODATA set. The ENU layer is resampled (bilinear) onto a uniform
/// lat/lon raster covering the layer's geographic bounds, with pixels of about cell_m on a side
/// at the origin. Pixels outside the ENU grid, or (with `mask`) farther than mask_distance_m
/// from any sample, are nodata. Written with libtiff + libgeotiff, to a temporary file renamed
/// into place.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assets/bake/layers.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct GeoTiffOptions {
  bool mask = true;  ///< nodata beyond the layers' mask distance
  float nodata = -9999.0f;
};

/// Writes layer `layer` of `layers` to `path`.
Status write_layer_geotiff(const std::filesystem::path& path, const BakedLayers& layers, std::size_t layer,
                           const GeoTiffOptions& options = {});

/// Writes every layer into `dir` as `<index>_<sanitised key>.tif`; returns the paths written.
Result<std::vector<std::filesystem::path>> write_geotiffs(const std::filesystem::path& dir,
                                                          const BakedLayers& layers,
                                                          const GeoTiffOptions& options = {});

/// A file-name-safe form of a network key: [A-Za-z0-9._-] kept, everything else '_'.
std::string sanitise_file_name(const std::string& key);

}  // namespace wifixr::assets
