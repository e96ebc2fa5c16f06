// @brief `wifixr report --scene S --out DIR`: the planner's answers as JSON, CSV, PNG maps,
// volume snapshots and one self-contained HTML page, in three stages: compute (planner and
// metrics), figures (maps and snapshots), page (sections filled into the page template).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "assets/analysis/planner.hpp"
#include "assets/analysis/report.hpp"
#include "assets/bake/scene_bake.hpp"
#include "assets/survey/wigle_reader.hpp"
#include "command.hpp"
#include "common/atomic_file.hpp"
#include "headless_render.hpp"
#include "ptf/analytic_layers.hpp"
#include "render/baked_layers_input.hpp"
#include "scene_volume.hpp"

namespace wifixr::app {
namespace {

namespace fs = std::filesystem;

struct Args {
  std::string scene;
  std::string out;
  std::string requirements;
  std::string pins;
  std::vector<std::string> what_if;
  bool no_suggestion = false;
  bool no_snapshots = false;
  std::uint32_t snapshot_width = 640, snapshot_height = 400;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

assets::ReportTable metrics_table(const assets::Metrics& m) {
  assets::ReportTable t{{"network", "covered m²", "covered %", "largest hole m²"}, {}};
  for (const auto& n : m.networks)
    t.rows.push_back({n.key, fmt("%.0f", n.covered_area_m2), fmt("%.1f", 100 * n.covered_share),
                      fmt("%.0f", n.largest_hole_area_m2)});
  return t;
}

assets::ReportTable channel_table(const assets::Metrics& m) {
  assets::ReportTable t{{"channel", "networks", "overlap m²", "worst count", "over target m²"}, {}};
  for (const auto& c : m.channels) {
    std::string nets;
    for (const auto& n : c.networks) nets += (nets.empty() ? "" : ", ") + n;
    t.rows.push_back({std::string(assets::band_name(c.band)) + " ch" + std::to_string(c.channel), nets,
                      fmt("%.0f", c.overlap_area_m2), std::to_string(c.worst_count),
                      fmt("%.0f", c.over_target_area_m2)});
  }
  return t;
}

assets::ReportTable access_point_table(const std::vector<assets::ApEstimate>& aps) {
  assets::ReportTable t{
      {"BSSID", "SSID", "channel", "east m", "north m", "± m", "P(1 m) dBm", "exponent", "samples"}, {}};
  for (const auto& ap : aps)
    t.rows.push_back({assets::format_bssid(ap.bssid), ap.ssid, std::to_string(ap.channel),
                      fmt("%.1f", ap.position_m.x), fmt("%.1f", ap.position_m.y),
                      fmt("%.1f", ap.uncertainty_m), fmt("%.1f", ap.p1m_dbm), fmt("%.2f", ap.exponent),
                      std::to_string(ap.samples)});
  return t;
}

// The summary's paragraphs: the scene and grid, the requirements, dead zones and overlap.
std::vector<assets::ReportParagraph> summary_paragraphs(const assets::Scene& scene,
                                                        const assets::BakedLayers& L,
                                                        const assets::Requirements& req,
                                                        const assets::Metrics& before) {
  return {
      {{"Scene "},
       {scene.manifest.name, true},
       {"; " + std::to_string(L.layers.size()) + " networks on a " + std::to_string(L.grid.nx) + " × " +
        std::to_string(L.grid.ny) + " grid of " + fmt("%.1f", L.grid.cell_m) + " m cells."}},
      {{"Requirements: covered at ≥ " + fmt("%.0f", req.covered_dbm()) + " dBm (coverage " +
        fmt("%.0f", req.coverage_dbm) + " dBm, SNR ≥ " + fmt("%.0f", req.min_snr_db) + " dB over a " +
        fmt("%.0f", req.noise_floor_dbm) + " dBm noise floor); contention above " +
        fmt("%.0f", req.contention_dbm) + " dBm, at most " + std::to_string(req.max_aps_per_channel) +
        " access points per channel; region area " + fmt("%.0f", before.region_area_m2) + " m²."}},
      {{"Dead zones:", true},
       {" " + fmt("%.0f", before.dead_zone_area_m2) + " m² (" + fmt("%.1f", 100 * before.dead_zone_share) +
        " %), largest " + fmt("%.0f", before.largest_dead_zone_area_m2) + " m²; " +
        fmt("%.0f", before.dead_zone_untrusted_area_m2) + " m² of it is far from any sample. "},
       {"Co-channel overlap:", true},
       {" " + fmt("%.0f", assets::total_overlap_area_m2(before)) + " m²."}},
  };
}

// The overlap map as one volume layer: −100 dBm where fewer than two contending networks are
// audible, −100 + 15·count where `count` ≥ 2 are (so with iso −78 dBm and 1 dB/m the surface
// stands 8 m high over two, 23 m over three).
ptf::WifiLayers contention_layers(const assets::BakedLayers& L, const assets::Metrics& m) {
  ptf::WifiLayers w;
  w.origin_enu_m = {float(L.grid.x0_m), float(L.grid.y0_m)};
  w.cell_m = float(L.grid.cell_m);
  w.nx = std::uint32_t(L.grid.nx);
  w.ny = std::uint32_t(L.grid.ny);
  ptf::NetworkLayer n;
  n.name = "co-channel contention";
  n.color = {1.0f, 0.08f, 0.05f};
  n.values_dbm.resize(L.grid.count(), -100.0f);
  for (std::size_t k = 0; k < n.values_dbm.size() && k < m.overlap.size(); ++k)
    if (m.overlap[k] >= 2) n.values_dbm[k] = std::min(-10.0f, -100.0f + 15.0f * float(m.overlap[k]));
  w.networks.push_back(std::move(n));
  return w;
}

ptf::PtfParams contention_params(const ptf::WifiLayers& w) {
  ptf::PtfParams p = ptf::default_params(w);
  p.iso_dbm = -78.0f;
  p.falloff_db_per_m = 1.0f;
  p.box_bottom_m = 0.0f;
  p.box_top_m = 80.0f;
  const auto& v = w.networks[0].values_dbm;
  p.networks[0].enabled = *std::max_element(v.begin(), v.end()) > -100.0f ? 1 : 0;  // none: an empty volume
  return p;
}

// --out as a folder path without a trailing slash, so its parent and name are both known.
fs::path output_folder(const std::string& out) {
  fs::path p = fs::absolute(fs::path(out)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// Moves every file of `from` into `to` (created when missing), each by rename(), replacing
// files of the same name; `to`'s other files stay. The renames cannot fail half way for want of
// space, since `from` is a sibling on the same file system.
Status move_files_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) return fail(to.string(), "cannot create folder: " + ec.message());
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(from, ec)) files.push_back(e.path());
  if (ec) return fail(from.string(), "cannot list the new report: " + ec.message());
  for (const auto& f : files) {
    fs::rename(f, to / f.filename(), ec);
    if (ec) return fail((to / f.filename()).string(), "cannot move the new file into place: " + ec.message());
  }
  return Ok{};
}

// Stage 1, compute: the scene, its layers and survey, the planner, and the metrics before and
// after the what-if changes (`req` and `changes` are filled by run() first, from the options).
// Filled in place: the planner is built from the scene it holds.
struct Computed {
  fs::path manifest;
  std::optional<assets::Scene> scene;
  assets::Requirements req;
  std::vector<assets::WhatIf> changes;
  std::optional<assets::Survey> survey;
  std::optional<assets::Planner> planner;
  std::optional<assets::Metrics> before;
  std::optional<assets::BakedLayers> after_layers;
  std::optional<assets::Metrics> after;
  std::optional<fs::path> pins_file;  ///< the pins read (none: the scene folder has no pins.geojson)
  std::vector<assets::Pin> pins;
};

// The pins: --pins FILE (which must exist), else the scene folder's pins.geojson when there is
// one. A broken file fails the report (before anything is written), naming file, line or feature.
Status read_report_pins(const Args& a, Computed& c) {
  const bool given = !a.pins.empty();
  const fs::path file = given ? fs::path(a.pins) : assets::pins_path(c.scene->manifest);
  auto pins = assets::read_pins(file, c.scene->frame);
  if (!pins.ok() && !given && pins.error().kind == ErrorKind::kNotFound) return Ok{};
  if (!pins.ok()) return pins.error();
  c.pins_file = file;
  c.pins = std::move(pins).value();
  return Ok{};
}

Status compute(const Args& a, Computed& c) {
  WIFIXR_TRY_ASSIGN(c.manifest,
                    scene_or_default(a.scene.empty() ? std::nullopt : std::optional<fs::path>(a.scene)));
  WIFIXR_TRY_ASSIGN(c.scene, assets::load_scene(c.manifest));
  const assets::Scene& scene = *c.scene;
  WIFIXR_TRY(read_report_pins(a, c));
  if (!scene.manifest.layers)
    return fail(c.manifest.string(),
                "layers: the scene names no baked layers (add a survey block or run wifixr bake --scene)");
  WIFIXR_TRY_ASSIGN(auto layers, assets::read_layers(*scene.manifest.layers));
  WIFIXR_TRY(assets::check_layers_origin(layers, scene.manifest.origin, scene.manifest.layers->string()));
  if (scene.manifest.survey) {
    WIFIXR_TRY_ASSIGN(c.survey, assets::read_surveys(scene.manifest.survey->files, {}));
  }
  WIFIXR_TRY_ASSIGN(c.planner, assets::Planner::create(scene, std::move(layers), c.req,
                                                       c.survey ? &c.survey->samples : nullptr));
  c.before = c.planner->metrics(c.planner->layers());
  if (c.changes.empty() && !a.no_suggestion) {
    if (auto s = c.planner->suggest_channel_change()) c.changes.push_back(*s);
  }
  if (!c.changes.empty()) {
    WIFIXR_TRY_ASSIGN(c.after_layers, c.planner->apply(c.changes));
    c.after = c.planner->metrics(*c.after_layers);
  }
  return Ok{};
}

// The machine-readable files: metrics.json (one JSON document of the planner's objects) and CSVs.
Status write_data(const Computed& c, const fs::path& out) {
  const assets::EnuFrame frame(c.planner->layers().origin);
  nlohmann::ordered_json j;
  j["scene"] = c.manifest.string();
  j["requirements"] = assets::requirements_json_object(c.req);
  j["metrics"] = assets::metrics_json_object(*c.before);
  j["access_points"] = assets::ap_estimates_json_object(c.planner->access_points(), frame);
  if (c.after) {
    auto w = nlohmann::ordered_json::array();
    for (const auto& change : c.changes) w.push_back(assets::describe(change));
    j["what_if"] = {{"changes", w}, {"metrics", assets::metrics_json_object(*c.after)}};
  }
  for (auto [name, text] :
       {std::pair{"metrics.json", j.dump(2) + "\n"}, std::pair{"metrics.csv", assets::metrics_csv(*c.before)},
        std::pair{"access_points.csv", assets::ap_estimates_csv(c.planner->access_points(), frame)}}) {
    WIFIXR_TRY(write_file_atomic(out / name, text));
  }
  if (c.after) WIFIXR_TRY(write_file_atomic(out / "metrics_after.csv", assets::metrics_csv(*c.after)));
  return Ok{};
}

// Stage 2, figures: the PNG maps and the volume snapshots, written into `out`.
struct Figures {
  std::vector<assets::ReportImage> maps, coverage, compare, snaps, pins;
};

Status map_figures(const Computed& c, const fs::path& out, Figures& f) {
  const assets::Scene& scene = *c.scene;
  const assets::Metrics& before = *c.before;
  assets::MapBackground bg{&scene.map.image, scene.manifest.map_bounds};
  auto plot = [&](const assets::MapPlot& p, const assets::BakedLayers& L, const std::string& file,
                  std::vector<assets::ReportImage>& into) -> Status {
    const fs::path path = out / file;
    WIFIXR_TRY_ASSIGN(const auto image, assets::render_map_plot(p, L, bg));
    WIFIXR_TRY(assets::write_png(path, image));
    into.push_back({p.title, path});
    return Ok{};
  };
  const auto& L = c.planner->layers();
  std::vector<std::pair<assets::MapPlot, std::string>> main_maps = {
      {assets::best_rssi_plot(L, before, c.req), "map_strongest_rssi.png"},
      {assets::strongest_plot(L, before, c.planner->access_points()), "map_strongest_network.png"},
      {assets::dead_zone_plot(L, before, c.req), "map_dead_zones.png"},
      {assets::overlap_plot(L, before, c.req), "map_cochannel_overlap.png"},
      {assets::confidence_plot(L, before, c.req), "map_confidence.png"}};
  for (const auto& [p, file] : main_maps) WIFIXR_TRY(plot(p, L, file, f.maps));
  if (c.pins_file) WIFIXR_TRY(plot(assets::pins_plot(L, before, c.req, c.pins), L, "map_pins.png", f.pins));
  for (std::size_t l = 0; l < L.layers.size(); ++l) {
    WIFIXR_TRY(plot(assets::coverage_plot(L, before, c.req, l), L,
                    "map_coverage_" + std::to_string(l + 1) + ".png", f.coverage));
  }
  if (c.after) {
    auto b = assets::overlap_plot(L, before, c.req);
    b.title = "Before: co-channel overlap";
    auto d = assets::overlap_plot(*c.after_layers, *c.after, c.req);
    d.title = "After: co-channel overlap";
    auto e = assets::dead_zone_plot(L, before, c.req);
    e.title = "Before: dead zones";
    auto g = assets::dead_zone_plot(*c.after_layers, *c.after, c.req);
    g.title = "After: dead zones";
    const assets::BakedLayers* A = &*c.after_layers;
    using Item = std::tuple<const assets::MapPlot*, const assets::BakedLayers*, const char*>;
    for (auto [p, Lp, file] :
         {Item{&b, &L, "compare_overlap_before.png"}, Item{&d, A, "compare_overlap_after.png"},
          Item{&e, &L, "compare_dead_before.png"}, Item{&g, A, "compare_dead_after.png"}})
      WIFIXR_TRY(plot(*p, *Lp, file, f.compare));
  }
  return Ok{};
}

// The volume snapshots (the same renderer as the walkthrough), before and after.
Status snapshot_figures(const Args& a, const Computed& c, const fs::path& out, Figures& f) {
  const assets::Scene& scene = *c.scene;
  WIFIXR_TRY_ASSIGN(auto volume, default_scene_volume(scene));
  std::optional<ptf::WifiLayers> after_volume;
  if (c.after_layers) {
    std::vector<std::string> select;
    for (std::size_t i = 0; i < c.after_layers->layers.size() && i < std::size_t(ptf::kMaxNetworks); ++i)
      select.push_back(std::to_string(i));
    WIFIXR_TRY_ASSIGN(after_volume, render::layers_from_bake(*c.after_layers, select, "what-if"));
  }
  const auto& view = scene.manifest.view;
  std::vector<HeadlessShot> shots;
  std::vector<ptf::WifiLayers> contention;  // observed by shots: reserved, never reallocated
  auto shot = [&](glm::vec3 eye, glm::vec3 at, const ptf::WifiLayers* lay, const ptf::PtfParams& params,
                  const fs::path& png) {
    HeadlessShot s;
    s.eye_enu_m = eye;
    s.look_at_enu_m = at;
    s.fov_y_deg = float(view.fov_y_deg);
    s.width = a.snapshot_width;
    s.height = a.snapshot_height;
    s.out_png = png;
    s.layers = lay;
    s.ptf = params;
    shots.push_back(s);
  };
  const glm::vec3 eye(view.eye_enu_m), at(view.look_at_enu_m);
  shot(eye, at, &volume.layers, volume.params, out / "snapshot_overview.png");
  shot({0.0f, -420.0f, 120.0f}, {0.0f, 0.0f, 0.0f}, &volume.layers, volume.params, out / "snapshot_low.png");
  if (after_volume) {
    shot(eye, at, &*after_volume, ptf::default_params(*after_volume), out / "snapshot_overview_after.png");
    // A channel change keeps every field, so plain before/after snapshots look alike. The
    // comparison pair shows co-channel contention itself as a volume: one red layer, raised
    // where two or more contending networks are audible (the overlap map), higher for more.
    contention.reserve(2);
    contention.push_back(contention_layers(c.planner->layers(), *c.before));
    shot(eye, at, &contention.back(), contention_params(contention.back()),
         out / "compare_cochannel_before.png");
    contention.push_back(contention_layers(*c.after_layers, *c.after));
    shot(eye, at, &contention.back(), contention_params(contention.back()),
         out / "compare_cochannel_after.png");
  }
  std::cout << "rendering " << shots.size() << " volume snapshots (" << a.snapshot_width << "x"
            << a.snapshot_height << ")" << std::endl;
  WIFIXR_TRY(render_shots(scene, shots, false));
  f.snaps.push_back(
      {"Overview: the survey's networks as PTF isosurfaces (before)", out / "snapshot_overview.png"});
  f.snaps.push_back({"Low oblique view from the south", out / "snapshot_low.png"});
  if (after_volume) {
    f.snaps.push_back({"Overview after the what-if change", out / "snapshot_overview_after.png"});
    f.compare.push_back(
        {"Before: co-channel contention as a volume (red: two or more contending networks audible; "
         "higher: more of them)",
         out / "compare_cochannel_before.png"});
    f.compare.push_back({"After: co-channel contention as a volume", out / "compare_cochannel_after.png"});
  }
  return Ok{};
}

// Stage 3, page: the sections as data, filled into the page template by assets::report_html.
Status write_page(const Computed& c, Figures f, const fs::path& out) {
  const assets::Scene& scene = *c.scene;
  const assets::Metrics& before = *c.before;
  std::vector<assets::ReportSection> sections;
  sections.push_back({"Summary",
                      summary_paragraphs(scene, c.planner->layers(), c.req, before),
                      {metrics_table(before), channel_table(before)},
                      std::move(f.maps)});
  sections.push_back({"Coverage per network", {}, {}, std::move(f.coverage)});
  sections.push_back({"Access-point estimates",
                      {{{std::to_string(c.planner->access_points().size()) +
                         " access points estimated from the survey (robust log-distance fit; ± is 1σ)."}}},
                      {access_point_table(c.planner->access_points())},
                      {}});
  if (c.pins_file) {
    sections.push_back(
        {"Pins",
         {{{std::to_string(c.pins.size()) + (c.pins.size() == 1 ? " pin" : " pins") + " from "},
           {c.pins_file->string(), true},
           {" (dropped in the walkthrough or edited by hand; dBm as shown there, what-if in force "
            "then)."}}},
         {assets::pins_table(c.pins)},
         std::move(f.pins)});
  }
  if (c.after) {
    std::string changes = "Changes: ";
    for (const auto& change : c.changes) changes += assets::describe(change) + "; ";
    const std::string effect = "Co-channel overlap " + fmt("%.0f", assets::total_overlap_area_m2(before)) +
                               " m² → " + fmt("%.0f", assets::total_overlap_area_m2(*c.after)) +
                               " m²; dead zones " + fmt("%.0f", before.dead_zone_area_m2) + " m² → " +
                               fmt("%.0f", c.after->dead_zone_area_m2) + " m².";
    sections.push_back({"What-if: before and after",
                        {{{changes}}, {{effect}}},
                        {channel_table(*c.after)},
                        std::move(f.compare),
                        true});
  }
  if (!f.snaps.empty()) sections.push_back({"Volume snapshots", {}, {}, std::move(f.snaps)});
  WIFIXR_TRY_ASSIGN(auto page, assets::report_html("WiFi planning report: " + scene.manifest.name, sections));
  return write_file_atomic(out / "report.html", page);
}

int run(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (a.out.empty()) {
    std::cerr << "wifixr report: --out: empty folder name\n";
    return kExitUsage;
  }
  Computed c;
  if (!a.requirements.empty()) {
    auto r = assets::load_requirements(a.requirements);
    if (!r.ok()) return report_failure(r.error().message());
    c.req = std::move(r.value());
  }
  for (const auto& text : a.what_if) {
    auto w = assets::parse_what_if(text);
    if (!w.ok()) {
      std::cerr << "wifixr report: " << w.error().message() << "\n";
      return kExitUsage;
    }
    c.changes.push_back(*w);
  }
  if (Status s = compute(a, c); !s.ok()) return report_failure(s.error().message());

  // Everything is written into a temporary sibling folder first and moved into --out only when
  // all of it succeeded, so a failure half way leaves an earlier report untouched.
  const fs::path final_out = output_folder(a.out);
  const fs::path out =
      final_out.parent_path() / ("." + final_out.filename().string() + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(final_out, ec) && !fs::is_directory(final_out, ec))
    return report_failure(final_out.string() + ": --out exists and is not a folder");
  fs::remove_all(out, ec);
  fs::create_directories(out, ec);
  if (ec) return report_failure(out.string() + ": cannot create folder: " + ec.message());
  struct RemoveOnExit {
    fs::path dir;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } staging{out};

  Figures figures;
  const auto stages = [&]() -> Status {
    WIFIXR_TRY(write_data(c, out));
    WIFIXR_TRY(map_figures(c, out, figures));
    if (!a.no_snapshots) WIFIXR_TRY(snapshot_figures(a, c, out, figures));
    WIFIXR_TRY(write_page(c, std::move(figures), out));
    return move_files_into(out, final_out);
  };
  if (Status s = stages(); !s.ok()) return report_failure(s.error().message());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& L = c.planner->layers();
  std::printf("networks %zu, access points %zu, dead zones %.0f m2, co-channel overlap %.0f m2\n",
              L.layers.size(), c.planner->access_points().size(), c.before->dead_zone_area_m2,
              assets::total_overlap_area_m2(*c.before));
  if (c.after)
    std::printf("what-if (%zu change%s): co-channel overlap %.0f m2, dead zones %.0f m2\n", c.changes.size(),
                c.changes.size() == 1 ? "" : "s", assets::total_overlap_area_m2(*c.after),
                c.after->dead_zone_area_m2);
  std::printf("wrote %s (%.1f s)\n", (final_out / "report.html").string().c_str(), secs);
  return kExitOk;
}

const CommandRegistrar kRegistrar{CommandSpec{
    "report",
    "Planner report: coverage, dead zones, co-channel overlap, AP estimates, what-if; JSON, CSV, PNG maps, "
    "HTML",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      sub.add_option("--scene", args->scene, "Scene manifest; default: the bundled default campus");
      sub.add_option("--out", args->out, "Folder for report.html, metrics.json/.csv, maps and snapshots")
          ->required();
      sub.add_option("--requirements", args->requirements,
                     "Requirements JSON (docs/PLANNER.md); default: -67 dBm, SNR 25 dB");
      sub.add_option("--pins", args->pins,
                     "Pins file (GeoJSON, docs/PLANNER.md); default: the scene folder's pins.geojson if any");
      sub.add_option("--what-if", args->what_if,
                     "A change to try (repeatable): 'channel KEY N', 'disable KEY', 'move BSSID E,N', 'add "
                     "SSID CH E,N [DBM]'");
      sub.add_flag("--no-suggestion", args->no_suggestion,
                   "Without --what-if, do not try the suggested channel change");
      sub.add_flag("--no-snapshots", args->no_snapshots, "Skip the volume snapshots (no Vulkan needed)");
      sub.add_option("--snapshot-width", args->snapshot_width, "Snapshot width, pixels (1 to 8192)")
          ->capture_default_str()
          ->check(CLI::Range(1, 8192));
      sub.add_option("--snapshot-height", args->snapshot_height, "Snapshot height, pixels (1 to 8192)")
          ->capture_default_str()
          ->check(CLI::Range(1, 8192));
      return [args] { return run(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
