// @brief Import benchmark: a generated file of N buildings (default 10,000: rectangles, L shapes,
// courtyard blocks with a hole, two-wing MultiPolygons, levels / string heights) through
// import_campus — read, tag rules, clean, ear-clip, extrude, .glb, roof map, manifest. The file is
// GeoJSON, or with `--format osm` the same buildings as OpenStreetMap XML (ways, and multipolygon
// relations for the holes and the two wings). Baseline in the same process: for GeoJSON, parsing
// the file with nlohmann::json alone (the floor any GeoJSON importer pays); for .osm, reading its
// bytes. Prints a table and writes JSON; target: import under 5 s on 2 cores.
//
// usage: bench_import [--buildings N] [--repeats R] [--map-px P] [--format geojson|osm] [--json FILE]
//                     [--tmp DIR]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "assets/geo/enu_frame.hpp"
#include "assets/import/campus_import.hpp"
#include "common/atomic_file.hpp"

namespace fs = std::filesystem;
using namespace wifixr;
using namespace wifixr::assets;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// One generated building: polygons (outer ring first, then holes; open rings in ENU metres) and
/// tags; a tag with `number` set is a JSON number in GeoJSON (OSM tags are all text).
struct Tag {
  std::string key, value;
  bool number = false;
};
struct Building {
  std::vector<std::vector<std::vector<glm::dvec2>>> polygons;
  std::vector<Tag> tags;
};

std::vector<glm::dvec2> rect(double x, double y, double w, double h) {
  return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
}

/// Building k of n on a grid of 40 m cells; shape and height tags cycle through four kinds.
Building building(int k, int side) {
  const double x = (k % side - side / 2) * 40.0, y = (k / side - side / 2) * 40.0;
  switch (k % 4) {
    case 0:
      return {{{rect(x, y, 24, 16)}}, {{"building", "yes"}, {"height", std::to_string(8 + k % 30) + " m"}}};
    case 1:
      return {{{{{x, y}, {x + 30, y}, {x + 30, y + 10}, {x + 12, y + 10}, {x + 12, y + 30}, {x, y + 30}}}},
              {{"building", "university"}, {"building:levels", std::to_string(2 + k % 6), true}}};
    case 2:
      return {{{rect(x, y, 32, 32), rect(x + 10, y + 10, 12, 12)}},
              {{"building", "yes"}, {"height", std::to_string(10 + k % 20), true}}};
    default:
      return {{{rect(x, y, 30, 10)}, {rect(x, y + 18, 30, 10)}}, {{"building", "dormitory"}}};
  }
}

/// Writes n buildings around College Park as a GeoJSON FeatureCollection (way/K ids).
std::string generate_geojson(int n, std::size_t& vertices) {
  const EnuFrame frame(GeoPoint{38.9869, -76.9426, 0.0});
  const int side = int(std::ceil(std::sqrt(double(n))));
  std::string out = "{\"type\": \"FeatureCollection\", \"features\": [\n";
  char buf[96];
  auto ring = [&](const std::vector<glm::dvec2>& pts) {
    std::string s = "[";
    for (std::size_t i = 0; i <= pts.size(); ++i) {
      const auto g = frame.to_geo({pts[i % pts.size()].x, pts[i % pts.size()].y, 0});
      std::snprintf(buf, sizeof buf, "%s[%.8f,%.8f]", i ? "," : "", g.lon_deg, g.lat_deg);
      s += buf;
    }
    vertices += pts.size();
    return s + "]";
  };
  auto polygon = [&](const std::vector<std::vector<glm::dvec2>>& rings) {
    std::string s = "[";
    for (std::size_t i = 0; i < rings.size(); ++i) s += (i ? "," : "") + ring(rings[i]);
    return s + "]";
  };
  for (int k = 0; k < n; ++k) {
    const Building b = building(k, side);
    std::string geom, props;
    if (b.polygons.size() == 1) {
      geom = "{\"type\":\"Polygon\",\"coordinates\":" + polygon(b.polygons[0]) + "}";
    } else {
      geom = "{\"type\":\"MultiPolygon\",\"coordinates\":[";
      for (std::size_t i = 0; i < b.polygons.size(); ++i) geom += (i ? "," : "") + polygon(b.polygons[i]);
      geom += "]}";
    }
    for (const auto& t : b.tags) {
      const std::string q = t.number ? "" : "\"";
      props += (props.empty() ? "\"" : ",\"") + t.key + "\":" + q + t.value + q;
    }
    out += std::string(k ? ",\n" : "") + "{\"type\":\"Feature\",\"id\":\"way/" + std::to_string(k) +
           "\",\"properties\":{" + props + "},\"geometry\":" + geom + "}";
  }
  return out + "\n]}\n";
}

