// @brief `wifixr render`: one headless frame of a scene to PNG.
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "assets/bake/layers.hpp"
#include "command.hpp"
#include "common/parse.hpp"
#include "headless_render.hpp"
#include "ptf/analytic_layers.hpp"
#include "ptf/ptf_settings.hpp"
#include "render/baked_layers_input.hpp"
#include "user_ptf.hpp"

namespace wifixr::app {
namespace {

// Parses "x,y,z" (metres, finite) into a vector; nullopt on anything else.
std::optional<glm::vec3> parse_vec3(const std::string& text) {
  auto v = parse_number_list(text, 3, 3);
  if (!v) return std::nullopt;
  const glm::dvec3 d((*v)[0], (*v)[1], (*v)[2]);
  if (!std::isfinite(float(d.x)) || !std::isfinite(float(d.y)) || !std::isfinite(float(d.z)))
    return std::nullopt;
  return glm::vec3(d);
}

std::optional<std::pair<std::uint32_t, std::uint32_t>> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  constexpr NumberSyntax kStrict{.trim = false, .plus = false};
  const auto w = parse_number<std::uint32_t>(std::string_view(text).substr(0, x), {}, kStrict);
  const auto h = parse_number<std::uint32_t>(std::string_view(text).substr(x + 1), {}, kStrict);
  if (!w || !h || *w == 0 || *h == 0 || *w > 16384 || *h > 16384) return std::nullopt;
  return std::make_pair(*w, *h);
}

Result<render::ScenePasses> parse_passes(const std::string& text) {
  render::ScenePasses p{false, false, false, false};
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "sky")
      p.sky = true;
    else if (name == "buildings")
      p.buildings = true;
    else if (name == "map")
      p.map = true;
    else if (name == "trees")
      p.trees = true;
    else if (name == "all")
      p = {};
    else
      return fail("--passes", "unknown pass '" + name + "' (expected sky, buildings, map, trees or all)");
  }
  return p;
}

// WiFi volume options (issue 4). NaN: not given (the scene's or the default value applies).
struct VolumeArgs {
  std::string volume = "auto";  // auto, none, shells, accelerated, reference, floor
  bool synthetic = false;
  std::string networks, ptf_list, analytic, difference;
  float iso = std::numeric_limits<float>::quiet_NaN(), width = std::numeric_limits<float>::quiet_NaN();
  float falloff = std::numeric_limits<float>::quiet_NaN(), step = std::numeric_limits<float>::quiet_NaN();
  float box_top = std::numeric_limits<float>::quiet_NaN(),
        box_bottom = std::numeric_limits<float>::quiet_NaN();
  float front_clip = std::numeric_limits<float>::quiet_NaN(),
        threshold = std::numeric_limits<float>::quiet_NaN();
  bool same_channel = false;
  std::vector<std::string> ptf_params;                           // --ptf-param NAME=VALUE for a user PTF
  float slice_height = std::numeric_limits<float>::quiet_NaN();  // --slice-height (issue 19)
  std::string clip;                                              // --clip E,N,DX,DY
};

// `--ptf` names a user PTF file (docs/PTF_GUIDE.md) when it looks like a path; otherwise it is the mix list.
bool is_ptf_file(const std::string& text) {
  return text.find(".glsl") != std::string::npos || text.find('/') != std::string::npos ||
         std::filesystem::is_regular_file(text);
}

struct RenderArgs {
  std::string scene, eye, look_at, size = "1024x1024", out, passes = "all";
  float fov_deg = 0.0f;
  bool validation = false;
  VolumeArgs vol;
};

// Enables only the listed networks (0-based indices or names); empty list keeps all enabled.
Status enable_networks(ptf::PtfParams& p, const ptf::WifiLayers& layers, const std::string& list) {
  if (list.empty()) return Ok{};
  for (int i = 0; i < p.network_count; ++i) p.networks[i].enabled = 0;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    int index = -1;
    for (std::size_t i = 0; i < layers.networks.size(); ++i)
      if (layers.networks[i].name == item) index = int(i);
    if (index < 0) index = parse_number<int>(item, {}, {.trim = false, .plus = false}).value_or(-1);
    if (index < 0 || index >= p.network_count) {
      std::string names;
      for (std::size_t i = 0; i < layers.networks.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + "=" + layers.networks[i].name;
      return fail("--networks", "no network '" + item + "' (have " + names + ")");
    }
    p.networks[index].enabled = 1;
  }
  return Ok{};
}

Status setup_volume_params(const VolumeArgs& v, const assets::Scene& scene, ptf::WifiLayers& layers,
                           HeadlessShot& shot);

