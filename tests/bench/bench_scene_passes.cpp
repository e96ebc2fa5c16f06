// @brief Benchmark: time per frame of the four scene passes on the default campus, mono and stereo.
//
// Usage: bench_scene_passes [--frames N] [--json OUT.json] [--filter SUBSTRING]
// Prints, for 1024x1024 and 2x(1440x1600), the median and mean wall time per frame (recording,
// submission and GPU completion), each pass alone and all four together; the stereo/mono ratio
// is the cost of the second eye. Wall time includes the driver: on lavapipe that is CPU work.
// Two cameras (the manifest's overview and a planner's eye on the avenue); the passes with trees
// also run right after with every tree as the mesh (`*_nolod`, the baseline of the tree cards)
// and with tree culling off (`*_unculled`, its baseline). Columns: process CPU time, and the
// trees drawn as meshes / cards in the first view. Then per target the ratios LOD on / off and
// all passes / (buildings + map), issue 17's target. --filter keeps the cases whose
// "target/passes" contains SUBSTRING.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "bench_campus.hpp"
#include "common/atomic_file.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/vk_context.hpp"
#include "volume_pass_timing.hpp"

using namespace wifixr;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
  std::string name;
  std::uint32_t width, height, views;
  render::ScenePasses passes;
  std::string passes_name;
  bool cull_trees = true;  ///< false: every tree drawn, the baseline of tree culling
  bool walk = false;       ///< a planner's eye on the avenue instead of the manifest's overview
  bool tree_lod = true;    ///< false: every tree as the mesh (no impostor cards), the LOD's baseline
};

struct Figure {
  double median_ms, mean_ms;
  double
      cpu_median_ms;  ///< process CPU time (lavapipe's threads included): steadier than wall on shared cores
  render::SceneStats stats;  ///< of the last frame's first view
};

