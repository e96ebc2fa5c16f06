/// @brief Where a campus map image lies (world files), and a map drawn from building roofs when
/// the user has no image.
#pragma once

#include <filesystem>
#include <glm/vec2.hpp>

#include "assets/geo/enu_frame.hpp"
#include "assets/import/crs.hpp"
#include "assets/scene/manifest.hpp"
#include "assets/scene/map_image.hpp"
#include "assets/scene/mesh.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// A map placement from a world file (.pgw/.jgw/.wld: six lines A, D, B, E, C, F — pixel size
/// x, two rotation terms, pixel size y (negative), centre of the top-left pixel) for an image of
/// `width` × `height` pixels in `crs`. Rotated world files (D or B ≠ 0) are rejected. For a
/// projected CRS the image's corners are converted and the lat/lon box around them used;
/// `corner_error_m` says how far (metres) a true corner lies from that box's corner (the grid
/// convergence the north-up map quad cannot show).
struct WorldFilePlacement {
  GeoBounds bounds;
  double corner_error_m = 0.0;
};
Result<WorldFilePlacement> read_world_file(const std::filesystem::path& path, std::uint32_t width,
                                           std::uint32_t height, const Crs& crs);

/// An axis-aligned ENU rectangle (metres) on the ground.
struct EnuRect {
  glm::dvec2 min{0.0}, max{0.0};
};

/// The lat/lon box of an ENU rectangle (its edge midpoints converted).
GeoBounds geo_bounds_of(const EnuRect& rect, const EnuFrame& frame);

/// Draws a plan map of `rect` (row 0 = north), `long_side_px` pixels along its longer side: lawn,
/// with every upward-facing triangle of `buildings` (ENU) filled in the roof colour shaded by its
/// height, and a dark outline where a roof meets the ground or a roof of another height. Uses
/// the generated campus map's colours.
Rgba8Image render_roof_map(const Mesh& buildings, const EnuRect& rect, int long_side_px);

}  // namespace wifixr::assets
