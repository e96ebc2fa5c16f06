/// @brief Baked signal layers (one dBm grid per network plus its confidence) and their file.
///
/// The file format (`.wfl`, little-endian, versioned, CRC-32 checked) is specified in
/// docs/LAYERS_FORMAT.md. The renderer reads it with read_layers(); the bake and the survey
/// simulator write it with write_layers() (atomically: a temporary file renamed into place).
///
/// Layout in memory: values and distances are float32, layer-major, each layer row-major over
/// the GridSpec (index l·nx·ny + j·nx + i; row j = 0 is the southern edge, see bake/grid.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "assets/bake/grid.hpp"
#include "assets/geo/enu_frame.hpp"
#include "assets/survey/sample.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// What one layer shows and how it was made.
struct LayerInfo {
  std::string key;            ///< network key, unique in the file ("eduroam/ch6")
  std::string ssid;           ///< raw bytes (may be empty: hidden network)
  std::vector<Bssid> bssids;  ///< access points whose readings made the layer
  Band band = Band::kUnknown;
  int channel = 0;
  Security security = Security::kUnknown;
  std::uint64_t sample_count = 0;
  float min_dbm = 0.0f;  ///< smallest value over nodes within mask_distance_m of data
  float max_dbm = 0.0f;  ///< largest value over those nodes
  std::string method;  ///< "bssid-kriging", "scan-kriging", "grid-thin-plate", "exact-v4", "exact-v4-trend",
                       ///< "ground-truth"
  double smoothing_m2 = 0.0;  ///< λ used (m²)
};

struct BakedLayers {
  GeoPoint origin;  ///< ENU frame origin (the scene manifest's origin)
  GridSpec grid;    ///< node positions in that ENU frame
  /// Geographic bounds of the node rectangle's corners (WGS84 degrees; informational, the
  /// ENU grid is authoritative: a uniform ENU grid is not exactly uniform in lat/lon).
  double south_deg = 0.0, west_deg = 0.0, north_deg = 0.0, east_deg = 0.0;
  double mask_distance_m = 0.0;   ///< suggested mask: nodes farther than this from data are uncertain
  float clamp_min_dbm = -120.0f;  ///< every value lies in [clamp_min_dbm, clamp_max_dbm]
  float clamp_max_dbm = 0.0f;
  std::vector<LayerInfo> layers;
  std::vector<float> values_dbm;  ///< layers × ny × nx
  /// Same shape: distance to the nearest sample, or (scan-kriging) the equivalent distance of the
  /// estimate's variance (docs/LAYERS_FORMAT.md); the confidence layer either way.
  std::vector<float> distance_m;

  [[nodiscard]] std::size_t layer_size() const { return grid.count(); }
  [[nodiscard]] const float* values(std::size_t layer) const {
    return values_dbm.data() + layer * layer_size();
  }
  [[nodiscard]] const float* distances(std::size_t layer) const {
    return distance_m.data() + layer * layer_size();
  }
};

/// Fills south/west/north/east from origin and grid.
void set_geographic_bounds(BakedLayers& layers);

/// Writes atomically. Fails (writing nothing) when the arrays do not match the grid and layer
/// count, or when the file cannot be written.
Status write_layers(const std::filesystem::path& path, const BakedLayers& layers);

/// Reads and validates: magic, version, sizes, offsets, CRC-32. A truncated, corrupted or
/// foreign file gives an Error naming the file and what is wrong.
Result<BakedLayers> read_layers(const std::filesystem::path& path);

/// Ok when layers baked in the ENU frame at `L.origin` can be drawn in a scene whose frame is at
/// `scene_origin`: the two origins at most 1 m apart on the ground (a layers file stamped for
/// another campus once rendered over this one byte for byte). Else "<where>: layers baked for
/// origin LAT, LON, N km from the scene's origin LAT, LON; re-bake them for this scene".
/// Heights are not compared (the bake's frame is horizontal: only x, y are used).
Status check_layers_origin(const BakedLayers& L, const GeoPoint& scene_origin, const std::string& where);

/// The same, from bytes already in memory (e.g. a memory-mapped file).
Result<BakedLayers> parse_layers(const std::string& name, std::span<const std::byte> bytes);

/// A read-only memory mapping of a layers file: validated like read_layers (the CRC pass reads
/// every page once) but the float blocks are not copied. Move-only; unmaps on destruction.
/// `info()` holds the header and metadata with empty arrays; values()/distances() point into
/// the mapping (64-byte aligned, layout as BakedLayers::values_dbm / distance_m).
class MappedLayers {
 public:
  MappedLayers() = default;
  ~MappedLayers();
  MappedLayers(MappedLayers&&) noexcept;
  MappedLayers& operator=(MappedLayers&&) noexcept;
  MappedLayers(const MappedLayers&) = delete;
  MappedLayers& operator=(const MappedLayers&) = delete;

  [[nodiscard]] const BakedLayers& info() const { return info_; }
  /// All layers' values: layer_count × ny × nx floats, dBm.
  [[nodiscard]] const float* values() const { return values_; }
  /// All layers' distances to the nearest sample, metres (same shape).
  [[nodiscard]] const float* distances() const { return distances_; }

 private:
  friend Result<MappedLayers> map_layers(const std::filesystem::path& path);
  BakedLayers info_;
  void* base_ = nullptr;
  std::size_t size_ = 0;
  const float* values_ = nullptr;
  const float* distances_ = nullptr;
};

/// Maps and validates `path` (same checks and messages as read_layers).
Result<MappedLayers> map_layers(const std::filesystem::path& path);

/// CRC-32 (IEEE 802.3, reflected, as zlib's crc32) of `bytes`, continuing from `crc`.
std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc = 0);

}  // namespace wifixr::assets
