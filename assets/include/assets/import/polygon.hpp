/// @brief Planar polygons with holes: cleaning/validation, ear-clipping triangulation, extrusion.
///
/// Coordinates are metres in a plane (ENU x east, y north for footprints). A polygon is one outer
/// ring plus zero or more holes (courtyards); rings are open (the closing vertex is not repeated).
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "assets/scene/mesh.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

using Ring2 = std::vector<glm::dvec2>;

struct Polygon2 {
  Ring2 outer;
  std::vector<Ring2> holes;
  /// Vertices of all rings: outer first, then each hole in order (triangle indices refer to this).
  [[nodiscard]] std::size_t vertex_count() const;
};

/// Signed area in m² (positive when counter-clockwise).
double signed_area(const Ring2& ring);

/// Outline simplification tolerance, metres: clean_polygon() drops a vertex only when every
/// vertex it stands for lies within this distance of the simplified outline (Douglas–Peucker).
inline constexpr double kSimplifyToleranceM = 1e-3;

/// Makes a polygon ready for triangulate()/extrude_polygon(): drops a repeated closing vertex,
/// vertices within 1 mm of their predecessor, needles and lines that double back, then
/// simplifies each ring by kSimplifyToleranceM (every original vertex within that distance of
/// the result; O(n log n) typical); orients the outer ring counter-clockwise and holes clockwise. Errors
/// (reason only, the caller adds the feature id): a ring with fewer than 3 distinct vertices or under
/// `min_area_m2` ("degenerate"), edges that cross or touch ("self-intersecting", naming the
/// rings and edges), a hole not inside the outer ring or inside another hole.
Result<Polygon2> clean_polygon(Polygon2 polygon, double min_area_m2 = 0.5);

/// Ear clipping with holes joined to the outer ring by bridge edges (the approach of mapbox's
/// earcut, written here). Input must come from clean_polygon. Returns counter-clockwise triangles
/// as indices into the polygon's vertices (see Polygon2): exactly vertex_count() + 2·holes − 2 of
/// them. Fails (reason only) when no ear can be found, which clean input should never cause.
Result<std::vector<std::uint32_t>> triangulate(const Polygon2& polygon);

/// Colours (linear RGB) of an extruded solid.
struct ExtrudeColors {
  glm::vec3 wall{0.62f, 0.58f, 0.52f};
  glm::vec3 roof{0.36f, 0.34f, 0.33f};
};

/// Appends the closed prism of a cleaned polygon between heights `base_m` < `top_m` (ENU z):
/// a flat roof (normal +z), a floor (normal −z) and one quad per ring edge (horizontal outward
/// normal), flat-shaded, counter-clockwise seen from outside. Watertight: every edge is shared by
/// exactly two triangles with opposite directions. Triangles added: 2·(V + 2H − 2) + 2·V for V
/// vertices and H holes. Fails only when triangulate() does.
Status extrude_polygon(Mesh& mesh, const Polygon2& polygon, double base_m, double top_m,
                       const ExtrudeColors& colors = {});

/// Appends one planar surface in 3-D (outer ring + holes, any orientation) triangulated in its own
/// plane; the normal follows the outer ring's winding (Newell's method), so a CityJSON surface
/// wound counter-clockwise seen from outside faces outward. Fails (reason only) on a degenerate
/// or self-intersecting surface.
Status append_planar_surface(Mesh& mesh, const std::vector<std::vector<glm::dvec3>>& rings, glm::vec3 color);

}  // namespace wifixr::assets