/// The same n buildings as OpenStreetMap XML, laid out as openstreetmap.org exports are (nodes,
/// then ways, then relations; nodes with their metadata attributes). A one-polygon building
/// without holes is a tagged closed way; the others are multipolygon relations of untagged ways.
std::string generate_osm(int n, std::size_t& vertices) {
  const EnuFrame frame(GeoPoint{38.9869, -76.9426, 0.0});
  const int side = int(std::ceil(std::sqrt(double(n))));
  std::string nodes, ways, relations;
  long long next_node = 1, next_way = 1, next_relation = 1;
  char buf[256];
  auto tags_xml = [](const std::vector<Tag>& tags, const char* indent) {
    std::string s;
    for (const auto& t : tags)
      s += std::string(indent) + "<tag k=\"" + t.key + "\" v=\"" + t.value + "\"/>\n";
    return s;
  };
  auto way = [&](const std::vector<glm::dvec2>& pts, const std::vector<Tag>& tags) {
    const long long first = next_node;
    for (const auto& p : pts) {
      const auto g = frame.to_geo({p.x, p.y, 0});
      std::snprintf(
          buf, sizeof buf,
          "  <node id=\"%lld\" visible=\"true\" version=\"2\" changeset=\"123456\" "
          "timestamp=\"2024-05-01T12:00:00Z\" user=\"bench\" uid=\"42\" lat=\"%.8f\" lon=\"%.8f\"/>\n",
          next_node++, g.lat_deg, g.lon_deg);
      nodes += buf;
    }
    vertices += pts.size();
    const long long id = next_way++;
    ways += "  <way id=\"" + std::to_string(id) + "\" visible=\"true\" version=\"1\">\n";
    for (long long i = first; i < next_node; ++i) ways += "    <nd ref=\"" + std::to_string(i) + "\"/>\n";
    ways += "    <nd ref=\"" + std::to_string(first) + "\"/>\n" + tags_xml(tags, "    ") + "  </way>\n";
    return id;
  };
  for (int k = 0; k < n; ++k) {
    const Building b = building(k, side);
    if (b.polygons.size() == 1 && b.polygons[0].size() == 1) {
      way(b.polygons[0][0], b.tags);
      continue;
    }
    std::string members;
    for (const auto& polygon : b.polygons) {
      for (std::size_t r = 0; r < polygon.size(); ++r) {
        members += "    <member type=\"way\" ref=\"" + std::to_string(way(polygon[r], {})) + "\" role=\"" +
                   (r ? "inner" : "outer") + "\"/>\n";
      }
    }
    std::vector<Tag> tags{{"type", "multipolygon"}};
    tags.insert(tags.end(), b.tags.begin(), b.tags.end());
    relations += "  <relation id=\"" + std::to_string(next_relation++) +
                 "\" visible=\"true\" version=\"1\">\n" + members + tags_xml(tags, "    ") +
                 "  </relation>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<osm version=\"0.6\" generator=\"wifixr "
         "bench_import\">\n" +
         nodes + ways + relations + "</osm>\n";
}

struct Options {
  int buildings = 10000, repeats = 3, map_px = 2048;
  bool osm = false;
  std::string json_path = "bench_import.json";
  fs::path tmp = fs::temp_directory_path();
};

/// Best-of-R seconds for each step, and what the last import produced.
struct Figures {
  double baseline_s = 1e9, read_s = 1e9, import_s = 1e9;
  CampusImportSummary summary;
};

bool parse_args(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--buildings") && has_value)
      o.buildings = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeats") && has_value)
      o.repeats = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--map-px") && has_value)
      o.map_px = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && has_value)
      o.json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--tmp") && has_value)
      o.tmp = argv[++i];
    else if (!std::strcmp(argv[i], "--format") && has_value && !std::strcmp(argv[i + 1], "osm"))
      o.osm = (++i, true);
    else if (!std::strcmp(argv[i], "--format") && has_value && !std::strcmp(argv[i + 1], "geojson"))
      o.osm = (++i, false);
    else
      return false;
  }
  return true;
}

