// @brief import_campus: read every source → origin → ENU meshes, trees, map → scene folder.
#include "assets/import/campus_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "assets/import/cityjson.hpp"
#include "assets/import/polygon.hpp"
#include "assets/scene/gltf_mesh.hpp"
#include "common/atomic_file.hpp"
#include "generate/campus_layout.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {
namespace {

/// Growing lat/lon box.
struct GeoBox {
  double lat0 = std::numeric_limits<double>::infinity(), lat1 = -std::numeric_limits<double>::infinity();
  double lon0 = std::numeric_limits<double>::infinity(), lon1 = -std::numeric_limits<double>::infinity();
  void add(double lat, double lon) {
    lat0 = std::min(lat0, lat);
    lat1 = std::max(lat1, lat);
    lon0 = std::min(lon0, lon);
    lon1 = std::max(lon1, lon);
  }
  [[nodiscard]] bool empty() const { return !(lat0 <= lat1); }
};

std::string skip_category(const std::string& reason) {
  if (reason.rfind("degenerate", 0) == 0) return "degenerate";
  if (reason.rfind("self-intersecting", 0) == 0) return "self-intersecting";
  return "invalid geometry";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Source {
  std::string name;
  FootprintSource data;
};

}  // namespace

Status check_import_options(const CampusImportOptions& o) {
  char buf[160];
  if (!(o.margin_m >= 0.0 && o.margin_m <= kMaxImportMarginM)) {
    std::snprintf(buf, sizeof buf, "must be 0..%.0f m, got %g", kMaxImportMarginM, o.margin_m);
    return fail("--margin-m", buf);
  }
  if (!(o.heights.storey_m > 0.0 && o.heights.storey_m <= 100.0)) {
    std::snprintf(buf, sizeof buf, "must be above 0 and at most 100 m, got %g", o.heights.storey_m);
    return fail("--storey-m", buf);
  }
  if (!(o.heights.default_height_m > 0.0 && o.heights.default_height_m <= kMaxBuildingHeightM)) {
    std::snprintf(buf, sizeof buf, "must be above 0 and at most %.0f m, got %g", kMaxBuildingHeightM,
                  o.heights.default_height_m);
    return fail("--default-height-m", buf);
  }
  if (o.origin) {
    const GeoPoint& g = *o.origin;
    if (!(g.lat_deg >= -90.0 && g.lat_deg <= 90.0) || !(g.lon_deg >= -180.0 && g.lon_deg <= 180.0) ||
        !(std::abs(g.height_m) <= 10000.0)) {
      std::snprintf(buf, sizeof buf,
                    "latitude -90..90, longitude -180..180, height within 10 km; got %g, %g, %g", g.lat_deg,
                    g.lon_deg, g.height_m);
      return fail("--origin", buf);
    }
  }
  return Ok{};
}

namespace {

// Everything the import reads before it places anything.
struct ImportInputs {
  std::vector<Source> sources;
  std::vector<std::pair<std::string, CityJsonModel>> cities;
  std::optional<TreeInventoryImport> trees;
  std::optional<GeoBounds> map_bounds;
  std::optional<Rgba8Image> map_image;
};

// The map image and its bounds (given, else from the world file).
Status read_map(const CampusImportOptions& o, ImportInputs& in, CampusImportSummary& sum) {
  in.map_bounds = o.map_bounds;
  if (!o.map_image) return Ok{};
  WIFIXR_TRY_ASSIGN(auto img, load_image(*o.map_image));
  if (!in.map_bounds && o.world_file) {
    WIFIXR_TRY_ASSIGN(auto placed, read_world_file(*o.world_file, img.width, img.height, o.world_file_crs));
    in.map_bounds = placed.bounds;
    if (placed.corner_error_m > 1.0) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "map corners are up to %.1f m off the north-up lat/lon box (grid convergence of %s)",
                    placed.corner_error_m, o.world_file_crs.name().c_str());
      sum.notes.push_back(buf);
    }
  }
  if (!in.map_bounds)
    return fail(o.map_image->string(), "a map image needs its bounds (lat/lon corners) or a world file");
  const GeoBounds& b = *in.map_bounds;
  if (!(b.north_deg > b.south_deg) || !(b.east_deg > b.west_deg)) {
    return fail(o.map_image->string(), "map bounds must have north > south and east > west");
  }
  in.map_image = std::move(img);
  return Ok{};
}

