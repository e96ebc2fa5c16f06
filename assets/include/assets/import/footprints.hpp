/// @brief Building footprints as read from GeoJSON or OpenStreetMap XML, before extrusion.
///
/// Readers keep every feature's tags as strings and its rings in geodetic degrees; the tag rules
/// (which features are buildings, how tall they are) live in building_tags.hpp so that both
/// formats follow them identically.
#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/vec2.hpp>
#include <map>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace wifixr::assets {

/// A ring of (longitude, latitude) degrees, WGS84, open or closed.
using GeoRing = std::vector<glm::dvec2>;

/// One polygon: rings[0] is the outer boundary, the rest are holes.
struct GeoPolygon {
  std::vector<GeoRing> rings;
};

/// One feature with polygonal geometry. `id` is what messages name: the GeoJSON feature's `id`
/// (else properties `@id`/`id`, else `#N`, its 1-based position) or `way/N` / `relation/N`.
struct FootprintFeature {
  std::string id;
  std::vector<GeoPolygon> polygons;
  std::map<std::string, std::string> tags;  ///< properties / OSM tags, values as text
};

/// Something left out and why. `category` is short and fixed (for counting, e.g. "not a
/// building"); `message` is "file: feature 'id': reason" for the user.
struct Skipped {
  std::string category;
  std::string message;
};

/// What a footprint file held: polygon features (not yet filtered by tags) and what was skipped
/// while reading (non-polygon geometry, bad coordinates, missing nodes).
struct FootprintSource {
  std::vector<FootprintFeature> features;
  std::vector<Skipped> skipped;
  std::size_t features_read = 0;  ///< features (or tagged OSM ways/relations/nodes) seen
};

/// RFC 7946 GeoJSON: a FeatureCollection, a single Feature or a bare Polygon/MultiPolygon.
/// Polygon and MultiPolygon geometries become features; other geometry types are skipped
/// ("not a polygon"), as are features whose coordinates are not [lon, lat] numbers in range
/// ("invalid geometry"). Files in the older 2008 format may name a "crs" member: CRS84 or any
/// CRS of crs.hpp is converted, another one is an Error. A file that is not JSON, or not GeoJSON
/// at all, is an Error naming the file and the line/column.
Result<FootprintSource> read_geojson(const std::filesystem::path& path);
/// The same from text already in memory (`name` stands in for the path in messages).
Result<FootprintSource> parse_geojson(const std::string& name, const std::string& text);

/// OpenStreetMap XML (.osm, as exported by openstreetmap.org or Overpass): closed ways and
/// multipolygon relations (outer/inner member ways joined into rings) become features with their
/// tags. Tagged nodes and open ways are skipped ("not a polygon"); a way or relation referring to
/// a node or way missing from the file is skipped ("missing nodes"). Malformed XML is an Error
/// naming the file and line.
Result<FootprintSource> read_osm_xml(const std::filesystem::path& path);
Result<FootprintSource> parse_osm_xml(const std::string& name, const std::string& text);

}  // namespace wifixr::assets