// --slice-height: the Slice tab's height slice (strongest shown network); --clip E,N,DX,DY: the
// vertical clip plane through (E, N) keeping the side (DX, DY) points to.
Status setup_slice_and_clip(const VolumeArgs& v, HeadlessShot& shot) {
  if (!std::isnan(v.slice_height)) {
    shot.slice.on = true;
    shot.slice.height_m = v.slice_height;
  }
  if (v.clip.empty()) return Ok{};
  const auto n = parse_number_list(v.clip, 4, 4);
  const char* expected =
      "expected E,N,DX,DY (ENU metres: a point on the plane, then the direction "
      "of the side kept), got '";
  if (!n) return fail("--clip", expected + v.clip + "'");
  const glm::dvec2 d((*n)[2], (*n)[3]);
  if (!(glm::length(d) > 1e-9)) return fail("--clip", "the direction DX,DY must not be zero");
  const glm::dvec2 u = glm::normalize(d);
  shot.ptf.clip_plane_enu = glm::vec4(float(u.x), float(u.y), 0.0f, float(u.x * (*n)[0] + u.y * (*n)[1]));
  return Ok{};
}

// The march a --volume name draws ("auto": the shells; the others by render::march_mode_name);
// none for "none" and unknown names.
std::optional<render::MarchMode> march_named(const std::string& name) {
  if (name == "auto") return render::MarchMode::kShells;
  for (std::size_t m = 0; m < render::kMarchModes; ++m)
    if (name == render::march_mode_name(render::MarchMode(m))) return render::MarchMode(m);
  return std::nullopt;
}

// Builds the volume part of a shot: layers (baked file or analytic), then PTF settings.
Status setup_volume(const VolumeArgs& v, const assets::Scene& scene, ptf::WifiLayers& layers,
                    HeadlessShot& shot) {
  if (v.volume == "none") return Ok{};
  if (!march_named(v.volume))
    return fail("--volume",
                "unknown mode '" + v.volume +
                    "' (expected auto, none, shells, shells-half, accelerated, reference, floor)");
  if (v.synthetic) {
    layers = ptf::default_campus_networks();
  } else if (scene.manifest.layers) {
    WIFIXR_TRY_ASSIGN(auto baked, assets::read_layers(*scene.manifest.layers));
    WIFIXR_TRY(assets::check_layers_origin(baked, scene.manifest.origin, scene.manifest.layers->string()));
    // More networks than can be drawn at once: --networks chooses which to load.
    std::vector<std::string> select;
    if (baked.layers.size() > std::size_t(ptf::kMaxNetworks)) {
      std::stringstream in(v.networks);
      for (std::string item; std::getline(in, item, ',');) select.push_back(item);
    }
    WIFIXR_TRY_ASSIGN(auto converted,
                      render::layers_from_bake(baked, select, scene.manifest.layers->string()));
    layers = std::move(converted);
    if (!select.empty()) {
      VolumeArgs all = v;
      all.networks.clear();
      return setup_volume_params(all, scene, layers, shot);
    }
  } else {
    if (v.volume == "auto") {
      // A volume option with no volume to apply it to was once ignored without a word (even
      // --ptf naming a missing file rendered and exited 0).
      const char* given = !v.ptf_list.empty()           ? "--ptf"
                          : !v.ptf_params.empty()       ? "--ptf-param"
                          : !v.networks.empty()         ? "--networks"
                          : !v.analytic.empty()         ? "--analytic"
                          : !v.difference.empty()       ? "--difference"
                          : !std::isnan(v.iso)          ? "--iso"
                          : !std::isnan(v.width)        ? "--iso-width"
                          : !std::isnan(v.falloff)      ? "--falloff"
                          : !std::isnan(v.step)         ? "--step"
                          : !std::isnan(v.threshold)    ? "--threshold"
                          : !std::isnan(v.slice_height) ? "--slice-height"
                          : !v.clip.empty()             ? "--clip"
                                                        : nullptr;
      if (given)
        return fail(given,
                    "the scene names no baked layers, so there is no WiFi volume to apply it to; add "
                    "--synthetic-networks for the analytic demo networks");
      return Ok{};
    }
    return fail("--volume",
                "the scene names no baked layers; use --synthetic-networks for the analytic demo networks");
  }
  return setup_volume_params(v, scene, layers, shot);
}

