// @brief Benchmark: user PTFs — compile time (cold, disk cache, memory cache) of every shipped
// example, and volume-pass time of each example against its built-in equivalent in one process.
//
// Usage: bench_ptf [--size 256] [--frames 3] [--json bench_ptf.json] [--filter NAME]
// Compile: wall ms of PtfCompiler::compile (cold: fresh compiler and empty cache folder; disk: a
// fresh compiler on the filled folder, as the next run; memory: the same compiler again).
// Frames: default campus scene and its five analytic networks, exterior camera, accelerated march;
// process CPU ms (all lavapipe threads) of one volume pass, median of --frames after a warm-up
// frame per pipeline (lavapipe compiles at first draw); built-in and user timed alternately, each
// on its own VolumeRenderer so no timed frame includes a pipeline build.
// Ratio = user / built-in (target <= 1.10). `@march every_sample` PTFs use the reference march.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "assets/generate/default_campus.hpp"
#include "assets/scene/scene.hpp"
#include "bench_campus.hpp"
#include "common/atomic_file.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_compiler.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/scene_renderer.hpp"
#include "render/vk_context.hpp"
#include "render/volume_renderer.hpp"
#include "volume_pass_timing.hpp"

using namespace wifixr;
namespace fs = std::filesystem;

namespace {

struct Example {
  const char* name;
  const char* builtin;  // description of the built-in equivalent
  void (*setup)(ptf::PtfParams&);
};

const Example kExamples[] = {
    {"silhouette", "mix silhouette", [](ptf::PtfParams& p) { ptf::apply_mix(p, ptf::PtfMix::kSilhouette); }},
    {"specular", "mix specular", [](ptf::PtfParams& p) { ptf::apply_mix(p, ptf::PtfMix::kSpecular); }},
    {"intersection", "mix intersection",
     [](ptf::PtfParams& p) { ptf::apply_mix(p, ptf::PtfMix::kIntersection); }},
    {"threshold", "analytic threshold",
     [](ptf::PtfParams& p) {
       p.analytic_mode = int(ptf::AnalyticMode::kThreshold);
       p.threshold_dbm = -67.0f;
     }},
    {"strongest", "analytic strongest",
     [](ptf::PtfParams& p) { p.analytic_mode = int(ptf::AnalyticMode::kStrongest); }},
    {"not_strongest", "analytic not-strongest",
     [](ptf::PtfParams& p) { p.analytic_mode = int(ptf::AnalyticMode::kNotStrongest); }},
    {"cochannel", "intersection same-channel",
     [](ptf::PtfParams& p) {
       ptf::apply_mix(p, ptf::PtfMix::kIntersection);
       p.intersection_same_channel = 1;
     }},
    {"confidence", "mask confidence (grey)",
     [](ptf::PtfParams& p) {
       p.mask_mode = int(ptf::MaskMode::kConfidence);
       p.mask_action = int(ptf::MaskAction::kGrey);
     }},
    {"difference", "analytic difference",
     [](ptf::PtfParams& p) { p.analytic_mode = int(ptf::AnalyticMode::kDifference); }},
    {"builtin_spliced", "mix base (control)", [](ptf::PtfParams&) {}},
};
constexpr std::size_t kShipped = std::size(kExamples) - 1;  // the control is not a file

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured
  std::uint32_t size = 256;
  int frames = 3;
  std::string json_path = "bench_ptf.json";
  std::string filter;  // substring of an example name: time only those frames
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
      size = std::uint32_t(std::max(16, std::atoi(argv[++i])));
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc)
      json_path = argv[++i];
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_ptf [--size N] [--frames N] [--json OUT] [--filter NAME]\n");
      return 2;
    }
  }
  const fs::path examples = fs::path(WIFIXR_SOURCE_DIR) / "ptf" / "examples";
  const fs::path cache = fs::temp_directory_path() / ("bench_ptf_cache_" + std::to_string(::getpid()));
  fs::remove_all(cache);

  // Compile times.
  std::string json = "{\n  \"compile_ms\": [\n";
  std::printf("compile ms (wall)\n%-14s %8s %8s %8s\n", "example", "cold", "disk", "memory");
  std::vector<ptf::CompiledPtf> compiled;
  for (std::size_t i = 0; i < kShipped; ++i) {
    auto src = ptf::load_ptf_source((examples / (std::string(kExamples[i].name) + ".ptf.glsl")).string());
    if (!src.ok()) {
      std::fprintf(stderr, "%s\n", src.error().message().c_str());
      return 1;
    }
    ptf::PtfCompiler cold(render::volume_ptf_host(), cache);
    auto a = cold.compile(*src);
    auto c = cold.compile(*src);
    ptf::PtfCompiler next_run(render::volume_ptf_host(), cache);
    auto b = next_run.compile(*src);
    if (!a.ok() || !b.ok() || !c.ok() || a->cache != ptf::CacheHit::kNone ||
        b->cache != ptf::CacheHit::kDisk || c->cache != ptf::CacheHit::kMemory) {
      std::fprintf(stderr, "%s: unexpected compile/cache outcome\n", kExamples[i].name);
      return 1;
    }
    std::printf("%-14s %8.1f %8.2f %8.3f\n", kExamples[i].name, a->milliseconds, b->milliseconds,
                c->milliseconds);
    char row[200];
    std::snprintf(
        row, sizeof row, "    {\"example\": \"%s\", \"cold\": %.2f, \"disk\": %.3f, \"memory\": %.4f}%s\n",
        kExamples[i].name, a->milliseconds, b->milliseconds, c->milliseconds, i + 1 < kShipped ? "," : "");
    json += row;
    compiled.push_back(std::move(a).value());
  }
  // Control: the built-in PTF itself through the run-time path (`return ptf_builtin(s);`), so the
  // table separates what the compile path costs from what a PTF's code costs.
  {
    auto src = ptf::parse_ptf_source("builtin_spliced.ptf.glsl",
                                     "// The built-in PTF through the run-time compiler.\n"
                                     "PtfOutput ptf_user(PtfSample s) { return ptf_builtin(s); }\n");
    ptf::PtfCompiler compiler(render::volume_ptf_host(), {});
    auto c = src.ok() ? compiler.compile(*src) : Result<ptf::CompiledPtf>(src.error());
    if (!c.ok()) return std::fprintf(stderr, "%s\n", c.error().message().c_str()), 1;
    compiled.push_back(std::move(c).value());
  }
  fs::remove_all(cache);
  json += "  ],\n  \"frames\": [\n";

  // Frame times.
  auto campus = bench::open_default_campus();
  if (!campus.ok()) return std::fprintf(stderr, "%s\n", campus.error().message().c_str()), 1;
  assets::Scene* scene = &campus->scene;
  render::VulkanContext* ctx = campus->ctx.get();
  const auto layers = ptf::default_campus_networks();
  render::SceneRenderer scene_renderer(*ctx, *scene);
  // Two renderers: one keeps the built-in pipeline, the other takes each user PTF once, so no
  // timed frame includes a pipeline build (lavapipe compiles at the first draw). The built-in
  // keeps its generic pipeline (no feature variants), as user PTFs have no variants either.
  render::VolumeOptions generic;
  generic.variants = render::VolumeOptions::Variants::kOff;
  auto builtin_volume = render::VolumeRenderer::create(*ctx, layers, generic);
  auto user_volume = render::VolumeRenderer::create(*ctx, layers, generic);
  if (!builtin_volume.ok()) return std::fprintf(stderr, "%s\n", builtin_volume.error().message().c_str()), 1;
  if (!user_volume.ok()) return std::fprintf(stderr, "%s\n", user_volume.error().message().c_str()), 1;
  render::FrameRing ring(*ctx);
  render::OffscreenTarget target(*ctx, {size, size});
  const auto view = render::look_at_view({-420, -520, 300}, {0, 0, 0}, render::symmetric_fov(55.0f, 1.0f));
  ring.begin();
  scene_renderer.record(ring, view, target.ref());
  ring.submit();
  ring.wait_all();
  const auto pass_ms = [&](render::VolumeRenderer& volume, const ptf::PtfParams& p) {
    return bench::volume_pass_cpu_ms(ring, volume, view, target.ref(), p, render::MarchMode::kAccelerated);
  };
  std::printf("\nvolume pass CPU ms, %ux%u, 5 networks, exterior\n%-14s %-26s %9s %9s %7s\n", size, size,
              "example", "built-in equivalent", "built-in", "user", "ratio");
  bool first_row = true;
  for (std::size_t i = 0; i < std::size(kExamples); ++i) {
    if (std::string(kExamples[i].name).find(filter) == std::string::npos) continue;
    ptf::PtfParams p = ptf::default_params(layers);
    kExamples[i].setup(p);
    std::vector<ptf::ParamValue> values;
    for (const auto& d : compiled[i].source.params) values.push_back(d.default_value);
    ptf::write_user_params(p, compiled[i].source.params, values);
    std::vector<double> builtin, user;
    if (auto s = (*user_volume)->set_user_ptf(ring, compiled[i]); !s.ok())
      return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
    for (int f = -1; f < frames; ++f) {  // f = -1: warm-up of both pipelines
      const double tb = pass_ms(**builtin_volume, p);
      const double tu = pass_ms(**user_volume, p);
      if (f >= 0) {
        builtin.push_back(tb);
        user.push_back(tu);
      }
    }
    std::sort(builtin.begin(), builtin.end());
    std::sort(user.begin(), user.end());
    const double mb = builtin[builtin.size() / 2], mu = user[user.size() / 2];
    std::printf(
        "%-14s %-26s %9.1f %9.1f %7.3f%s\n", kExamples[i].name, kExamples[i].builtin, mb, mu, mu / mb,
        compiled[i].source.march == ptf::MarchHint::kEverySample ? "  (every_sample: reference march)" : "");
    char row[300];
    std::snprintf(row, sizeof row,
                  "%s    {\"example\": \"%s\", \"builtin\": \"%s\", \"builtin_ms\": %.2f, \"user_ms\": %.2f, "
                  "\"ratio\": %.4f}",
                  first_row ? "" : ",\n", kExamples[i].name, kExamples[i].builtin, mb, mu, mu / mb);
    first_row = false;
    json += row;
  }
  json += "\n  ],\n  \"size\": " + std::to_string(size) +
          ",\n  \"frames_per_case\": " + std::to_string(frames) + "\n}\n";
  if (auto s = write_file_atomic(json_path, json); !s.ok())
    return std::fprintf(stderr, "%s\n", s.error().message().c_str()), 1;
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