// Every source file (a file that cannot be read at all stops the import).
Result<ImportInputs> read_inputs(const CampusImportOptions& o, CampusImportSummary& sum) {
  ImportInputs in;
  for (const auto& p : o.geojson) {
    WIFIXR_TRY_ASSIGN(auto s, read_geojson(p));
    in.sources.push_back({p.string(), std::move(s)});
  }
  for (const auto& p : o.osm) {
    WIFIXR_TRY_ASSIGN(auto s, read_osm_xml(p));
    in.sources.push_back({p.string(), std::move(s)});
  }
  for (const auto& p : o.cityjson) {
    WIFIXR_TRY_ASSIGN(auto m, read_cityjson(p, o.cityjson_crs));
    in.cities.emplace_back(p.string(), std::move(m));
  }
  if (o.trees) {
    WIFIXR_TRY_ASSIGN(auto t, read_tree_inventory(*o.trees, o.tree_options));
    in.trees = std::move(t);
    sum.trees_file = *o.trees;
  }
  WIFIXR_TRY(read_map(o, in, sum));
  return in;
}

// The lat/lon box of what was read: buildings, else the map bounds, else the trees.
GeoBox extent_of(const ImportInputs& in) {
  GeoBox box;
  for (const auto& s : in.sources) {
    for (const auto& f : s.data.features) {
      if (building_role(f.tags) == BuildingRole::kNone) continue;
      for (const auto& poly : f.polygons) {
        for (const glm::dvec2& p : poly.rings[0]) box.add(p.y, p.x);
      }
    }
  }
  for (const auto& [name, city] : in.cities) {
    for (const auto& b : city.buildings) {
      for (const auto& surface : b.surfaces) {
        for (std::uint32_t i : surface[0]) {
          const glm::dvec3 v = city.vertices[i];
          if (auto g = city.crs.to_geodetic(v.x, v.y, 0.0)) box.add(g->lat_deg, g->lon_deg);
        }
      }
    }
  }
  if (box.empty() && in.map_bounds) {
    box.add(in.map_bounds->south_deg, in.map_bounds->west_deg);
    box.add(in.map_bounds->north_deg, in.map_bounds->east_deg);
  }
  if (box.empty() && in.trees) {
    for (const auto& t : in.trees->trees) box.add(t.position.lat_deg, t.position.lon_deg);
  }
  return box;
}

// Why there is nothing to place, with the first per-feature reasons (2-point rings, string
// coordinates, lat 999): they are the real answer.
std::string nothing_to_place(const ImportInputs& in) {
  std::string why = "nothing to place: no buildings, map bounds or trees, and no origin given";
  std::size_t n = 0;
  for (const auto& s : in.sources) n += s.data.skipped.size();
  for (const auto& [name, city] : in.cities) n += city.skipped.size();
  if (n == 0) return why;
  why += " (" + std::to_string(n) + " feature(s) skipped";
  int shown = 0;
  for (const auto& s : in.sources)
    for (const auto& sk : s.data.skipped)
      if (shown++ < 3) why += "; " + sk.message;
  for (const auto& [name, city] : in.cities)
    for (const auto& sk : city.skipped)
      if (shown++ < 3) why += "; " + sk.message;
  return why + ")";
}

