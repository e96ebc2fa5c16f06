// @brief Benchmark: the real walkthrough on the simulator — ms per stereo frame as the app
// measures it, along two scripted paths, with the WiFi volume (the app's default resolution, and
// one ray per pixel) and without it.
//
// Usage: bench_walkthrough [--frames N] [--warmup N] [--eyes WxH] [--json OUT.json] [--exe WIFIXR]
//                          [--paths DIR] [--scene scene.json] [--keep DIR] [--dome-map]
// Each run is `wifixr --simulator --headless --frames N --path DIR/<path>.txt --ptf all
// --render-scale 1 --trace T [--volume-resolution auto|full | --no-volume]` with the simulator's
// eyes at WxH (default 640x720),
// fast pacing (the simulator never sleeps), no capture, no validation, on the default campus (its
// baked networks, 8) unless --scene. Paths (tests/bench/paths/, one sample per frame): `exterior`,
// a flight over the campus; `interior`, a walk at eye height through several networks' domes
// (the bench prints which domes the walk enters, from the scene's layers).
// Frame time: the trace's `frame_ms`, the app's own wall time from xrWaitFrame's return to
// xrEndFrame's return (it includes waiting for the GPU work of the frame before: frames in
// flight), over the rendered frames after the first --warmup (default 5: shader compiles, the
// volume's feature pipeline built in the background). Median and p95 (nearest rank) per run.
// Wall time on shared cores depends on other jobs: compare runs of one invocation (the ratios).
// --dome-map: print which networks' domes cover each 20 m cell at eye height (to place a walk)
// and exit. --keep DIR: keep each run's log and trace there.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "assets/scene/height_field.hpp"
#include "assets/scene/scene.hpp"
#include "common/atomic_file.hpp"
#include "headless_render.hpp"
#include "scene_volume.hpp"

using namespace wifixr;
namespace fs = std::filesystem;

