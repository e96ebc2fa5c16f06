// @brief Private: the synthetic campus as 2-D plan data in ENU metres, shared by the generator parts.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "assets/scene/map_image.hpp"
#include "assets/scene/mesh.hpp"
#include "common/result.hpp"

namespace wifixr::assets::campus {

/// splitmix64: tiny, fast, and its output is fixed by its definition (unlike std distributions,
/// whose results differ between standard libraries), so a seed always gives the same campus.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [lo, hi] (modulo bias is negligible for the small ranges used here).
  int range(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

/// Axis-aligned rectangle in ENU metres (x east, y north), x0 < x1, y0 < y1.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] double width() const { return x1 - x0; }
  [[nodiscard]] double depth() const { return y1 - y0; }
  [[nodiscard]] Rect grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
  [[nodiscard]] bool overlaps(const Rect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  [[nodiscard]] bool contains(const Rect& o) const {
    return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1;
  }
  [[nodiscard]] bool contains(glm::dvec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  /// Distance from p to the rectangle (0 inside).
  [[nodiscard]] double distance(glm::dvec2 p) const;
};

/// One box of a building footprint; a building is the union of its parts, each cell of the union
/// taking the tallest covering part's height.
struct BuildingPart {
  Rect rect;
  double height_m = 10.0;
};

enum class FootprintKind { kRectangle, kL, kU, kCourtyard };

struct Building {
  FootprintKind kind = FootprintKind::kRectangle;
  std::vector<BuildingPart> parts;
  Rect bbox;
  glm::vec3 wall_rgb{0.5f};  ///< linear RGB
  glm::vec3 roof_rgb{0.3f};  ///< linear RGB
  [[nodiscard]] double max_height_m() const;
  /// True when p lies on the building's footprint (inside some part).
  [[nodiscard]] bool covers(glm::dvec2 p) const;
  /// Distance from p to the footprint (0 on it).
  [[nodiscard]] double distance(glm::dvec2 p) const;
};

/// A straight strip (road or footpath) along a centre line.
struct Strip {
  glm::dvec2 a{0.0}, b{0.0};
  double width_m = 4.0;
};

struct ParkingLot {
  Rect rect;
  bool rows_along_x = true;  ///< stall rows run east–west
};

struct Plaza {
  glm::dvec2 centre{0.0};
  double radius_m = 10.0;
};

struct Tree {
  glm::dvec2 pos{0.0};
  double height_m = 10.0;
  double crown_m = 6.0;
  double rotation_deg = 0.0;
  std::string species;
};

/// Ground classes of the plan (the map's legend).
enum class Ground : std::uint8_t { kLawn, kRoad, kPath, kParking, kField, kTrack, kBuilding };

struct Layout {
  double half_m = 500.0;  ///< campus spans [−half, half] in x and y
  std::vector<Strip> roads;
  double sidewalk_m = 2.5;
  std::vector<Strip> paths;
  std::vector<Plaza> plazas;
  std::vector<ParkingLot> lots;
  std::vector<Rect> fields;  ///< sports fields (a track around a pitch)
  std::vector<Building> buildings;
  std::vector<Tree> trees;

  /// True when every point within `clearance_m` of p is open lawn: off roads and sidewalks,
  /// paths, plazas, parking, sports fields and buildings. Exact geometry, no raster.
  [[nodiscard]] bool open_lawn(glm::dvec2 p, double clearance_m) const;
};

/// Distance from p to the segment a–b.
double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);

/// Ground-class raster over the campus square; row 0 is the north edge, pixel centres at
/// x = −half + (i + ½)·m_per_px, y = half − (j + ½)·m_per_px.
struct GroundRaster {
  int size = 0;
  double half_m = 500.0;
  double m_per_px = 1.0;
  std::vector<Ground> cells;
};

/// Roads, blocks, parking, fields, paths and buildings. Fails when the buildings do not fit.
Result<Layout> plan_campus(std::uint64_t seed, double size_m, int building_count);
/// Rasterises the ground classes at `pixels` × `pixels`.
GroundRaster rasterize(const Layout& layout, int pixels);
/// Places exactly `count` trees on open lawn along roads and paths and in groves, each trunk
/// 1.5 m clear of hard ground and each crown clear of buildings.
Status plant_trees(std::uint64_t seed, Layout& layout, int count);
/// The map image: the raster coloured, plus lane marks, parking stalls and roof shades.
Rgba8Image paint_map(const Layout& layout, const GroundRaster& ground);
/// All buildings as one mesh (flat normals, wall and roof colours), ENU metres.
Mesh building_mesh(const Layout& layout);
/// The instanced tree: trunk + crown, base at origin, unit height, unit crown diameter.
Mesh tree_model_mesh();

}  // namespace wifixr::assets::campus
