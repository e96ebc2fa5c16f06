// @brief `wifixr render`: one headless frame of a scene to PNG.
#include <charconv>
#include <iostream>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "headless_render.hpp"

namespace wifixr::app {
namespace {

// Parses "x,y,z" (metres) into a vector; nullopt on anything else.
std::optional<glm::vec3> parse_vec3(const std::string& text) {
  glm::vec3 v;
  std::stringstream in(text);
  std::string part;
  for (int i = 0; i < 3; ++i) {
    if (!std::getline(in, part, ',')) return std::nullopt;
    try {
      std::size_t used = 0;
      v[i] = std::stof(part, &used);
      if (used != part.size()) return std::nullopt;
    } catch (...) {
      return std::nullopt;
    }
  }
  if (std::getline(in, part, ',')) return std::nullopt;
  return v;
}

std::optional<std::pair<std::uint32_t, std::uint32_t>> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  std::uint32_t w = 0, h = 0;
  auto r1 = std::from_chars(text.data(), text.data() + x, w);
  auto r2 = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
  if (r1.ec != std::errc() || r1.ptr != text.data() + x || r2.ec != std::errc() || r2.ptr != text.data() + text.size())
    return std::nullopt;
  if (w == 0 || h == 0 || w > 16384 || h > 16384) return std::nullopt;
  return std::make_pair(w, h);
}

Result<render::ScenePasses> parse_passes(const std::string& text) {
  render::ScenePasses p{false, false, false, false};
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "sky") p.sky = true;
    else if (name == "buildings") p.buildings = true;
    else if (name == "map") p.map = true;
    else if (name == "trees") p.trees = true;
    else if (name == "all") p = {};
    else return fail("--passes", "unknown pass '" + name + "' (expected sky, buildings, map, trees or all)");
  }
  return p;
}

struct RenderArgs {
  std::string scene, eye, look_at, size = "1024x1024", out, passes = "all";
  float fov_deg = 0.0f;
  bool validation = false;
};

int run_render(const RenderArgs& a) {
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

  auto manifest = scene_or_default(a.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.scene));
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
  auto status = render_shots(*scene, {shot}, a.validation);
  if (!status.ok()) return report_failure(status.error().message());
  std::cout << "wrote " << shot.out_png.string() << " (" << shot.width << "x" << shot.height << ")\n";
  return kExitOk;
}

const CommandRegistrar kRender{CommandSpec{
    "render", "Render one frame of a scene headless to a PNG (no window, no headset)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<RenderArgs>();
      sub.add_option("--scene", args->scene, "Scene manifest (scene.json); default: the bundled default campus");
      sub.add_option("--eye-pos", args->eye, "Eye position x,y,z in ENU metres (default: the scene's view)");
      sub.add_option("--look-at", args->look_at, "Point looked at, x,y,z in ENU metres (default: the scene's view)");
      sub.add_option("--fov", args->fov_deg, "Vertical field of view in degrees (default: the scene's)")
          ->check(CLI::Range(1.0f, 170.0f));
      sub.add_option("--size", args->size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
      sub.add_option("--passes", args->passes, "Comma list of passes: sky,buildings,map,trees or all")
          ->capture_default_str();
      sub.add_option("--out", args->out, "Output PNG path (written atomically)")->required();
      sub.add_flag("--validation", args->validation, "Enable Vulkan validation; any error fails the command");
      return [args] { return run_render(*args); };
    }}};

}  // namespace
}  // namespace wifixr::app