namespace {

struct Stats {
  double median_ms = -1.0, p95_ms = -1.0;
  int frames = 0;
};

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.frames = int(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median_ms = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  s.p95_ms = v[std::size_t(std::ceil(0.95 * double(v.size()))) - 1];
  return s;
}

std::string read_all(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

// The path file's head positions (STAGE metres, y up), one per sample.
std::vector<glm::vec3> path_heads(const fs::path& file) {
  std::vector<glm::vec3> out;
  std::ifstream in(file);
  glm::vec3 last(0.0f, 1.65f, 0.0f);
  for (std::string line; std::getline(in, line);) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;  // blank line (the first word is the time)
    while (words >> word)
      if (word.rfind("head.pos=", 0) == 0)
        std::sscanf(word.c_str() + 9, "%f,%f,%f", &last.x, &last.y, &last.z);
    out.push_back(last);
  }
  return out;
}

// Networks whose dome (where F_i − k·(z − ground) ≥ iso, the inside of its isosurface) the head
// enters along the path, in order, "name@sample". STAGE (x, y, z) is ENU (x, −z, y) at the
// walkthrough's start (the manifest's look-at on the ground, yaw 0).
std::vector<std::string> domes_entered(const app::SceneVolume& v, glm::vec2 origin_enu,
                                       const std::vector<glm::vec3>& heads) {
  std::vector<std::string> out;
  const auto& p = v.params;
  std::vector<bool> inside(v.layers.networks.size(), false);
  for (std::size_t s = 0; s < heads.size(); ++s) {
    const glm::vec3 enu(origin_enu.x + heads[s].x, origin_enu.y - heads[s].z, heads[s].y);
    for (std::size_t n = 0; n < v.layers.networks.size(); ++n) {
      const float f = v.layers.sample(n, {enu.x, enu.y}) - p.falloff_db_per_m * (enu.z - p.ground_z_m);
      const bool now = f >= p.iso_dbm;
      if (now && !inside[n] && s > 0) out.push_back(v.layers.networks[n].name + "@" + std::to_string(s));
      inside[n] = now;
    }
  }
  return out;
}

// A map of the domes at eye height (1.65 m): per 20 m cell, the number of networks inside whose
// dome the cell centre is: 'a'..'h' when one (the network's index), '2'..'8' when several; else
// '#' for a building, '.' open ground; north up.
void print_dome_map(const app::SceneVolume& v, const assets::HeightField& buildings, glm::vec2 origin_enu) {
  const auto& p = v.params;
  const float cell = 20.0f, half = 500.0f;
  std::printf("domes at eye height, %.0f m cells; rows: STAGE z (north is -z), columns: STAGE x\n", cell);
  for (float n = half - cell / 2; n > -half; n -= cell) {
    std::printf("z=%6.0f ", -n);
    for (float e = -half + cell / 2; e < half; e += cell) {
      const glm::vec2 at = origin_enu + glm::vec2(e, n);
      int count = 0, which = 0;
      for (std::size_t i = 0; i < v.layers.networks.size(); ++i)
        if (v.layers.sample(i, at) - p.falloff_db_per_m * (1.65f - p.ground_z_m) >= p.iso_dbm)
          ++count, which = int(i);
      const char mark = count > 1                                ? char('0' + std::min(count, 9))
                        : count                                  ? char('a' + which)
                        : buildings.height_at(at.x, at.y) > 0.0f ? '#'
                                                                 : '.';
      std::printf("%c", mark);
    }
    std::printf("\n");
  }
  std::printf("x from %.0f to %.0f; networks:", -half + cell / 2, half - cell / 2);
  for (std::size_t i = 0; i < v.layers.networks.size(); ++i)
    std::printf(" %c %s", char('a' + i), v.layers.networks[i].name.c_str());
  std::printf("\n");
}

struct RunResult {
  std::string path;
  bool volume = true;
  std::string resolution;  ///< --volume-resolution of a run with the volume ("auto", "full")
  int half_frames = 0;     ///< counted frames whose volume was marched at half resolution
  Stats stats;
  std::string device;
  bool ok = false;
};

RunResult run_walk(const std::string& exe, const std::string& scene, const fs::path& path_file,
                   const std::string& name, const std::string& resolution, int frames, int warmup,
                   unsigned eye_w, unsigned eye_h, const fs::path& out_dir) {
  RunResult r;
  r.path = name;
  r.volume = !resolution.empty();
  r.resolution = resolution;
  const bool volume = r.volume;
  const fs::path dir = out_dir / (name + (volume ? "-volume-" + resolution : "-no-volume"));
  fs::create_directories(dir);
  const std::string cmd = "WIFIXR_SIM_EYE_WIDTH_PX=" + std::to_string(eye_w) +
                          " WIFIXR_SIM_EYE_HEIGHT_PX=" + std::to_string(eye_h) + " WIFIXR_SIM_PACING=fast " +
                          exe + (scene.empty() ? "" : " --scene " + scene) +
                          " --simulator --headless --frames " + std::to_string(frames) + " --path " +
                          path_file.string() + " --ptf all --render-scale 1" +
                          (volume ? " --volume-resolution " + resolution : " --no-volume") + " --trace " +
                          (dir / "trace.jsonl").string() + " > " + (dir / "run.log").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = read_all(dir / "run.log");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s\nfailed:\n%s\n", cmd.c_str(), log.c_str());
    return r;
  }
  if (const auto at = log.find("Vulkan device: "); at != std::string::npos)
    r.device = log.substr(at + 15, log.find('\n', at) - at - 15);
  std::vector<double> ms;
  std::ifstream trace(dir / "trace.jsonl");
  int rendered = 0;
  for (std::string line; std::getline(trace, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.value("rendered", false)) continue;
    if (rendered++ < warmup) continue;
    ms.push_back(j.at("frame_ms").get<double>());
    r.half_frames += j.value("volume", "") == "shells-half";
  }
  r.stats = stats_of(ms);
  r.ok = r.stats.frames > 0;
  if (!r.ok) std::fprintf(stderr, "%s: no rendered frames after the warm-up in the trace\n", dir.c_str());
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 120, warmup = 5;
  unsigned eye_w = 640, eye_h = 720;
  std::string json_path = "bench_walkthrough.json", exe = WIFIXR_EXE, scene;
  fs::path paths_dir = fs::path(WIFIXR_SOURCE_DIR) / "tests" / "bench" / "paths";
  fs::path keep;
  bool dome_map = false;
  for (int i = 1; i < argc; ++i) {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--frames") && more)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--warmup") && more)
      warmup = std::max(0, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--eyes") && more &&
             std::sscanf(argv[i + 1], "%ux%u", &eye_w, &eye_h) == 2)
      ++i;
    else if (!std::strcmp(argv[i], "--json") && more)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--exe") && more)
      exe = argv[++i];
    else if (!std::strcmp(argv[i], "--paths") && more)
      paths_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--scene") && more)
      scene = fs::absolute(argv[++i]).string();
    else if (!std::strcmp(argv[i], "--keep") && more)
      keep = argv[++i];
    else if (!std::strcmp(argv[i], "--dome-map"))
      dome_map = true;
    else {
      std::fprintf(
          stderr,
          "usage: bench_walkthrough [--frames N] [--warmup N] [--eyes WxH] [--json OUT.json] [--exe WIFIXR]\n"
          "                         [--paths DIR] [--scene scene.json] [--keep DIR] [--dome-map]\n");
      return 2;
    }
  }
  if (warmup >= frames) {
    std::fprintf(stderr, "bench_walkthrough: --warmup %d leaves no frame of --frames %d to measure\n", warmup,
                 frames);
    return 2;
  }
  const std::string eyes = "2x" + std::to_string(eye_w) + "x" + std::to_string(eye_h);

  // The scene the runs draw (the default campus is generated and baked here on first use, not
  // inside the first timed run), and the domes the interior walk goes through.
  auto manifest = app::scene_or_default(scene.empty() ? std::nullopt : std::optional<fs::path>(scene));
  if (!manifest.ok()) return std::fprintf(stderr, "%s\n", manifest.error().message().c_str()), 1;
  auto loaded = assets::load_scene(*manifest);
  if (!loaded.ok()) return std::fprintf(stderr, "%s\n", loaded.error().message().c_str()), 1;
  auto volume = app::default_scene_volume(*loaded);
  if (!volume.ok()) return std::fprintf(stderr, "%s\n", volume.error().message().c_str()), 1;
  const glm::vec2 origin(glm::vec3(loaded->manifest.view.look_at_enu_m));
  if (dome_map) {
    print_dome_map(*volume, assets::HeightField(loaded->buildings, 2.0f), origin);
    return 0;
  }

  const assets::HeightField buildings(loaded->buildings);
  const char* const kPaths[] = {"exterior", "interior"};
  for (const char* name : kPaths) {
    const fs::path file = paths_dir / (std::string(name) + ".txt");
    const auto heads = path_heads(file);
    if (heads.empty()) return std::fprintf(stderr, "%s: no path samples\n", file.c_str()), 1;
    const auto domes = domes_entered(*volume, origin, heads);
    std::string list;
    for (const auto& d : domes) list += (list.empty() ? "" : ", ") + d;
    int in_buildings = 0;
    for (const glm::vec3& h : heads)
      in_buildings += buildings.height_at(origin.x + h.x, origin.y - h.z) > h.y;
    std::printf("%s path: %zu samples (%d inside buildings), enters %zu domes%s%s\n", name, heads.size(),
                in_buildings, domes.size(), domes.empty() ? "" : ": ", list.c_str());
  }

  // When and under what load: wall times on shared cores depend on the other jobs.
  char date[32] = "";
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  double load[1] = {-1.0};
  if (getloadavg(load, 1) != 1) load[0] = -1.0;

  const fs::path out_dir =
      keep.empty() ? fs::temp_directory_path() / ("bench-walkthrough-" + std::to_string(::getpid())) : keep;
  std::vector<RunResult> results;
  // Per path: the app's default volume (auto: half resolution while an eye is inside the volume
  // box), the volume at one ray per pixel (the baseline of the half resolution), no volume.
  const char* kRuns[] = {"auto", "full", ""};
  for (const char* name : kPaths)
    for (const char* resolution : kRuns) {
      results.push_back(run_walk(exe, scene, paths_dir / (std::string(name) + ".txt"), name, resolution,
                                 frames, warmup, eye_w, eye_h, out_dir));
      if (!results.back().ok) return 1;
      const auto& s = results.back().stats;
      std::fprintf(stderr, "  %s %s: median %.1f ms\n", name,
                   *resolution ? (std::string("volume ") + resolution).c_str() : "no volume", s.median_ms);
    }
  if (keep.empty()) fs::remove_all(out_dir);

  const std::string device = results.front().device.empty() ? "unknown" : results.front().device;
  std::printf(
      "walkthrough on %s, eyes %s, %zu networks, all PTFs, %d frames per run (first %d not counted)\n",
      device.c_str(), eyes.c_str(), volume->layers.networks.size(), frames, warmup);
  std::printf("started %s, 1-minute load average %.2f on %ld cores\n", date, load[0],
              sysconf(_SC_NPROCESSORS_ONLN));
  std::printf("%-9s %-7s %10s %10s %8s %7s %6s\n", "path", "volume", "median ms", "p95 ms", "fps", "frames",
              "half");
  std::ostringstream json;
  json << "{\n  \"device\": \"" << device << "\",\n  \"date_utc\": \"" << date
       << "\",\n  \"load_average_1m\": " << load[0] << ",\n  \"cores\": " << sysconf(_SC_NPROCESSORS_ONLN)
       << ",\n  \"eyes\": \"" << eyes << "\",\n  \"networks\": " << volume->layers.networks.size()
       << ",\n  \"ptf\": \"all\",\n  \"frames_per_run\": " << frames << ",\n  \"warmup_frames\": " << warmup
       << ",\n  \"results\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    std::printf("%-9s %-7s %10.1f %10.1f %8.2f %7d %6d\n", r.path.c_str(),
                r.volume ? r.resolution.c_str() : "off", r.stats.median_ms, r.stats.p95_ms,
                1000.0 / r.stats.median_ms, r.stats.frames, r.half_frames);
    json << "    {\"path\": \"" << r.path << "\", \"eyes\": \"" << eyes
         << "\", \"volume\": " << (r.volume ? "true" : "false");
    if (r.volume)
      json << ", \"volume_resolution\": \"" << r.resolution << "\", \"half_frames\": " << r.half_frames;
    json << ", \"median_ms\": " << r.stats.median_ms << ", \"p95_ms\": " << r.stats.p95_ms
         << ", \"fps\": " << 1000.0 / r.stats.median_ms << ", \"frames\": " << r.stats.frames << "}"
         << (i + 1 < results.size() ? ",\n" : "\n");
  }
  const std::size_t runs = std::size(kRuns);
  json << "  ],\n  \"volume_over_no_volume\": {";
  for (std::size_t p = 0; p < 2; ++p) {
    const double ratio = results[runs * p].stats.median_ms / results[runs * p + 2].stats.median_ms;
    std::printf("%s: median with the volume / without = %.2f\n", kPaths[p], ratio);
    json << (p ? ", " : "") << "\"" << kPaths[p] << "\": " << ratio;
  }
  json << "},\n  \"full_over_auto\": {";
  for (std::size_t p = 0; p < 2; ++p) {
    const double ratio = results[runs * p + 1].stats.median_ms / results[runs * p].stats.median_ms;
    std::printf("%s: median at one ray per pixel / the default (auto) = %.2f\n", kPaths[p], ratio);
    json << (p ? ", " : "") << "\"" << kPaths[p] << "\": " << ratio;
  }
  json << "}\n}\n";
  auto written = write_file_atomic(json_path, json.str());
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