/// Times the baseline (GeoJSON: nlohmann::json parse; .osm: the bytes read alone), the footprint
/// reader and the whole import; false (with a message) when a step fails.
bool measure(const Options& o, const fs::path& file, const fs::path& scene, Figures& f) {
  for (int r = 0; r < o.repeats; ++r) {
    auto t0 = Clock::now();
    std::ifstream in(file, std::ios::binary);
    const std::string again((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!o.osm && nlohmann::json::parse(again)["features"].size() != std::size_t(o.buildings)) return false;
    if (o.osm && again.empty()) return false;
    f.baseline_s = std::min(f.baseline_s, since(t0));

    t0 = Clock::now();
    auto src = o.osm ? read_osm_xml(file) : read_geojson(file);
    f.read_s = std::min(f.read_s, since(t0));
    if (!src) {
      std::fprintf(stderr, "%s\n", src.error().message().c_str());
      return false;
    }
    CampusImportOptions io;
    (o.osm ? io.osm : io.geojson) = {file};
    io.map_pixels = o.map_px;
    t0 = Clock::now();
    auto res = import_campus(scene, io);
    f.import_s = std::min(f.import_s, since(t0));
    if (!res) {
      std::fprintf(stderr, "%s\n", res.error().message().c_str());
      return false;
    }
    f.summary = *res;
  }
  return true;
}

void print_table(const Options& o, const Figures& f, double glb_mb) {
  const char* base =
      o.osm ? "baseline: reading the file's bytes" : "baseline: nlohmann::json parse of the file";
  const char* read = o.osm ? "read_osm_xml (parse + features)" : "read_geojson (parse + features)";
  std::printf("\n%-44s %10s %10s\n", "step", "seconds", "x base");
  std::printf("%-44s %10.3f %10.2f\n", base, f.baseline_s, 1.0);
  std::printf("%-44s %10.3f %10.2f\n", read, f.read_s, f.read_s / f.baseline_s);
  std::printf("%-44s %10.3f %10.2f\n", "import_campus (everything, files written)", f.import_s,
              f.import_s / f.baseline_s);
  std::printf("\nbuildings %zu, polygons %zu, triangles %zu, skipped %zu, buildings.glb %.1f MB\n",
              f.summary.buildings, f.summary.polygons, f.summary.triangles, f.summary.skipped.size(), glb_mb);
  std::printf("target: import under 5 s -> %s (%.2f s)\n", f.import_s < 5.0 ? "met" : "NOT met", f.import_s);
}

std::string figures_json(const Options& o, const Figures& f, std::size_t vertices, std::size_t bytes) {
  char json[1024];
  const char* met = f.import_s < 5.0 ? "true" : "false";
  if (o.osm) {
    std::snprintf(
        json, sizeof json,
        "{\n  \"format\": \"osm\",\n  \"buildings\": %d,\n  \"footprint_vertices\": %zu,\n  \"osm_bytes\": "
        "%zu,\n  \"map_px\": %d,\n  \"repeats\": %d,\n  \"read_bytes_baseline_s\": %.4f,\n  "
        "\"read_osm_xml_s\": %.4f,\n  \"import_s\": %.4f,\n  \"triangles\": %zu,\n  \"polygons\": %zu,\n  "
        "\"skipped\": %zu,\n  \"target_s\": 5.0,\n  \"target_met\": %s\n}\n",
        o.buildings, vertices, bytes, o.map_px, o.repeats, f.baseline_s, f.read_s, f.import_s,
        f.summary.triangles, f.summary.polygons, f.summary.skipped.size(), met);
    return json;
  }
  std::snprintf(
      json, sizeof json,
      "{\n  \"buildings\": %d,\n  \"footprint_vertices\": %zu,\n  \"geojson_bytes\": %zu,\n  \"map_px\": "
      "%d,\n"
      "  \"repeats\": %d,\n  \"parse_baseline_s\": %.4f,\n  \"read_geojson_s\": %.4f,\n  \"import_s\": "
      "%.4f,\n"
      "  \"import_over_parse\": %.3f,\n  \"triangles\": %zu,\n  \"polygons\": %zu,\n  \"skipped\": %zu,\n"
      "  \"target_s\": 5.0,\n  \"target_met\": %s\n}\n",
      o.buildings, vertices, bytes, o.map_px, o.repeats, f.baseline_s, f.read_s, f.import_s,
      f.import_s / f.baseline_s, f.summary.triangles, f.summary.polygons, f.summary.skipped.size(), met);
  return json;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse_args(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: bench_import [--buildings N] [--repeats R] [--map-px P] [--format geojson|osm] "
                 "[--json FILE] [--tmp DIR]\n");
    return 2;
  }
  const fs::path dir = o.tmp / ("wifixr-bench-import-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::size_t vertices = 0;
  const std::string text =
      o.osm ? generate_osm(o.buildings, vertices) : generate_geojson(o.buildings, vertices);
  const fs::path file = dir / (o.osm ? "buildings.osm" : "buildings.geojson");
  if (auto s = write_file_atomic(file, text); !s) {
    std::fprintf(stderr, "%s\n", s.error().message().c_str());
    return 1;
  }
  std::printf("bench_import: %d buildings, %zu footprint vertices, %.1f MB %s, map %d px, best of %d\n",
              o.buildings, vertices, double(text.size()) / 1e6, o.osm ? ".osm" : "GeoJSON", o.map_px,
              o.repeats);
  Figures f;
  if (!measure(o, file, dir / "scene", f)) return 1;
  print_table(o, f, double(fs::file_size(dir / "scene" / "buildings.glb")) / 1e6);
  fs::remove_all(dir);
  if (auto s = write_file_atomic(o.json_path, figures_json(o, f, vertices, text.size())); !s) {
    std::fprintf(stderr, "%s\n", s.error().message().c_str());
    return 1;
  }
  std::printf("wrote %s\n", o.json_path.c_str());
  return 0;
}
