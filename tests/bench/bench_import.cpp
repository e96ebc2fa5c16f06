// @brief Import benchmark: a generated GeoJSON of N buildings (default 10,000: rectangles, L
// shapes, courtyard blocks with a hole, two-wing MultiPolygons, levels / string heights) through
// import_campus — read, tag rules, clean, ear-clip, extrude, .glb, roof map, manifest. Baseline
// in the same process: parsing the same file with nlohmann::json alone (the floor any GeoJSON
// importer pays). Prints a table and writes JSON; target: import under 5 s on 2 cores.
//
// usage: bench_import [--buildings N] [--repeats R] [--map-px P] [--json FILE] [--tmp DIR]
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

/// N buildings on a grid of 40 m cells around College Park; shape and height tags cycle.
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
  auto rect = [](double x, double y, double w, double h) {
    return std::vector<glm::dvec2>{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  };
  for (int k = 0; k < n; ++k) {
    const double x = (k % side - side / 2) * 40.0, y = (k / side - side / 2) * 40.0;
    std::string geom, props;
    switch (k % 4) {
      case 0:
        geom = "{\"type\":\"Polygon\",\"coordinates\":[" + ring(rect(x, y, 24, 16)) + "]}";
        props = "\"building\":\"yes\",\"height\":\"" + std::to_string(8 + k % 30) + " m\"";
        break;
      case 1:
        geom =
            "{\"type\":\"Polygon\",\"coordinates\":[" +
            ring({{x, y}, {x + 30, y}, {x + 30, y + 10}, {x + 12, y + 10}, {x + 12, y + 30}, {x, y + 30}}) +
            "]}";
        props = "\"building\":\"university\",\"building:levels\":" + std::to_string(2 + k % 6);
        break;
      case 2:
        geom = "{\"type\":\"Polygon\",\"coordinates\":[" + ring(rect(x, y, 32, 32)) + "," +
               ring(rect(x + 10, y + 10, 12, 12)) + "]}";
        props = "\"building\":\"yes\",\"height\":" + std::to_string(10 + k % 20);
        break;
      default:
        geom = "{\"type\":\"MultiPolygon\",\"coordinates\":[[" + ring(rect(x, y, 30, 10)) + "],[" +
               ring(rect(x, y + 18, 30, 10)) + "]]}";
        props = "\"building\":\"dormitory\"";
    }
    out += std::string(k ? ",\n" : "") + "{\"type\":\"Feature\",\"id\":\"way/" + std::to_string(k) +
           "\",\"properties\":{" + props + "},\"geometry\":" + geom + "}";
  }
  return out + "\n]}\n";
}

}  // namespace

int main(int argc, char** argv) {
  int buildings = 10000, repeats = 3, map_px = 2048;
  std::string json_path = "bench_import.json";
  fs::path tmp = fs::temp_directory_path();
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--buildings") && i + 1 < argc)
      buildings = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--map-px") && i + 1 < argc)
      map_px = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--tmp") && i + 1 < argc)
      tmp = argv[++i];
    else {
      std::fprintf(
          stderr,
          "usage: bench_import [--buildings N] [--repeats R] [--map-px P] [--json FILE] [--tmp DIR]\n");
      return 2;
    }
  }
  const fs::path dir = tmp / ("wifixr-bench-import-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::size_t vertices = 0;
  const std::string text = generate_geojson(buildings, vertices);
  const fs::path file = dir / "buildings.geojson";
  if (auto s = write_file_atomic(file, text); !s) {
    std::fprintf(stderr, "%s\n", s.error().message().c_str());
    return 1;
  }
  std::printf("bench_import: %d buildings, %zu footprint vertices, %.1f MB GeoJSON, map %d px, best of %d\n",
              buildings, vertices, double(text.size()) / 1e6, map_px, repeats);

  double parse_s = 1e9, read_s = 1e9, import_s = 1e9;
  CampusImportSummary summary;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = Clock::now();
    std::ifstream in(file, std::ios::binary);
    const std::string again((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto parsed = nlohmann::json::parse(again);
    parse_s = std::min(parse_s, since(t0));
    if (parsed["features"].size() != std::size_t(buildings)) return 1;

    t0 = Clock::now();
    auto src = read_geojson(file);
    read_s = std::min(read_s, since(t0));
    if (!src) return 1;

    CampusImportOptions o;
    o.geojson = {file};
    o.map_pixels = map_px;
    t0 = Clock::now();
    auto res = import_campus(dir / "scene", o);
    import_s = std::min(import_s, since(t0));
    if (!res) {
      std::fprintf(stderr, "%s\n", res.error().message().c_str());
      return 1;
    }
    summary = *res;
  }
  const double glb_mb = double(fs::file_size(dir / "scene" / "buildings.glb")) / 1e6;
  std::printf("\n%-44s %10s %10s\n", "step", "seconds", "x parse");
  std::printf("%-44s %10.3f %10.2f\n", "baseline: nlohmann::json parse of the file", parse_s, 1.0);
  std::printf("%-44s %10.3f %10.2f\n", "read_geojson (parse + features)", read_s, read_s / parse_s);
  std::printf("%-44s %10.3f %10.2f\n", "import_campus (everything, files written)", import_s,
              import_s / parse_s);
  std::printf("\nbuildings %zu, polygons %zu, triangles %zu, skipped %zu, buildings.glb %.1f MB\n",
              summary.buildings, summary.polygons, summary.triangles, summary.skipped.size(), glb_mb);
  std::printf("target: import under 5 s -> %s (%.2f s)\n", import_s < 5.0 ? "met" : "NOT met", import_s);

  char json[1024];
  std::snprintf(
      json, sizeof json,
      "{\n  \"buildings\": %d,\n  \"footprint_vertices\": %zu,\n  \"geojson_bytes\": %zu,\n  \"map_px\": "
      "%d,\n"
      "  \"repeats\": %d,\n  \"parse_baseline_s\": %.4f,\n  \"read_geojson_s\": %.4f,\n  \"import_s\": "
      "%.4f,\n"
      "  \"import_over_parse\": %.3f,\n  \"triangles\": %zu,\n  \"polygons\": %zu,\n  \"skipped\": %zu,\n"
      "  \"target_s\": 5.0,\n  \"target_met\": %s\n}\n",
      buildings, vertices, text.size(), map_px, repeats, parse_s, read_s, import_s, import_s / parse_s,
      summary.triangles, summary.polygons, summary.skipped.size(), import_s < 5.0 ? "true" : "false");
  fs::remove_all(dir);
  if (auto s = write_file_atomic(json_path, std::string(json)); !s) {
    std::fprintf(stderr, "%s\n", s.error().message().c_str());
    return 1;
  }
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
