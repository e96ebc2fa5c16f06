/// @brief CityJSON 1.0 / 1.1 city models: Building and BuildingPart geometry → ENU triangles.
///
/// For each Building/BuildingPart the geometry with the highest LoD is used (Solid, MultiSolid,
/// CompositeSolid, MultiSurface or CompositeSurface); each surface (outer ring + holes) is
/// triangulated in its own plane. Vertices are integers × transform.scale + transform.translate
/// (CityJSON 1.1, optional in 1.0) in the file's CRS (metadata.referenceSystem, see crs.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/import/crs.hpp"
#include "assets/import/footprints.hpp"
#include "assets/scene/mesh.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// One surface: rings of vertex indices, [0] outer (counter-clockwise seen from outside), rest holes.
using CitySurface = std::vector<std::vector<std::uint32_t>>;

struct CityBuilding {
  std::string id;
  bool part = false;  ///< BuildingPart
  std::string lod;    ///< of the geometry used, as written ("2", "1.2")
  std::vector<CitySurface> surfaces;
};

/// A parsed model: real-world vertices in the file's CRS, and the buildings that use them.
struct CityJsonModel {
  Crs crs = Crs::wgs84();
  std::vector<glm::dvec3> vertices;  ///< CRS units, transform applied
  std::vector<CityBuilding> buildings;
  std::vector<Skipped> skipped;  ///< other object types, missing vertices, no geometry
  std::size_t objects_read = 0;
};

/// Reads the file. Errors for the whole file: not JSON (line/column), not CityJSON, an
/// unsupported or missing CRS (unless `crs_override` is given), a malformed `transform`.
/// Per-object problems (an index past the end of `vertices`, a bad vertex, no usable geometry)
/// skip that object with its id and the rest is kept.
Result<CityJsonModel> read_cityjson(const std::filesystem::path& path, std::optional<Crs> crs_override = {});
Result<CityJsonModel> parse_cityjson(const std::string& name, const std::string& text,
                                     std::optional<Crs> crs_override = {});

/// Lowest z (CRS units) over the vertices the buildings use; NaN when there are none.
double lowest_building_z(const CityJsonModel& model);

struct CityMeshStats {
  std::size_t buildings = 0, parts = 0, surfaces = 0, triangles = 0;
};

/// Appends every building's surfaces to `mesh` in the ENU frame: a vertex (x, y, z) goes to
/// frame.to_enu(geodetic(x, y) at height origin + (z − ground_z)), so `ground_z` lands on the
/// scene's ground plane. Surfaces that cannot be triangulated are skipped into `skipped` (with
/// the object id and surface number); the rest of the object is kept.
CityMeshStats append_cityjson_mesh(const CityJsonModel& model, const EnuFrame& frame, double ground_z,
                                   const std::string& name, Mesh& mesh, std::vector<Skipped>& skipped);

}  // namespace wifixr::assets
