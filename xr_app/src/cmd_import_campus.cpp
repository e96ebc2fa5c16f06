// @brief `wifixr import-campus`: footprints, CityJSON, a tree inventory and a map → scene folder.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "assets/import/campus_import.hpp"
#include "command.hpp"

namespace wifixr::app {
namespace {

struct ImportArgs {
  assets::CampusImportOptions opt;
  std::string out, origin, map_bounds, map_crs = "EPSG:4326", city_crs, tree_crs, dbh_unit = "cm";
  double ground_z = std::numeric_limits<double>::quiet_NaN();
  int show = 5;
};

/// "a,b,c[,d]" → finite numbers; false when a part is not one or the count is wrong.
bool parse_list(const std::string& text, std::size_t min_n, std::size_t max_n, std::vector<double>& out) {
  auto v = parse_number_list(text, min_n, max_n);
  if (!v) return false;
  out = std::move(*v);
  return true;
}

int run_import(ImportArgs& a) {
  auto& o = a.opt;
  std::vector<double> v;
  if (!a.origin.empty()) {
    if (!parse_list(a.origin, 2, 3, v))
      return report_failure("--origin: expected LAT,LON[,HEIGHT_M], got '" + a.origin + "'");
    o.origin = assets::GeoPoint{v[0], v[1], v.size() > 2 ? v[2] : 0.0};
  }
  if (!a.map_bounds.empty()) {
    if (!parse_list(a.map_bounds, 4, 4, v))
      return report_failure("--map-bounds: expected SOUTH,WEST,NORTH,EAST degrees");
    o.map_bounds = assets::GeoBounds{v[0], v[1], v[2], v[3]};
  }
  auto crs = assets::Crs::parse(a.map_crs);
  if (!crs) return report_failure("--map-crs: " + crs.error().message());
  o.world_file_crs = *crs;
  if (!a.city_crs.empty()) {
    auto c = assets::Crs::parse(a.city_crs);
    if (!c) return report_failure("--cityjson-crs: " + c.error().message());
    o.cityjson_crs = *c;
  }
  if (!a.tree_crs.empty()) {
    auto c = assets::Crs::parse(a.tree_crs);
    if (!c) return report_failure("--tree-crs: " + c.error().message());
    o.tree_options.crs = *c;
  }
  auto unit = assets::parse_dbh_unit(a.dbh_unit);
  if (!unit) return report_failure("--tree-dbh-unit: " + unit.error().message());
  o.tree_options.dbh_unit = *unit;
  if (!std::isnan(a.ground_z)) o.cityjson_ground_z = a.ground_z;
  if (o.geojson.empty() && o.osm.empty() && o.cityjson.empty()) {
    return report_failure("import-campus: give at least one of --geojson, --osm, --cityjson");
  }
  if ((o.map_bounds || o.world_file) && !o.map_image)
    return report_failure("--map-bounds/--map-world need --map");

  if (Status s = assets::check_import_options(o); !s)
    return report_usage("import-campus", s.error().message());
  const auto t0 = std::chrono::steady_clock::now();
  auto r = assets::import_campus(a.out, o);
  if (!r) return report_failure(r.error().message());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& s = *r;
  std::printf("imported campus in %.2f s, origin %.6f, %.6f\n", secs, s.origin.lat_deg, s.origin.lon_deg);
  std::printf("  footprints: %zu buildings, %zu building parts, %zu polygons\n", s.buildings, s.parts,
              s.polygons);
  if (!o.cityjson.empty())
    std::printf("  CityJSON:   %zu buildings, %zu building parts\n", s.city_buildings, s.city_parts);
  std::printf("  triangles:  %zu\n", s.triangles);
  if (o.trees) {
    std::printf(
        "  trees:      %zu (%zu heights estimated from DBH), %zu outside the campus bounds dropped, %zu rows "
        "rejected\n",
        s.trees, s.trees_estimated, s.trees_outside, s.tree_rows_rejected.size());
  }
  std::printf("  bounds:     %.6f..%.6f N, %.6f..%.6f E (%.0f x %.0f m)\n", s.bounds.south_deg,
              s.bounds.north_deg, s.bounds.west_deg, s.bounds.east_deg, s.ground.max.x - s.ground.min.x,
              s.ground.max.y - s.ground.min.y);
  std::printf("  map:        %s\n", s.map_source.c_str());
  std::map<std::string, std::vector<const assets::Skipped*>> by_reason;
  for (const auto& k : s.skipped) by_reason[k.category].push_back(&k);
  if (by_reason.empty()) std::printf("skipped: nothing\n");
  for (const auto& [reason, list] : by_reason) {
    std::printf("skipped (%s): %zu\n", reason.c_str(), list.size());
    for (std::size_t i = 0; i < list.size() && int(i) < a.show; ++i)
      std::printf("    %s\n", list[i]->message.c_str());
    if (int(list.size()) > a.show) std::printf("    ... %zu more\n", list.size() - std::size_t(a.show));
  }
  if (!s.tree_rows_rejected.empty()) std::printf("tree rows rejected: %zu\n", s.tree_rows_rejected.size());
  for (std::size_t i = 0; i < s.tree_rows_rejected.size() && int(i) < a.show; ++i) {
    std::printf("    %s:%zu: %s\n", s.trees_file.string().c_str(), s.tree_rows_rejected[i].line,
                s.tree_rows_rejected[i].reason.c_str());
  }
  for (std::size_t i = 0; i < s.notes.size() && int(i) < a.show; ++i)
    std::printf("note: %s\n", s.notes[i].c_str());
  if (int(s.notes.size()) > a.show) std::printf("note: ... %zu more\n", s.notes.size() - std::size_t(a.show));
  std::printf("scene: %s\n", s.manifest.string().c_str());
  return kExitOk;
}

std::function<int()> add_import_campus(CLI::App& sub) {
  auto a = std::make_shared<ImportArgs>();
  auto& o = a->opt;
  sub.footer(
      "Writes scene.json, buildings.glb, tree.glb, trees.csv and the map into DIR; open it with\n"
      "wifixr render --scene DIR/scene.json, or the walkthrough (--scene). Formats, tag rules, CRSs\n"
      "and the DBH height rule: docs/IMPORT.md.");
  sub.add_option("--out", a->out, "Output scene folder")->required()->type_name("DIR");
  sub.add_option("--geojson", o.geojson, "GeoJSON building footprints (repeatable)")->type_name("FILE");
  sub.add_option("--osm", o.osm, "OpenStreetMap XML (.osm) export (repeatable)")->type_name("FILE");
  sub.add_option("--cityjson", o.cityjson, "CityJSON 1.0/1.1 model (repeatable)")->type_name("FILE");
  sub.add_option("--cityjson-crs", a->city_crs, "CRS of the CityJSON files, overriding their metadata")
      ->type_name("EPSG:N");
  sub.add_option("--cityjson-ground-z", a->ground_z,
                 "CityJSON z that is the ground (default: lowest building vertex)");
  sub.add_option("--origin", a->origin, "Scene origin LAT,LON[,HEIGHT_M] (default: centre of the buildings)");
  sub.add_option("--storey-m", o.heights.storey_m, "Height of one building:levels storey, metres")
      ->capture_default_str();
  sub.add_option("--default-height-m", o.heights.default_height_m,
                 "Height of buildings without height or levels")
      ->capture_default_str();
  sub.add_option("--margin-m", o.margin_m, "Ground beyond the buildings when no map image is given")
      ->capture_default_str();
  sub.add_option("--map", o.map_image, "Map image or orthophoto (PNG/JPEG)")->type_name("FILE");
  sub.add_option("--map-bounds", a->map_bounds, "Map image corners SOUTH,WEST,NORTH,EAST (degrees)");
  sub.add_option("--map-world", o.world_file, "World file of the map image (.pgw/.jgw/.wld)")
      ->type_name("FILE");
  sub.add_option("--map-crs", a->map_crs, "CRS of the world file")->capture_default_str();
  sub.add_option("--map-px", o.map_pixels, "Longer side of the rendered map, pixels")
      ->capture_default_str()
      ->check(CLI::Range(64, 8192));
  sub.add_option("--trees", o.trees, "Tree inventory CSV")->type_name("FILE");
  auto& t = o.tree_options;
  sub.add_option("--tree-lat", t.lat, "Tree latitude column")->capture_default_str();
  sub.add_option("--tree-lon", t.lon, "Tree longitude column")->capture_default_str();
  sub.add_option("--tree-x", t.x, "Projected x column (used when lat/lon are absent)")->capture_default_str();
  sub.add_option("--tree-y", t.y, "Projected y column")->capture_default_str();
  sub.add_option("--tree-crs", a->tree_crs, "CRS of the x/y columns")->type_name("EPSG:N");
  sub.add_option("--tree-height", t.height, "Height column, metres")->capture_default_str();
  sub.add_option("--tree-crown", t.crown, "Crown diameter column, metres")->capture_default_str();
  sub.add_option("--tree-dbh", t.dbh, "Trunk diameter (DBH) column")->capture_default_str();
  sub.add_option("--tree-dbh-unit", a->dbh_unit, "DBH unit: cm, mm, m or in")->capture_default_str();
  sub.add_option("--tree-species", t.species, "Species column")->capture_default_str();
  sub.add_option("--name", o.name, "Scene name in the manifest");
  sub.add_option("--show", a->show, "Messages listed per skip reason")->capture_default_str();
  return [a] { return run_import(*a); };
}

const CommandRegistrar registrar{
    {"import-campus",
     "Import a real campus: building footprints (GeoJSON/.osm), CityJSON, trees CSV, map image",
     add_import_campus}};

}  // namespace
}  // namespace wifixr::app
