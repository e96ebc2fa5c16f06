/// @brief Tree inventory CSV → tree instances in the ENU frame.
#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/scene/manifest.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// One tree, ready to instance the tree model: the model (unit height, base at its origin,
/// crown diameter 1 at unit scale) is scaled by (crown_m, crown_m, height_m), rotated by yaw
/// about +z, then moved to `base_enu_m`.
struct TreeInstance {
  glm::vec3 base_enu_m{0.0f};
  float height_m = 10.0f;
  float crown_m = 6.0f;
  float yaw_rad = 0.0f;  ///< counter-clockwise about +z (up), from east
};

/// A rejected CSV row: 1-based line number in the file and why.
struct RowError {
  std::size_t line = 0;
  std::string reason;
};

struct TreeInventory {
  std::vector<TreeInstance> trees;  ///< good rows, in file order
  std::vector<RowError> rejected;   ///< bad rows, in file order
  std::size_t rows_read = 0;        ///< data rows (excluding header and blank lines)
};

/// Parses the CSV: the first line is the header; columns are found by `columns` names (quoted
/// fields allowed). A missing required column is an Error for the whole file; a row with a
/// missing/non-numeric/out-of-range value (|lat| > 90, height ≤ 0, ...) is rejected with its line
/// number and kept out of `trees`. Never turns garbage into zeros.
Result<TreeInventory> load_trees_csv(const std::filesystem::path& path, const TreeColumns& columns,
                                     const EnuFrame& frame);

}  // namespace wifixr::assets