// PTF settings for loaded layers: defaults, the scene's "ptf" object, then the options; validated.
Status setup_volume_params(const VolumeArgs& v, const assets::Scene& scene, ptf::WifiLayers& layers,
                           HeadlessShot& shot) {
  shot.ptf = ptf::default_params(layers);
  if (auto s = ptf::apply_settings_json(shot.ptf, scene.manifest.ptf_json,
                                        scene.manifest.file.filename().string() + ": ptf");
      !s.ok())
    return s;
  const auto set = [](float& field, float value) {
    if (!std::isnan(value)) field = value;
  };
  set(shot.ptf.iso_dbm, v.iso);
  set(shot.ptf.iso_width_db, v.width);
  set(shot.ptf.falloff_db_per_m, v.falloff);
  set(shot.ptf.step_m, v.step);
  if (!std::isnan(v.step)) shot.ptf.refine_step_m = std::min(shot.ptf.refine_step_m, v.step);
  set(shot.ptf.box_top_m, v.box_top);
  set(shot.ptf.box_bottom_m, v.box_bottom);
  set(shot.ptf.front_clip_m, v.front_clip);
  set(shot.ptf.threshold_dbm, v.threshold);
  if (v.same_channel) shot.ptf.intersection_same_channel = 1;
  std::optional<std::filesystem::path> user_file = scene.manifest.user_ptf.file;
  if (!v.ptf_list.empty() && is_ptf_file(v.ptf_list)) {
    user_file = std::filesystem::path(v.ptf_list);
  } else if (!v.ptf_list.empty()) {
    user_file.reset();
    WIFIXR_TRY(ptf::apply_ptf_list(shot.ptf, v.ptf_list));
  }
  if (!v.ptf_params.empty() && !user_file)
    return fail("--ptf-param", "needs a user PTF (--ptf FILE, or a scene whose user_ptf names a file)");
  if (user_file) {
    auto compiled =
        compile_for_render(*user_file, scene.manifest.user_ptf.params_json, v.ptf_params, shot.ptf);
    if (!compiled.ok()) {
      Error e = compiled.error();
      // The manifest's values are named by field only: say which manifest.
      if (e.where.rfind("user_ptf.params", 0) == 0) e.where = scene.manifest.file.string() + ": " + e.where;
      return e;
    }
    shot.user_ptf = std::move(compiled).value();
  }
  if (!v.analytic.empty()) {
    auto mode = ptf::parse_analytic_mode(v.analytic);
    if (!mode.ok()) return fail("--analytic", mode.error().reason);
    shot.ptf.analytic_mode = std::int32_t(*mode);
  }
  if (!v.difference.empty()) {
    int a = -1, b = -1;
    char comma = 0;
    std::stringstream in(v.difference);
    if (!(in >> a >> comma >> b) || comma != ',' || !in.eof())
      return fail("--difference", "expected A,B (network indices), got '" + v.difference + "'");
    shot.ptf.analytic_mode = std::int32_t(ptf::AnalyticMode::kDifference);
    shot.ptf.network_a = a;
    shot.ptf.network_b = b;
  }
  WIFIXR_TRY(enable_networks(shot.ptf, layers, v.networks));
  WIFIXR_TRY(setup_slice_and_clip(v, shot));
  if (auto s = ptf::check_covers(layers, glm::vec2(scene.map.corners_enu_m[0]),
                                 glm::vec2(scene.map.corners_enu_m[2]), layers.cell_m);
      !s.ok())
    return s;
  WIFIXR_TRY(ptf::validate_params(shot.ptf, layers));
  shot.layers = &layers;
  shot.march = *march_named(v.volume);
  return Ok{};
}

int run_render(const RenderArgs& a) {
  if (a.out.empty()) return report_usage("render", "--out: no output path given (empty file name)");
  HeadlessShot shot;
  shot.out_png = a.out;
  auto size = parse_size(a.size);
  if (!size) {
    std::cerr << "wifixr render: --size must be WIDTHxHEIGHT (1–16384 each), got '" << a.size << "'\n";
    return kExitUsage;
  }
  std::tie(shot.width, shot.height) = *size;
  auto passes = parse_passes(a.passes);
  if (!passes.ok()) {
    std::cerr << "wifixr render: " << passes.error().message() << "\n";
    return kExitUsage;
  }
  shot.passes = *passes;
  std::optional<glm::vec3> eye, look_at;
  if (!a.eye.empty() && !(eye = parse_vec3(a.eye))) {
    std::cerr << "wifixr render: --eye-pos must be x,y,z in metres, got '" << a.eye << "'\n";
    return kExitUsage;
  }
  if (!a.look_at.empty() && !(look_at = parse_vec3(a.look_at))) {
    std::cerr << "wifixr render: --look-at must be x,y,z in metres, got '" << a.look_at << "'\n";
    return kExitUsage;
  }

  auto manifest =
      scene_or_default(a.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scene));
  if (!manifest.ok()) return report_failure(manifest.error().message());
  auto scene = assets::load_scene(*manifest);
  if (!scene.ok()) return report_failure(scene.error().message());
  const auto& v = scene->manifest.view;
  shot.eye_enu_m = eye.value_or(glm::vec3(v.eye_enu_m));
  shot.look_at_enu_m = look_at.value_or(glm::vec3(v.look_at_enu_m));
  shot.fov_y_deg = a.fov_deg > 0.0f ? a.fov_deg : float(v.fov_y_deg);
  if (glm::length(shot.look_at_enu_m - shot.eye_enu_m) < 1e-3f) {
    std::cerr << "wifixr render: --look-at must differ from --eye-pos\n";
    return kExitUsage;
  }
  ptf::WifiLayers layers;
  if (auto s = setup_volume(a.vol, *scene, layers, shot); !s.ok()) {
    std::cerr << "wifixr render: " << s.error().message() << "\n";
    return kExitUsage;
  }
  auto status = render_shots(*scene, {shot}, a.validation);
  if (!status.ok()) return report_failure(status.error().message());
  std::cout << "wrote " << shot.out_png.string() << " (" << shot.width << "x" << shot.height << ")\n";
  return kExitOk;
}