// The origin: given, else the centre of what was read.
Result<GeoPoint> choose_origin(const CampusImportOptions& o, const ImportInputs& in) {
  if (o.origin) return *o.origin;
  const GeoBox box = extent_of(in);
  if (box.empty()) return fail("import-campus", nothing_to_place(in));
  return GeoPoint{(box.lat0 + box.lat1) / 2, (box.lon0 + box.lon1) / 2, 0.0};
}

// One footprint feature's polygons, in ENU, extruded into `mesh`; the count that made it.
std::size_t extrude_feature(const FootprintFeature& f, const std::string& who, const HeightRange& heights,
                            const EnuFrame& frame, Mesh& mesh, CampusImportSummary& sum) {
  std::size_t done = 0;
  for (std::size_t k = 0; k < f.polygons.size(); ++k) {
    Polygon2 poly;
    for (std::size_t r = 0; r < f.polygons[k].rings.size(); ++r) {
      Ring2 ring;
      for (const glm::dvec2& p : f.polygons[k].rings[r]) {
        const glm::dvec3 e = frame.to_enu({p.y, p.x, sum.origin.height_m});
        ring.emplace_back(e.x, e.y);
      }
      (r == 0 ? poly.outer : poly.holes.emplace_back()) = std::move(ring);
    }
    const std::string which = f.polygons.size() > 1 ? ": polygon " + std::to_string(k + 1) : "";
    auto clean = clean_polygon(std::move(poly));
    Status st = clean ? extrude_polygon(mesh, *clean, heights.base_m, heights.top_m) : Status(clean.error());
    if (!st) {
      sum.skipped.push_back({skip_category(st.error().reason), who + which + ": " + st.error().reason});
      continue;
    }
    ++done;
  }
  return done;
}

// Footprints → extruded prisms.
void extrude_footprints(std::vector<Source>& sources, const CampusImportOptions& o, const EnuFrame& frame,
                        Mesh& mesh, CampusImportSummary& sum) {
  for (auto& s : sources) {
    for (auto& sk : s.data.skipped) sum.skipped.push_back(std::move(sk));
    for (const auto& f : s.data.features) {
      const std::string who = s.name + ": feature '" + f.id + "'";
      const BuildingRole role = building_role(f.tags);
      if (role == BuildingRole::kNone) {
        sum.skipped.push_back({"not a building", who + ": no building or building:part tag"});
        continue;
      }
      auto heights = building_heights(f.tags, o.heights);
      if (!heights) {
        sum.skipped.push_back({"invalid height", who + ": " + heights.error().reason});
        continue;
      }
      if (!heights->note.empty()) sum.notes.push_back(who + ": " + heights->note);
      const std::size_t done = extrude_feature(f, who, *heights, frame, mesh, sum);
      sum.polygons += done;
      if (done > 0) ++(role == BuildingRole::kPart ? sum.parts : sum.buildings);
    }
  }
}

void append_city_models(std::vector<std::pair<std::string, CityJsonModel>>& cities,
                        const CampusImportOptions& o, const EnuFrame& frame, Mesh& mesh,
                        CampusImportSummary& sum) {
  for (auto& [name, city] : cities) {
    for (auto& sk : city.skipped) sum.skipped.push_back(std::move(sk));
    const double ground = o.cityjson_ground_z ? *o.cityjson_ground_z : lowest_building_z(city);
    if (std::isnan(ground)) continue;
    const CityMeshStats st = append_cityjson_mesh(city, frame, ground, name, mesh, sum.skipped);
    sum.city_buildings += st.buildings;
    sum.city_parts += st.parts;
  }
}

