// @brief Benchmark: time per frame of the four scene passes on the default campus, mono and stereo.
//
// Usage: bench_scene_passes [--frames N] [--json OUT.json]
// Prints, for 1024x1024 and 2x(1440x1600), the median and mean wall time per frame (recording,
// submission and GPU completion), each pass alone and all four together; the stereo/mono ratio
// is the cost of the second eye. Wall time includes the driver: on lavapipe that is CPU work.
// Two cameras (the manifest's overview and a planner's eye on the avenue); the passes with trees
// also run with tree culling off (`*_unculled`), its baseline.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>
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
};

struct Figure {
  double median_ms, mean_ms;
  double
      cpu_median_ms;  ///< process CPU time (lavapipe's threads included): steadier than wall on shared cores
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
  std::vector<double> times, cpu;
  for (int f = -2; f < frames; ++f) {  // two warm-up frames
    const auto t0 = Clock::now();
    const double c0 = bench::cpu_ms_now();
    ring.begin();
    for (std::uint32_t v = 0; v < c.views; ++v) {
      const glm::vec3 eye = eye0 + glm::vec3((float(v) - 0.5f) * 0.064f, 0.0f, 0.0f);
      auto view = render::look_at_view(eye, target, render::symmetric_fov(90.0f, aspect));
      renderer.record(ring, view, targets[v].ref(), c.passes);
    }
    ring.submit();
    ring.wait_all();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (f >= 0) times.push_back(ms), cpu.push_back(bench::cpu_ms_now() - c0);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  return {times[times.size() / 2], std::accumulate(times.begin(), times.end(), 0.0) / double(times.size()),
          cpu[cpu.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 20;
  std::string json_path = "bench_scene_passes.json";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_scene_passes [--frames N] [--json OUT.json]\n");
      return 2;
    }
  }
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  render::SceneRenderer renderer(*ctx, *scene);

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
      cases.push_back({mono, 1024, 1024, 1, passes, name, true, walk});
      cases.push_back({stereo, 1440, 1600, 2, passes, name, true, walk});
      if (passes.trees) {  // the same passes drawing every tree: the baseline of tree culling
        cases.push_back({mono, 1024, 1024, 1, passes, name + "_unculled", false, walk});
        cases.push_back({stereo, 1440, 1600, 2, passes, name + "_unculled", false, walk});
      }
    }

  std::printf("scene passes on %s, %zu buildings triangles, %zu trees, %d frames per case\n",
              ctx->properties().deviceName, scene->buildings.triangle_count(), scene->trees.size(), frames);
  std::printf("%-24s %-16s %12s %12s %12s\n", "target", "passes", "median ms", "mean ms", "cpu ms");
  std::string json = "{\n  \"device\": \"" + std::string(ctx->properties().deviceName) +
                     "\",\n  \"frames\": " + std::to_string(frames) + ",\n  \"results\": [\n";
  double mono_all = 0, stereo_all = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const Figure fig = run_case(*ctx, renderer, *scene, c, frames);
    std::printf("%-24s %-16s %12.2f %12.2f %12.2f\n", c.name.c_str(), c.passes_name.c_str(), fig.median_ms,
                fig.mean_ms, fig.cpu_median_ms);
    if (c.passes_name == "all" && !c.walk) (c.views == 1 ? mono_all : stereo_all) = fig.median_ms;
    char line[256];
    std::snprintf(line, sizeof line,
                  "    {\"target\": \"%s\", \"passes\": \"%s\", \"median_ms\": %.3f, \"mean_ms\": %.3f, "
                  "\"cpu_median_ms\": %.3f}%s\n",
                  c.name.c_str(), c.passes_name.c_str(), fig.median_ms, fig.mean_ms, fig.cpu_median_ms,
                  i + 1 < cases.size() ? "," : "");
    json += line;
  }
  const double ratio = stereo_all / mono_all;
  std::printf("stereo 2x(1440x1600) / mono 1024x1024, all passes: %.2fx (pixel ratio %.2fx)\n", ratio,
              2.0 * 1440 * 1600 / (1024.0 * 1024.0));
  json += "  ],\n  \"stereo_over_mono_all\": " + std::to_string(ratio) + "\n}\n";
  auto written = write_file_atomic(json_path, json);
  if (!written.ok()) return std::fprintf(stderr, "%s\n", written.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
