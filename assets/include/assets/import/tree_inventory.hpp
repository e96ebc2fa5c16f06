/// @brief A tree inventory CSV as universities keep them: positions (lat/lon or projected x/y),
/// species, trunk diameter (DBH) and, rarely, height and crown diameter.
///
/// Missing heights are estimated from DBH with a documented allometric rule (docs/IMPORT.md):
///   height_m = 1.3 + 25 · (1 − exp(−0.04 · dbh_cm))^1.1      (Chapman–Richards form)
///   crown_m  = min(1.5 + 0.2 · dbh_cm, height_m)             (when the crown is missing)
/// and with neither DBH nor crown, crown_m = 0.6 · height_m (the scene manifest's rule).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/import/crs.hpp"
#include "assets/scene/trees.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

enum class DbhUnit { kCm, kMm, kM, kInch };

/// "cm", "mm", "m", "in"/"inch" → unit; anything else is an Error listing these.
Result<DbhUnit> parse_dbh_unit(const std::string& text);

/// Column names (header cells, exact match after trimming). Empty = not used.
struct TreeInventoryOptions {
  std::string lat = "lat", lon = "lon";  ///< used when both are in the header
  std::string x = "x", y = "y";          ///< else these, in `crs` (required then)
  std::optional<Crs> crs;
  std::string height = "height_m";  ///< optional column; empty cells fall back to DBH
  std::string crown = "crown_m";    ///< optional
  std::string dbh = "dbh";          ///< optional, in `dbh_unit`
  DbhUnit dbh_unit = DbhUnit::kCm;
  std::string species = "species";  ///< optional
};

struct ImportedTree {
  GeoPoint position;  ///< WGS84, height 0
  double height_m = 0.0;
  double crown_m = 0.0;
  std::string species;
  bool height_from_dbh = false;
  std::size_t line = 0;  ///< in the CSV
};

struct TreeInventoryImport {
  std::vector<ImportedTree> trees;
  std::vector<RowError> rejected;  ///< bad rows: line and reason
  std::size_t rows_read = 0;
  std::size_t heights_estimated = 0;
};

/// The allometric rules above (dbh in centimetres, > 0).
double height_from_dbh_m(double dbh_cm);
double crown_from_dbh_m(double dbh_cm, double height_m);

/// Reads the inventory. Whole-file Errors (naming file:line): empty file, no coordinate columns
/// (neither lat+lon nor x+y), x+y without a CRS, neither a height nor a DBH column. A row with a
/// missing or non-numeric coordinate, a non-positive height or DBH, or neither height nor DBH is
/// rejected with its line and reason; the rest are kept.
Result<TreeInventoryImport> read_tree_inventory(const std::filesystem::path& path,
                                                const TreeInventoryOptions& options);

}  // namespace wifixr::assets
