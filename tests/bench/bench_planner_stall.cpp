// @brief Benchmark: what the Planner tab's jobs cost the frame loop — a synchronous session (the
// AP fit and each what-if inside the frame that asks, as with --planner-in-frame) against a
// background one (the walkthrough's: jobs on the session's worker), side by side in one process
// on the default campus (generated, surveyed and baked on first use).
//
// Usage: bench_planner_stall [--size 64] [--bg-threads 2] [--json bench_planner_stall.json]
// (--bg-threads: the background session's planner threads; the synchronous one uses 2.)
// A frame is: the tab's call (ensure / apply / reset) on the frame that "clicks", the frame
// boundary (apply_planner_frame: poll, and set_layers when a change was accepted), one volume
// pass of --size², submit, wait. Per job (the fit, then five what-ifs) and mode it reports the
// worst whole frame from the click until the result is drawn and the frames that took; in the
// background also the worst frame while the job computes (the worker competes for the cores)
// and the frame that swaps the result in (set_layers). The two modes alternate per job so both
// see the same machine load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "assets/bake/scene_bake.hpp"
#include "assets/generate/default_campus.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "bench_campus.hpp"
#include "common/atomic_file.hpp"
#include "frame_stats.hpp"
#include "panel/planner_session.hpp"
#include "panel/planner_volume.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "scene_volume.hpp"

using namespace wifixr;
using bench::median;
using bench::wall_ms_since;

