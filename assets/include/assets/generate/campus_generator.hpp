/// @brief Deterministic synthetic campus: buildings .glb, map PNG, trees CSV, tree model, manifest.
#pragma once

#include <cstdint>
#include <filesystem>

#include "assets/geo/enu_frame.hpp"
#include "assets/survey/simulate.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// Version of the generator's output. The default campus is cached under a folder named with it,
/// so bump it whenever the output for the same options changes; the test
/// DefaultCampus.FingerprintMatchesVersion fails until kDefaultCampusFingerprint is updated with it.
inline constexpr int kCampusGeneratorVersion = 4;
/// FNV-1a 64 of the default campus's files (scene.json, buildings.glb, tree.glb, map.png,
/// trees.csv, then the survey's session CSV files in name order) for default_campus_options() and
/// kCampusGeneratorVersion.
inline constexpr std::uint64_t kDefaultCampusFingerprint = 3637532242344132867ull;

struct CampusOptions {
  std::uint64_t seed = 1;
  GeoPoint origin{38.9869, -76.9426, 0.0};  ///< College Park, MD
  double size_m = 1000.0;                   ///< square side, centred on the origin
  int map_pixels = 2048;                    ///< map image side in pixels
  int building_count = 60;                  ///< 40–80 is plausible
  int tree_count = 2000;
  /// Also simulate a survey of the campus (survey/: six WiGLE 1.6 sessions, two receivers, seed
  /// `seed`, see survey/simulate.hpp) and name it in the manifest's `survey` block with
  /// `layers: wifi.layers`, so the app bakes the layers with the user pipeline on first run.
  bool survey = false;
  /// With `survey`: simulate realistic_campus_survey(seed) instead, and bake it at
  /// kRealisticSurveyCellM (the manifest's survey block says so).
  bool realistic_survey = false;
};

/// The options of the bundled default campus: defaults, with the simulated survey.
CampusOptions default_campus_options();

/// A survey like a real campus's, for `generate-campus --survey --realistic-survey`:
/// SimulationOptions::realistic()'s phones (two, a few dB apart, walking together; a scan every
/// 3 s that misses weak APs; WiGLE-like logging, so the bake's automatic held readings apply) on
/// a denser deployment: an indoor AP per 3 000 m² of floor, outdoor APs (40 % of the indoor
/// count) at path vertices and entrance APs over 30 % of the footprints, three radios each
/// (eduroam 2.4 + 5 GHz, UMD-Guest 2.4 GHz): 719 BSSIDs on the seed-1 campus. Eight routes of
/// 15 min, each walked by both phones (16 files, about 26 000 rows), and truth.wfl at 8 m (most
/// of the ~30 s it takes; write_truth = false drops it).
/// Not the default campus's survey yet: on its layers the walkthrough's first frame takes ~10×
/// longer than on today's default ones, for a reason still open (measured in docs/SURVEY.md).
SimulationOptions realistic_campus_survey(std::uint64_t seed);

/// The bake cell of a realistic survey's scene block, metres: a 251² grid over 1 km², so its 16
/// networks bake in seconds (2 m cells would be 501², about 3× longer).
inline constexpr double kRealisticSurveyCellM = 4.0;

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
/// The campus of `options` as survey geometry: every building part's rectangle as a footprint
/// (so walls between parts count as interior walls), the roads' and paths' centre lines split at
/// every crossing and T junction as the walk graph, and the campus square as the survey area.
/// Deterministic for the options; matches the buildings generate_campus writes.
Result<SurveyCampus> generated_survey_campus(const CampusOptions& options);

Result<CampusSummary> generate_campus(const std::filesystem::path& out_dir, const CampusOptions& options);

}  // namespace wifixr::assets