// The scene's ENU frame is a tangent plane: kilometres away from its origin, lat/lon bounds
// computed through it are wrong (an --origin of 0,0 for a campus elsewhere).
Status check_mesh_extent(const Mesh& mesh, const CampusImportOptions& o, const GeoPoint& origin) {
  const double reach = std::max({std::abs(mesh.bounds.min.x), std::abs(mesh.bounds.min.y),
                                 std::abs(mesh.bounds.max.x), std::abs(mesh.bounds.max.y)});
  if (!(reach <= kMaxImportReachM)) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "the buildings reach %.0f km from the origin %.6f, %.6f; a scene spans at most %.0f km from its "
        "origin (give an --origin on the campus, or none)",
        reach / 1000.0, origin.lat_deg, origin.lon_deg, kMaxImportReachM / 1000.0);
    return fail(o.origin ? "--origin" : "import-campus", buf);
  }
  // Footprint heights are checked per feature (building_heights); CityJSON solids bring their
  // own z, so the whole mesh is checked too (a z of 1e30 once made a scene with no usable view).
  const double top = std::max(std::abs(mesh.bounds.max.z), std::abs(mesh.bounds.min.z));
  if (!(top <= kMaxBuildingHeightM)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "a building reaches %.4g m from the ground; the limit is %.0f m (a height or unit typo?)",
                  top, kMaxBuildingHeightM);
    return fail("import-campus", buf);
  }
  return Ok{};
}

// The ground: the map image's bounds, else the buildings grown by the margin.
void place_ground(const Mesh& mesh, const CampusImportOptions& o, const std::optional<GeoBounds>& map_bounds,
                  const EnuFrame& frame, CampusImportSummary& sum) {
  if (map_bounds) {
    const glm::dvec3 sw = frame.to_enu({map_bounds->south_deg, map_bounds->west_deg, sum.origin.height_m});
    const glm::dvec3 ne = frame.to_enu({map_bounds->north_deg, map_bounds->east_deg, sum.origin.height_m});
    sum.ground = {{sw.x, sw.y}, {ne.x, ne.y}};
    sum.bounds = *map_bounds;
  } else {
    sum.ground = {glm::dvec2(mesh.bounds.min.x, mesh.bounds.min.y) - o.margin_m,
                  glm::dvec2(mesh.bounds.max.x, mesh.bounds.max.y) + o.margin_m};
    sum.bounds = geo_bounds_of(sum.ground, frame);
  }
}

// The trees inside the ground as the scene's trees.csv.
std::string trees_csv_inside_ground(const std::optional<TreeInventoryImport>& trees, const EnuFrame& frame,
                                    CampusImportSummary& sum) {
  std::string csv = "id,species,lat,lon,height_m,crown_m,rotation_deg\n";
  if (!trees) return csv;
  sum.tree_rows_rejected = trees->rejected;
  char line[200];
  for (const auto& t : trees->trees) {
    const glm::dvec3 e = frame.to_enu(t.position);
    if (e.x < sum.ground.min.x || e.x > sum.ground.max.x || e.y < sum.ground.min.y ||
        e.y > sum.ground.max.y) {
      ++sum.trees_outside;
      continue;
    }
    ++sum.trees;
    sum.trees_estimated += t.height_from_dbh;
    // Yaw from the line number (golden-angle steps) so neighbouring trees do not look cloned.
    const double yaw = std::fmod(double(t.line) * 137.50776, 360.0);
    std::snprintf(line, sizeof line, ",%.8f,%.8f,%.2f,%.2f,%.0f\n", t.position.lat_deg, t.position.lon_deg,
                  t.height_m, t.crown_m, yaw);
    csv += std::to_string(sum.trees) + "," + csv_field(t.species) + line;
  }
  return csv;
}