namespace {}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::uint32_t size = 64;
  std::string json_path = "bench_planner_stall.json";
  int bg_threads = 2;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
      size = std::uint32_t(std::max(16, std::atoi(argv[++i])));
    else if (!std::strcmp(argv[i], "--bg-threads") && i + 1 < argc)
      bg_threads = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_planner_stall [--size N] [--bg-threads N] [--json OUT]\n");
      return 2;
    }
  }
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  if (auto s = assets::ensure_scene_layers(scene->manifest); !s)
    return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
  auto volume = app::default_scene_volume(*scene);
  if (!volume) return std::fprintf(stderr, "%s\n", volume.error().message().c_str()), 1;
  render::FrameRing ring(*ctx);
  render::OffscreenTarget target(*ctx, {size, size});
  const glm::vec3 centre = 0.5f * (scene->buildings.bounds.min + scene->buildings.bounds.max);
  const auto view =
      render::look_at_view(centre + glm::vec3(-420, -520, 300), centre, render::symmetric_fov(55.0f, 1.0f));

  struct Mode {
    const char* name;
    std::unique_ptr<app::PlannerSession> session;
    std::unique_ptr<render::VolumeRenderer> renderer;
    ptf::WifiLayers layers;
    ptf::PtfParams params;
  };
  std::vector<Mode> modes;
  for (bool background : {false, true}) {
    Mode m;
    m.name = background ? "background" : "synchronous";
    app::PlannerSessionOptions o;
    o.background = background;
    if (background) o.threads = bg_threads;
    m.session = std::make_unique<app::PlannerSession>(*scene, volume->layers, o);
    auto r = render::VolumeRenderer::create(*ctx, volume->layers);
    if (!r.ok()) return std::fprintf(stderr, "%s\n", r.error().message().c_str()), 1;
    m.renderer = std::move(r).value();
    m.layers = volume->layers;
    m.params = volume->params;
    modes.push_back(std::move(m));
  }
  double upload_ms = 0.0;  // the last frame's apply_planner_frame re-bind + set_layers recording
  // One frame; `click` runs first (the tab's call inside the ImGui frame). Returns its wall ms.
  const auto frame = [&](Mode& m, const std::function<void()>& click) {
    const auto t0 = std::chrono::steady_clock::now();
    if (click) click();
    ring.begin();
    upload_ms = app::apply_planner_frame(*m.session, ring, *m.renderer, m.layers, m.params).upload_ms;
    m.renderer->record(ring, view, target.ref(), m.params, render::MarchMode::kAccelerated);
    ring.submit();
    ring.wait_all();
    return wall_ms_since(t0);
  };
  std::vector<double> steady(modes.size());
  for (std::size_t i = 0; i < modes.size(); ++i) {
    std::vector<double> t;
    for (int k = 0; k < 8; ++k) t.push_back(frame(modes[i], {}));  // the first ones warm lavapipe up
    t.erase(t.begin(), t.begin() + 3);
    steady[i] = median(t);
  }

  struct Job {
    std::string name;
    std::function<void(app::PlannerSession&)> click;
  };
  std::vector<Job> jobs = {{"AP fit (first opening of the tab)", [](app::PlannerSession& s) { s.ensure(); }}};
  struct Row {
    std::string job;
    double worst_ms[2] = {0, 0};
    double waiting_ms = 0.0;  ///< background: worst frame before the one that swaps the result in
    double swap_ms = 0.0;     ///< background: the frame that applies the result (set_layers)
    double upload_ms = 0.0;   ///< background: of which re-binding and recording set_layers (CPU)
    int frames[2] = {0, 0};
  };
  std::vector<Row> rows;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    Row row{jobs[j].name};
    for (std::size_t i = 0; i < modes.size(); ++i) {
      Mode& m = modes[i];
      const auto before = m.session->outcomes();
      int n = 0;
      double worst = 0.0, last = 0.0, waiting = 0.0;
      bool first = true;
      do {
        waiting = std::max(waiting, last);
        last = frame(
            m, first ? std::function<void()>([&] { jobs[j].click(*m.session); }) : std::function<void()>());
        worst = std::max(worst, last);
        first = false;
        ++n;
      } while (m.session->computing() && n < 100000);
      if (i == 1) {
        row.waiting_ms = waiting;
        row.swap_ms = last;
        row.upload_ms = upload_ms;
      }
      if (m.session->last_failed() && m.session->outcomes() != before)
        return std::fprintf(stderr, "%s: %s: %s\n", m.name, jobs[j].name.c_str(),
                            m.session->message().c_str()),
               1;
      row.worst_ms[i] = worst;
      row.frames[i] = n;
      for (int k = 0; k < 2; ++k) frame(m, {});
    }
    rows.push_back(row);
    if (j == 0) {  // the planner exists now: the what-ifs
      const app::PlannerSession& s = *modes[0].session;
      if (!s.ready() || s.access_points().empty() || !s.layers())
        return std::fprintf(stderr, "no planner or no AP estimates: %s\n", s.message().c_str()), 1;
      const auto& ap = s.access_points().front();
      const std::string key = s.layers()->layers.front().key;
      char add[96], move[96];
      std::snprintf(add, sizeof add, "add Planned 6 %.1f,%.1f 20", ap.position_m.x + 60.0,
                    ap.position_m.y + 30.0);
      std::snprintf(move, sizeof move, "move %s %.1f,%.1f", assets::format_bssid(ap.bssid).c_str(),
                    ap.position_m.x + 40.0, ap.position_m.y);
      const std::string channel =
          "channel " + key + (s.layers()->layers.front().band == assets::Band::k2g4 ? " 3" : " 149");
      const std::string other = s.layers()->layers.size() > 1 ? s.layers()->layers[1].key : key;
      for (const std::string& text : {std::string(add), std::string(move), channel, "disable " + other})
        jobs.push_back({"what-if: " + text, [text](app::PlannerSession& x) { x.apply_text(text); }});
      jobs.push_back({"undo all", [](app::PlannerSession& x) { x.reset(); }});
    }
  }

  std::printf(
      "Planner jobs vs the frame loop, default campus, volume pass %ux%u, background planner threads %d\n"
      "steady frame: synchronous %.1f ms, background %.1f ms\n%-44s %13s %11s %14s %12s %14s %9s %9s\n",
      size, size, bg_threads, steady[0], steady[1], "job", "sync worst ms", "bg worst ms", "bg waiting ms",
      "bg swap ms", "of which set_l", "sync frms", "bg frms");
  std::string json = "{\n  \"size\": " + std::to_string(size) +
                     ",\n  \"background_threads\": " + std::to_string(bg_threads) +
                     ",\n  \"steady_frame_ms\": {\"synchronous\": " + std::to_string(steady[0]) +
                     ", \"background\": " + std::to_string(steady[1]) + "},\n  \"jobs\": [\n";
  double worst[2] = {0, 0};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& x = rows[r];
    std::printf("%-44.44s %13.1f %11.1f %14.1f %12.1f %14.1f %9d %9d\n", x.job.c_str(), x.worst_ms[0],
                x.worst_ms[1], x.waiting_ms, x.swap_ms, x.upload_ms, x.frames[0], x.frames[1]);
    for (int i = 0; i < 2; ++i) worst[i] = std::max(worst[i], x.worst_ms[i]);
    char line[600];
    std::snprintf(
        line, sizeof line,
        "    {\"job\": \"%s\", \"synchronous_worst_frame_ms\": %.2f, \"background_worst_frame_ms\": %.2f, "
        "\"background_worst_waiting_frame_ms\": %.2f, \"background_swap_frame_ms\": %.2f, "
        "\"background_swap_set_layers_ms\": %.2f, "
        "\"synchronous_frames\": %d, \"background_frames\": %d}%s\n",
        x.job.c_str(), x.worst_ms[0], x.worst_ms[1], x.waiting_ms, x.swap_ms, x.upload_ms, x.frames[0],
        x.frames[1], r + 1 < rows.size() ? "," : "");
    json += line;
  }
  char tail[200];
  std::snprintf(tail, sizeof tail,
                "  ],\n  \"worst_frame_ms\": {\"synchronous\": %.2f, \"background\": %.2f}\n}\n", worst[0],
                worst[1]);
  json += tail;
  std::printf("worst frame: synchronous %.1f ms, background %.1f ms (background / synchronous %.3f)\n",
              worst[0], worst[1], worst[1] / std::max(1e-6, worst[0]));
  modes.clear();
  if (auto s = write_file_atomic(json_path, json); !s.ok())
    return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
