/// @brief A planner's requirement set (what "covered" means) and the area the metrics look at.
///
/// JSON file (every field optional; units are in the names and values must be plain numbers):
/// ```json
/// { "coverage_dbm": -67,          // primary coverage threshold, dBm in [-130, 0]
///   "noise_floor_dbm": -95,       // for SNR, dBm in [-130, 0]
///   "min_snr_db": 25,             // dB in [0, 100]; covered needs RSSI >= noise + SNR too
///   "contention_dbm": -85,        // an AP is "audible" for co-channel contention above this
///   "max_aps_per_channel": 2,     // design target: at most this many audible per channel
///   "max_confidence_distance_m": 30, // cells farther than this from a sample are untrusted
///   "region": "all" | "outdoors" | "indoors" | { "polygon": [[lat_deg, lon_deg], ...] } }
/// ```
#pragma once

#include <filesystem>
#include <glm/vec2.hpp>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace wifixr::assets {

enum class RegionKind { kAll, kOutdoors, kIndoors, kPolygon };

struct Requirements {
  double coverage_dbm = -67.0;
  double noise_floor_dbm = -95.0;
  double min_snr_db = 25.0;
  double contention_dbm = -85.0;
  int max_aps_per_channel = 2;
  double max_confidence_distance_m = 30.0;
  RegionKind region = RegionKind::kAll;
  std::vector<glm::dvec2> polygon_lat_lon_deg;  ///< kPolygon: (lat, lon) vertices, WGS84 degrees

  /// The RSSI a cell needs to count as covered: max(coverage_dbm, noise_floor_dbm + min_snr_db).
  [[nodiscard]] double covered_dbm() const {
    return coverage_dbm > noise_floor_dbm + min_snr_db ? coverage_dbm : noise_floor_dbm + min_snr_db;
  }
};

/// Parses a requirements file. Errors name the file and field, e.g. `r.json: coverage_dbm:
/// expected a number of dBm, got string "-67 dBm"` or `... value 67 out of range [-130, 0] dBm
/// (RSSI is negative: wrong units?)`. Unknown fields are errors (misspelt names are not ignored).
Result<Requirements> load_requirements(const std::filesystem::path& path);
/// The same from JSON text (`name` stands for the file in messages).
Result<Requirements> parse_requirements(const std::string& name, const std::string& json_text);

/// Requirements as JSON (the report records what it was judged against): as a value, or its
/// text indented by 2.
nlohmann::ordered_json requirements_json_object(const Requirements& r);
std::string requirements_json(const Requirements& r);

}  // namespace wifixr::assets
