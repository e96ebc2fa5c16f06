// @brief GeoJSON (RFC 7946) → polygon features with their properties as tags.
#include <cmath>
#include <string>

#include "assets/import/crs.hpp"
#include "assets/import/footprints.hpp"
#include "import/import_util.hpp"

namespace wifixr::assets {
namespace {

using import_detail::json_type;
using nlohmann::json;

/// Coordinates of one ring: an array of at least 4 [x, y(, z)] positions, converted from `crs`
/// (WGS84 unless the file names an older-GeoJSON "crs") to (lon, lat) degrees.
Result<GeoRing> read_ring(const json& j, const Crs& crs) {
  if (!j.is_array()) return fail("", "a ring is " + json_type(j) + ", expected an array of positions");
  GeoRing ring;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& p = j[i];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) {
      return fail("", "position " + std::to_string(i) +
                          " is not [longitude, latitude] numbers: " + p.dump().substr(0, 60));
    }
    auto g = crs.to_geodetic(p[0].get<double>(), p[1].get<double>(), 0.0);
    if (!g) {
      return fail("", "position " + std::to_string(i) + " [" + p[0].dump() + ", " + p[1].dump() +
                          "]: " + g.error().reason);
    }
    ring.emplace_back(g->lon_deg, g->lat_deg);
  }
  if (ring.size() < 4)
    return fail("", "degenerate: a ring has " + std::to_string(ring.size()) + " positions (at least 4)");
  return ring;
}

Result<GeoPolygon> read_polygon(const json& j, const Crs& crs) {
  if (!j.is_array() || j.empty()) return fail("", "polygon coordinates must be a non-empty array of rings");
  GeoPolygon poly;
  for (const json& r : j) {
    WIFIXR_TRY_ASSIGN(auto ring, read_ring(r, crs));
    poly.rings.push_back(std::move(ring));
  }
  return poly;
}

std::string tag_text(const json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string feature_id(const json& f, std::size_t ordinal) {
  if (auto it = f.find("id"); it != f.end() && (it->is_string() || it->is_number())) return tag_text(*it);
  if (auto p = f.find("properties"); p != f.end() && p->is_object()) {
    for (const char* key : {"@id", "id", "osm_id"}) {
      if (auto it = p->find(key); it != p->end() && (it->is_string() || it->is_number()))
        return tag_text(*it);
    }
  }
  return "#" + std::to_string(ordinal);
}

void read_feature(const std::string& name, const json& f, std::size_t ordinal, const Crs& crs,
                  FootprintSource& out) {
  ++out.features_read;
  const std::string id = f.is_object() ? feature_id(f, ordinal) : "#" + std::to_string(ordinal);
  auto skip = [&](const std::string& category, const std::string& reason) {
    out.skipped.push_back({category, name + ": feature '" + id + "': " + reason});
  };
  if (!f.is_object() || f.value("type", json()) != "Feature") {
    skip("invalid geometry", "not a GeoJSON Feature object");
    return;
  }
  FootprintFeature feature;
  feature.id = id;
  if (auto p = f.find("properties"); p != f.end() && p->is_object()) {
    for (const auto& [k, v] : p->items()) {
      if (!v.is_null()) feature.tags[k] = tag_text(v);
    }
  }
  const auto g = f.find("geometry");
  if (g == f.end() || g->is_null()) {
    skip("not a polygon", "has no geometry");
    return;
  }
  const std::string type = g->is_object() ? g->value("type", std::string()) : std::string();
  const auto coords = g->is_object() ? g->find("coordinates") : g->end();
  if (type != "Polygon" && type != "MultiPolygon") {
    skip("not a polygon", "geometry type '" + type + "' is not Polygon or MultiPolygon");
    return;
  }
  if (coords == g->end()) {
    skip("invalid geometry", type + " has no coordinates");
    return;
  }
  if (type == "Polygon") {
    auto poly = read_polygon(*coords, crs);
    if (!poly) return skip("invalid geometry", poly.error().reason);
    feature.polygons.push_back(std::move(*poly));
  } else {
    if (!coords->is_array() || coords->empty())
      return skip("invalid geometry", "MultiPolygon coordinates must be a non-empty array");
    for (std::size_t k = 0; k < coords->size(); ++k) {
      auto poly = read_polygon((*coords)[k], crs);
      if (!poly) return skip("invalid geometry", "polygon " + std::to_string(k) + ": " + poly.error().reason);
      feature.polygons.push_back(std::move(*poly));
    }
  }
  out.features.push_back(std::move(feature));
}

}  // namespace

Result<FootprintSource> parse_geojson(const std::string& name, const std::string& text) {
  WIFIXR_TRY_ASSIGN(auto root, import_detail::parse_json(name, text));
  const json& j = root;
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    return fail(name, "not GeoJSON: expected an object with a \"type\" member");
  }
  // RFC 7946 GeoJSON is WGS84 lon/lat; files in the older 2008 format may name a projected "crs".
  Crs crs = Crs::wgs84();
  if (auto c = j.find("crs"); c != j.end() && !c->is_null()) {
    const json* n = c->is_object() && c->contains("properties") && (*c)["properties"].is_object()
                        ? &(*c)["properties"]
                        : nullptr;
    const std::string crs_name =
        n && n->contains("name") && (*n)["name"].is_string() ? (*n)["name"].get<std::string>() : "";
    if (crs_name.find("CRS84") == std::string::npos) {
      auto parsed = Crs::parse(crs_name);
      if (!parsed) return fail(name + ": crs", parsed.error().message());
      crs = *parsed;
    }
  }
  FootprintSource out;
  const std::string type = j["type"];
  if (type == "FeatureCollection") {
    const auto fs = j.find("features");
    if (fs == j.end() || !fs->is_array()) return fail(name, "FeatureCollection has no \"features\" array");
    for (std::size_t i = 0; i < fs->size(); ++i) read_feature(name, (*fs)[i], i + 1, crs, out);
  } else if (type == "Feature") {
    read_feature(name, j, 1, crs, out);
  } else if (type == "Polygon" || type == "MultiPolygon") {
    // A bare geometry has no properties to say what it is; a footprint file of one is a building.
    read_feature(name, json{{"type", "Feature"}, {"properties", {{"building", "yes"}}}, {"geometry", j}}, 1,
                 crs, out);
  } else {
    return fail(name,
                "GeoJSON type '" + type +
                    "' holds no polygons (expected FeatureCollection, Feature, Polygon or MultiPolygon)");
  }
  return out;
}

Result<FootprintSource> read_geojson(const std::filesystem::path& path) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "file", kMaxLargeFileBytes));
  return parse_geojson(path.string(), text);
}

}  // namespace wifixr::assets
