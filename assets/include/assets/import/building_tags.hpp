/// @brief OpenStreetMap-style tag rules for buildings: which features are buildings, and their
/// height range. Shared by the GeoJSON and .osm importers (docs/IMPORT.md lists the rules).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace wifixr::assets {

struct HeightRules {
  double storey_m = 3.2;           ///< height of one `building:levels` storey
  double default_height_m = 10.0;  ///< when no height or levels tag is usable
};

/// The highest roof or base an import accepts, metres (the tallest building is 828 m): a tag of
/// 1e30 is a typo or garbage, not a building, and would wreck the scene's bounds and camera.
inline constexpr double kMaxBuildingHeightM = 1000.0;

enum class BuildingRole { kNone, kBuilding, kPart };

/// kBuilding when `building` is present and not "no"; kPart when `building:part` is (and
/// `building` is not); else kNone.
BuildingRole building_role(const std::map<std::string, std::string>& tags);

/// A length in metres from text such as "12", "12.5 m", "12m", "40 ft", "40'", "3 metres".
/// Returns nullopt for anything else (empty, other units, trailing garbage, not finite).
std::optional<double> parse_length_m(std::string_view text);

/// Heights above ground (ENU z) of a building's base and roof, and where they came from.
struct HeightRange {
  double base_m = 0.0;
  double top_m = 0.0;
  enum class Source { kHeight, kLevels, kDefault } source = Source::kDefault;
  std::string note;  ///< set when a tag was present but unusable (e.g. "height 'tall' ignored")
};

/// top: `height`, else `building:height` (with units), else `building:levels` × storey_m, else
/// default_height_m. base: `min_height`, else `building:min_level` × storey_m, else 0. Fails
/// (reason only) when base ≥ top or either is above kMaxBuildingHeightM.
Result<HeightRange> building_heights(const std::map<std::string, std::string>& tags,
                                     const HeightRules& rules);

}  // namespace wifixr::assets