Figure run_case(render::VulkanContext& ctx, render::SceneRenderer& renderer, const assets::Scene& scene,
                const Case& c, int frames) {
  std::vector<render::OffscreenTarget> targets;
  for (std::uint32_t v = 0; v < c.views; ++v) targets.emplace_back(ctx, VkExtent2D{c.width, c.height});
  render::FrameRing ring(ctx, 2, 256 * 1024);
  const auto& mv = scene.manifest.view;
  const glm::vec3 eye0 = c.walk ? glm::vec3(8.0f, -200.0f, 1.7f) : glm::vec3(mv.eye_enu_m);
  const glm::vec3 target = c.walk ? glm::vec3(-30.0f, -87.0f, 12.0f) : glm::vec3(mv.look_at_enu_m);
  const float aspect = float(c.width) / float(c.height);
  renderer.set_tree_culling(c.cull_trees);
  renderer.set_tree_lod({c.tree_lod, render::TreeLod{}.switch_px});
  std::vector<double> times, cpu;
  render::SceneStats stats;
  for (int f = -2; f < frames; ++f) {  // two warm-up frames
    const auto t0 = Clock::now();
    const double c0 = bench::cpu_ms_now();
    ring.begin();
    for (std::uint32_t v = 0; v < c.views; ++v) {
      const glm::vec3 eye = eye0 + glm::vec3((float(v) - 0.5f) * 0.064f, 0.0f, 0.0f);
      auto view = render::look_at_view(eye, target, render::symmetric_fov(90.0f, aspect));
      renderer.record(ring, view, targets[v].ref(), c.passes);
      if (v == 0) stats = renderer.last_stats();
    }
    ring.submit();
    ring.wait_all();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (f >= 0) times.push_back(ms), cpu.push_back(bench::cpu_ms_now() - c0);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  return {times[times.size() / 2], std::accumulate(times.begin(), times.end(), 0.0) / double(times.size()),
          cpu[cpu.size() / 2], stats};
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 20;
  std::string json_path = "bench_scene_passes.json";
  std::string filter;  // only the cases whose "target/passes" contains it
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: bench_scene_passes [--frames N] [--json OUT.json] [--filter TARGET/PASSES]\n");
      return 2;
    }
  }
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  const auto built0 = Clock::now();
  render::SceneRenderer renderer(*ctx, *scene);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - built0).count();

  const std::vector<std::pair<std::string, render::ScenePasses>> pass_sets = {
      {"sky", {true, false, false, false}},
      {"buildings", {false, true, false, false}},
      {"map", {false, false, true, false}},
      {"trees", {false, false, false, true}},
      {"all", {true, true, true, true}}};
  std::vector<Case> cases;
  for (const bool walk : {false, true})
    for (auto& [name, passes] : pass_sets) {
      const std::string mono = walk ? "walk_mono_1024x1024" : "mono_1024x1024";
      const std::string stereo = walk ? "walk_stereo_2x1440x1600" : "stereo_2x1440x1600";
      for (const auto& [target, w, h, views] :
           {std::tuple{mono, 1024u, 1024u, 1u}, {stereo, 1440u, 1600u, 2u}}) {
        cases.push_back({target, w, h, views, passes, name, true, walk});
        if (passes.trees) {
          // Right after, the same passes with every tree as the mesh (the baseline of the LOD),
          // then drawing every tree (the baseline of tree culling).
          cases.push_back({target, w, h, views, passes, name + "_nolod", true, walk, false});
          cases.push_back({target, w, h, views, passes, name + "_unculled", false, walk});
        }
      }
    }
  std::erase_if(
      cases, [&](const Case& c) { return (c.name + "/" + c.passes_name).find(filter) == std::string::npos; });

  std::printf(
      "scene passes on %s, %zu buildings triangles, %zu trees (%zu triangles each), %d frames per case\n",
      ctx->properties().deviceName, scene->buildings.triangle_count(), scene->trees.size(),
      scene->tree_model.triangle_count(), frames);
  std::printf("SceneRenderer built in %.1f ms (uploads, pipelines, tree captures)\n", build_ms);
  std::printf("%-24s %-16s %10s %10s %10s %8s %8s\n", "target", "passes", "median ms", "mean ms", "cpu ms",
              "meshes", "cards");
  std::string json = "{\n  \"device\": \"" + std::string(ctx->properties().deviceName) +
                     "\",\n  \"frames\": " + std::to_string(frames) +
                     ",\n  \"tree_lod_switch_px\": " + std::to_string(render::TreeLod{}.switch_px) +
                     ",\n  \"renderer_build_ms\": " + std::to_string(build_ms) + ",\n  \"results\": [\n";
  std::map<std::string, Figure> figures;  // "target/passes"
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const Figure fig = run_case(*ctx, renderer, *scene, c, frames);
    figures[c.name + "/" + c.passes_name] = fig;
    std::printf("%-24s %-16s %10.2f %10.2f %10.2f %8u %8u\n", c.name.c_str(), c.passes_name.c_str(),
                fig.median_ms, fig.mean_ms, fig.cpu_median_ms, fig.stats.tree_meshes, fig.stats.tree_cards);
    char line[320];
    std::snprintf(line, sizeof line,
                  "    {\"target\": \"%s\", \"passes\": \"%s\", \"median_ms\": %.3f, \"mean_ms\": %.3f, "
                  "\"cpu_median_ms\": %.3f, \"tree_meshes\": %u, \"tree_cards\": %u}%s\n",
                  c.name.c_str(), c.passes_name.c_str(), fig.median_ms, fig.mean_ms, fig.cpu_median_ms,
                  fig.stats.tree_meshes, fig.stats.tree_cards, i + 1 < cases.size() ? "," : "");
    json += line;
  }
  json += "  ],\n  \"ratios\": [\n";
  // Per target: LOD on / off (trees, all), and all passes over buildings + map (issue 17's target:
  // at most 4x at 1024²), on the median wall time and on the median process CPU time.
  std::printf("\n%-24s %-28s %10s %10s\n", "target", "ratio", "wall", "cpu");
  bool first = true;
  for (const char* target :
       {"mono_1024x1024", "stereo_2x1440x1600", "walk_mono_1024x1024", "walk_stereo_2x1440x1600"}) {
    auto fig = [&](const std::string& passes) -> const Figure* {
      auto it = figures.find(std::string(target) + "/" + passes);
      return it == figures.end() ? nullptr : &it->second;
    };
    auto report = [&](const std::string& name, const Figure* num, const Figure* a, const Figure* b) {
      if (!num || !a) return;
      const double wall = num->median_ms / (a->median_ms + (b ? b->median_ms : 0.0));
      const double cpu = num->cpu_median_ms / (a->cpu_median_ms + (b ? b->cpu_median_ms : 0.0));
      std::printf("%-24s %-28s %9.2fx %9.2fx\n", target, name.c_str(), wall, cpu);
      json += std::string(first ? "" : ",\n") + "    {\"target\": \"" + target + "\", \"ratio\": \"" + name +
              "\", \"wall\": " + std::to_string(wall) + ", \"cpu\": " + std::to_string(cpu) + "}";
      first = false;
    };
    report("trees_lod_over_nolod", fig("trees"), fig("trees_nolod"), nullptr);
    report("all_lod_over_nolod", fig("all"), fig("all_nolod"), nullptr);
    if (fig("buildings") && fig("map")) {
      report("all_over_buildings_map", fig("all"), fig("buildings"), fig("map"));
      report("all_nolod_over_buildings_map", fig("all_nolod"), fig("buildings"), fig("map"));
    }
  }
  json += "\n  ]";
  if (figures.count("mono_1024x1024/all") && figures.count("stereo_2x1440x1600/all")) {
    const double ratio =
        figures["stereo_2x1440x1600/all"].median_ms / figures["mono_1024x1024/all"].median_ms;
    std::printf("stereo 2x(1440x1600) / mono 1024x1024, all passes: %.2fx (pixel ratio %.2fx)\n", ratio,
                2.0 * 1440 * 1600 / (1024.0 * 1024.0));
    json += ",\n  \"stereo_over_mono_all\": " + std::to_string(ratio);
  }
  json += "\n}\n";
  auto written = write_file_atomic(json_path, json);
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
