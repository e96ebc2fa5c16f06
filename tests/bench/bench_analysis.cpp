// @brief Planner benchmark on the default campus (generated, surveyed and baked on first use):
// all-network metrics, the AP fit, and what-if updates (apply + metrics), in ms, on 1 and 2
// threads side by side. The target: a what-if update within a second on 2 cores.
// Then the walkthrough's whole update as the Planner tab runs it (2 threads): the session's
// apply (what-if + metrics + the volume's layers) and the volume's re-upload on a headless
// Vulkan device (lavapipe here), each against the plain metrics as the baseline ratio.
// usage: bench_analysis [--json FILE] [--reps N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <vector>

#include "assets/analysis/planner.hpp"
#include "assets/bake/scene_bake.hpp"
#include "assets/generate/default_campus.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "panel/planner_session.hpp"
#include "render/frame_ring.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "scene_volume.hpp"

using namespace wifixr::assets;
using Clock = std::chrono::steady_clock;

namespace {

double median_ms(int reps, const std::function<void()>& fn) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path = "bench_analysis.json";
  int reps = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
  }
  auto manifest = ensure_default_campus();
  if (!manifest) return std::fprintf(stderr, "%s\n", manifest.error().message().c_str()), 1;
  auto scene = load_scene(*manifest);
  if (!scene) return std::fprintf(stderr, "%s\n", scene.error().message().c_str()), 1;
  if (auto s = ensure_scene_layers(scene->manifest); !s)
    return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
  auto layers = read_layers(*scene->manifest.layers);
  auto survey = read_surveys(scene->manifest.survey->files, {});
  if (!layers || !survey)
    return std::fprintf(stderr, "cannot read the default campus's layers or survey\n"), 1;
  std::printf("default campus: %zu networks, %d x %d cells of %.1f m, %zu samples\n", layers->layers.size(),
              layers->grid.nx, layers->grid.ny, layers->grid.cell_m, survey->samples.size());

  struct Row {
    const char* what;
    double ms[2];
  };
  std::vector<Row> rows;
  std::optional<Planner> planners[2];
  double fit_ms[2];
  for (int t = 1; t <= 2; ++t) {
    const auto t0 = Clock::now();
    auto p = Planner::create(*scene, *layers, Requirements{}, &survey->samples, t);
    fit_ms[t - 1] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (!p) return std::fprintf(stderr, "%s\n", p.error().message().c_str()), 1;
    planners[t - 1] = std::move(p.value());
  }
  rows.push_back({"planner setup incl. AP fit", {fit_ms[0], fit_ms[1]}});
  const Planner& p2 = *planners[1];
  const ApEstimate& ap = p2.access_points().front();
  std::vector<std::pair<const char*, std::vector<WhatIf>>> cases;
  {
    WhatIf w;
    w.kind = WhatIf::Kind::kSetChannel;
    w.network = p2.layers().layers.front().key;
    w.channel = p2.layers().layers.front().band == Band::k2g4 ? 11 : 149;
    cases.push_back({"what-if: channel change + metrics", {w}});
    WhatIf m;
    m.kind = WhatIf::Kind::kMoveAp;
    m.bssid = ap.bssid;
    m.position_m = ap.position_m + glm::dvec2(40.0, 0.0);
    cases.push_back({"what-if: move an AP + metrics", {m}});
    WhatIf v;
    v.kind = WhatIf::Kind::kAddAp;
    v.ssid = "Planned";
    v.channel = 6;
    cases.push_back({"what-if: add a virtual AP + metrics", {v}});
  }
  Row metrics{"metrics, all networks", {0, 0}};
  for (int t = 0; t < 2; ++t)
    metrics.ms[t] = median_ms(reps, [&] { (void)planners[t]->metrics(planners[t]->layers()); });
  rows.push_back(metrics);
  for (const auto& [name, change] : cases) {
    Row r{name, {0, 0}};
    for (int t = 0; t < 2; ++t) {
      r.ms[t] = median_ms(reps, [&] {
        auto changed = planners[t]->apply(change);
        if (!changed) std::fprintf(stderr, "%s\n", changed.error().message().c_str()), std::exit(1);
        (void)planners[t]->metrics(*changed);
      });
    }
    rows.push_back(r);
  }
  // The walkthrough's update path (Planner tab → volume), 2 threads.
  struct Walk {
    const char* what;
    double ms;
  };
  std::vector<Walk> walk;
  {
    auto volume = wifixr::app::default_scene_volume(*scene);
    if (!volume) return std::fprintf(stderr, "%s\n", volume.error().message().c_str()), 1;
    wifixr::app::PlannerSession session(*scene, volume->layers);
    if (!session.ensure()) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
    const glm::dvec2 at = p2.access_points().front().position_m + glm::dvec2(60.0, 30.0);
    char add[96];
    std::snprintf(add, sizeof add, "add Planned 6 %.1f,%.1f 20", at.x, at.y);
    const std::string disable = "disable " + p2.layers().layers.front().key;
    std::optional<wifixr::ptf::WifiLayers> next;
    for (const std::string& text : {std::string(add), disable}) {
      std::vector<double> t;
      for (int r = 0; r < reps; ++r) {
        session.reset();  // not timed: back to the base layers
        const auto t0 = Clock::now();
        if (!session.apply_text(text)) return std::fprintf(stderr, "%s\n", session.message().c_str()), 1;
        t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      std::sort(t.begin(), t.end());
      const double ms = t[t.size() / 2];
      next = session.take_volume_layers();
      walk.push_back({text.rfind("add", 0) == 0 ? "session: add a virtual AP (what-if+metrics+layers)"
                                                : "session: disable a network (what-if+metrics+layers)",
                      ms});
    }
    auto ctx = wifixr::render::VulkanContext::create_standalone({});
    if (!ctx) {
      std::fprintf(stderr, "no Vulkan device (%s): volume upload not measured\n",
                   ctx.error().message().c_str());
    } else {
      auto renderer = wifixr::render::VolumeRenderer::create(**ctx, volume->layers);
      if (!renderer) return std::fprintf(stderr, "%s\n", renderer.error().message().c_str()), 1;
      wifixr::render::FrameRing frames(**ctx, 2);
      walk.push_back({"volume set_layers (tiles + upload, GPU done)", median_ms(reps, [&] {
                        frames.begin();
                        if (auto st = (*renderer)->set_layers(frames, *next); !st)
                          std::fprintf(stderr, "%s\n", st.error().message().c_str()), std::exit(1);
                        frames.submit();
                        frames.wait_all();
                      })});
    }
  }

  std::printf("\n%-40s %12s %12s %8s\n", "step (median of reps)", "1 thread ms", "2 threads ms", "ratio");
  std::ofstream json(json_path);
  json << "{\"networks\": " << layers->layers.size() << ", \"cells\": " << layers->grid.count()
       << ", \"access_points\": " << p2.access_points().size() << ", \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::printf("%-40s %12.1f %12.1f %8.2f\n", rows[i].what, rows[i].ms[0], rows[i].ms[1],
                rows[i].ms[0] / rows[i].ms[1]);
    json << "  {\"what\": \"" << rows[i].what << "\", \"ms_1_thread\": " << rows[i].ms[0]
         << ", \"ms_2_threads\": " << rows[i].ms[1] << "}" << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "], \"walkthrough_update_2_threads\": [\n";
  std::printf("\n%-52s %10s %14s\n", "walkthrough update (2 threads, median)", "ms", "/ metrics");
  for (std::size_t i = 0; i < walk.size(); ++i) {
    std::printf("%-52s %10.1f %14.2f\n", walk[i].what, walk[i].ms, walk[i].ms / metrics.ms[1]);
    json << "  {\"what\": \"" << walk[i].what << "\", \"ms\": " << walk[i].ms << "}"
         << (i + 1 < walk.size() ? ",\n" : "\n");
  }
  json << "]}\n";
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