const CommandRegistrar kRender{CommandSpec{
    "render", "Render one frame of a scene headless to a PNG (no window, no headset)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<RenderArgs>();
      sub.add_option("--scene", args->scene,
                     "Scene manifest (scene.json); default: the bundled default campus");
      sub.add_option("--eye-pos", args->eye, "Eye position x,y,z in ENU metres (default: the scene's view)");
      sub.add_option("--look-at", args->look_at,
                     "Point looked at, x,y,z in ENU metres (default: the scene's view)");
      sub.add_option("--fov", args->fov_deg, "Vertical field of view in degrees (default: the scene's)")
          ->check(CLI::Range(1.0f, 170.0f));
      sub.add_option("--size", args->size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
      sub.add_option("--passes", args->passes, "Comma list of passes: sky,buildings,map,trees or all")
          ->capture_default_str();
      sub.add_option("--out", args->out, "Output PNG path (written atomically)")->required();
      sub.add_flag("--validation", args->validation, "Enable Vulkan validation; any error fails the command");
      auto& v = args->vol;
      sub.add_option(
             "--volume", v.volume,
             "WiFi volume: auto (shells, when the scene has layers), none, shells, shells-half (a ray "
             "per 2x2 pixels, upsampled along the scene depth), accelerated (tile walk only), "
             "reference, floor")
          ->capture_default_str();
      sub.add_flag("--synthetic-networks", v.synthetic,
                   "Draw five analytic 2.4 GHz networks (channels 1, 4, 6, 9, 11) instead of baked layers");
      sub.add_option(
          "--networks", v.networks,
          "Networks to show: comma list of indices or names/keys (default all; at most 8 at once)");
      sub.add_option(
          "--ptf", v.ptf_list,
          "PTF mix: comma list of base, specular, silhouette, intersection, all; or a user PTF file "
          "(*.ptf.glsl, docs/PTF_GUIDE.md)");
      sub.add_option("--ptf-param", v.ptf_params, "User PTF parameter NAME=VALUE (repeatable)");
      sub.add_option("--iso", v.iso, "Isosurface value, dBm");
      sub.add_option("--iso-width", v.width, "Band half-width, dB");
      sub.add_option("--falloff", v.falloff, "Field fall-off with height, dB per metre");
      sub.add_option("--step", v.step, "Ray-march step, metres");
      sub.add_option("--box-top", v.box_top, "Volume box top, metres (ENU z)");
      sub.add_option("--box-bottom", v.box_bottom, "Volume box bottom, metres (ENU z)");
      sub.add_option("--front-clip", v.front_clip, "Front clip distance from the eye, metres");
      sub.add_flag("--same-channel", v.same_channel, "Intersection counts only networks on the same channel");
      sub.add_option("--analytic", v.analytic,
                     "Analytic PTF: none, threshold, strongest, not-strongest, difference");
      sub.add_option("--threshold", v.threshold, "Threshold highlight level, dBm");
      sub.add_option("--difference", v.difference, "Difference of two networks A,B (indices)");
      sub.add_option("--slice-height", v.slice_height,
                     "Height slice this many metres above the ground, coloured by the strongest shown "
                     "network's dBm on the report's scale")
          ->check(CLI::Range(0.0f, render::kSliceMaxHeightM));
      sub.add_option("--clip", v.clip,
                     "Vertical clip plane E,N,DX,DY: hides the volume on the side of the plane through "
                     "(E, N) that (DX, DY) points away from");
      return [args] { return run_render(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
