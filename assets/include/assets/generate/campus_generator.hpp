/// @brief Deterministic synthetic campus: buildings .glb, map PNG, trees CSV, tree model, manifest.
#pragma once

#include <cstdint>
#include <filesystem>

#include "assets/geo/enu_frame.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// Version of the generator's output. The default campus is cached under a folder named with it,
/// so bump it whenever the output for the same options changes; the test
/// DefaultCampus.FingerprintMatchesVersion fails until kDefaultCampusFingerprint is updated with it.
inline constexpr int kCampusGeneratorVersion = 2;
/// FNV-1a 64 of the default campus's files (scene.json, buildings.glb, tree.glb, map.png,
/// trees.csv, concatenated in that order) for kCampusGeneratorVersion.
inline constexpr std::uint64_t kDefaultCampusFingerprint = 6459429814175468608ull;

struct CampusOptions {
  std::uint64_t seed = 1;
  GeoPoint origin{38.9869, -76.9426, 0.0};  ///< College Park, MD
  double size_m = 1000.0;                    ///< square side, centred on the origin
  int map_pixels = 2048;                     ///< map image side in pixels
  int building_count = 60;                   ///< 40–80 is plausible
  int tree_count = 2000;
};

/// Summary of what was generated (for the CLI and tests).
struct CampusSummary {
  int buildings = 0;
  int trees = 0;
  std::filesystem::path manifest;
};

/// Writes `out_dir/{scene.json, buildings.glb, map.png, trees.csv, tree.glb}`. The same seed and
/// options give byte-identical files. Footprints: rectangles, L, U and courtyard blocks that do
/// not overlap each other or the roads; heights 8–40 m; trees along paths and on lawns, never
/// inside buildings. Every file is written atomically.
Result<CampusSummary> generate_campus(const std::filesystem::path& out_dir, const CampusOptions& options);

}  // namespace wifixr::assets