// The manifest of the scene folder, less its map image; the view looks at the ground from the
// south-south-west.
SceneManifest scene_manifest(const std::filesystem::path& out_dir, const CampusImportOptions& o,
                             const CampusImportSummary& sum) {
  SceneManifest m;
  m.name = !o.name.empty()
               ? o.name
               : "Imported campus (" + std::to_string(sum.buildings + sum.city_buildings) + " buildings)";
  m.origin = sum.origin;
  m.buildings_gltf = out_dir / "buildings.glb";
  m.trees_csv = out_dir / "trees.csv";
  m.tree_model = out_dir / "tree.glb";
  m.map_bounds = sum.bounds;
  m.sky.sun_azimuth_deg = 200.0;
  m.sky.sun_elevation_deg = 40.0;
  const glm::dvec2 centre = (sum.ground.min + sum.ground.max) * 0.5;
  const double half = std::max(sum.ground.max.x - sum.ground.min.x, sum.ground.max.y - sum.ground.min.y) / 2;
  m.view.eye_enu_m = {centre.x - 0.5 * half, centre.y - 1.7 * half, 0.95 * half};
  m.view.look_at_enu_m = {centre.x, centre.y, 0.0};
  m.view.fov_y_deg = 55.0;
  return m;
}

// The map image into the folder: the given file as it is (PNG or JPEG) or re-encoded as PNG,
// else one rendered from the roofs.
Status write_map(const std::filesystem::path& out_dir, const CampusImportOptions& o,
                 const std::optional<Rgba8Image>& map_image, const Mesh& mesh, SceneManifest& m,
                 CampusImportSummary& sum) {
  if (!map_image) {
    m.map_image = out_dir / "map.png";
    WIFIXR_TRY(write_png(m.map_image, render_roof_map(mesh, sum.ground, o.map_pixels)));
    sum.map_source = "rendered from the buildings";
    return Ok{};
  }
  std::string ext = o.map_image->extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  m.map_image = out_dir / (ext == ".jpg" || ext == ".jpeg" ? "map.jpg" : "map.png");
  WIFIXR_TRY_ASSIGN(auto bytes, read_file(*o.map_image, "file", kMaxLargeFileBytes));
  if (ext == ".jpg" || ext == ".jpeg" || ext == ".png") {
    WIFIXR_TRY(write_file_atomic(m.map_image, bytes));
  } else {
    WIFIXR_TRY(write_png(m.map_image, *map_image));
  }
  sum.map_source = o.map_image->string();
  return Ok{};
}

}  // namespace

Result<CampusImportSummary> import_campus(const std::filesystem::path& out_dir,
                                          const CampusImportOptions& o) {
  WIFIXR_TRY(check_import_options(o));
  CampusImportSummary sum;
  WIFIXR_TRY_ASSIGN(ImportInputs in, read_inputs(o, sum));
  WIFIXR_TRY_ASSIGN(sum.origin, choose_origin(o, in));
  const EnuFrame frame(sum.origin);

  Mesh mesh;
  extrude_footprints(in.sources, o, frame, mesh, sum);
  append_city_models(in.cities, o, frame, mesh, sum);
  sum.triangles = mesh.triangle_count();
  if (mesh.indices.empty()) {
    return fail("import-campus",
                "no building was imported (" + std::to_string(sum.skipped.size()) + " features skipped" +
                    (sum.skipped.empty() ? std::string() : "; first: " + sum.skipped[0].message) + ")");
  }
  WIFIXR_TRY(check_mesh_extent(mesh, o, sum.origin));
  place_ground(mesh, o, in.map_bounds, frame, sum);
  const std::string trees_csv = trees_csv_inside_ground(in.trees, frame, sum);

  // The folder, manifest last.
  SceneManifest m = scene_manifest(out_dir, o, sum);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail(out_dir.string(), "cannot create output folder: " + ec.message());
  WIFIXR_TRY(write_map(out_dir, o, in.map_image, mesh, m, sum));
  WIFIXR_TRY(write_glb(m.buildings_gltf, mesh));
  WIFIXR_TRY(write_glb(m.tree_model, campus::tree_model_mesh()));
  WIFIXR_TRY(write_file_atomic(m.trees_csv, trees_csv));
  sum.manifest = out_dir / "scene.json";
  WIFIXR_TRY(write_manifest(sum.manifest, m));
  return sum;
}

}  // namespace wifixr::assets
