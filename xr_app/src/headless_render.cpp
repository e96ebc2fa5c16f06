// @brief render_shots: standalone context, one offscreen target per size, PNG out.
#include "headless_render.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "assets/bake/scene_bake.hpp"
#include "assets/generate/default_campus.hpp"
#include "assets/scene/map_image.hpp"
#include "common/atomic_file.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/vk_check.hpp"
#include "render/vk_context.hpp"

namespace wifixr::app {

Status render_shots(const assets::Scene& scene, const std::vector<HeadlessShot>& shots, bool validation) {
  // Every output is checked before the first frame is rendered (a folder or FIFO named as the
  // PNG once failed only after rendering, or not at all).
  for (const auto& shot : shots) {
    if (Status s = check_output_file(shot.out_png, "PNG"); !s.ok()) return s;
  }
  try {
    render::ContextOptions options;
    options.validation = validation;
    WIFIXR_TRY_ASSIGN(auto ctx, render::VulkanContext::create_standalone(options));
    render::SceneRenderer renderer(*ctx, scene);
    render::FrameRing frames(*ctx);
    std::unique_ptr<render::VolumeRenderer> volume;
    std::unique_ptr<render::SliceRenderer> slice;
    const ptf::WifiLayers* volume_layers = nullptr;
    for (const auto& shot : shots) {
      if (shot.layers && shot.layers != volume_layers) {
        volume.reset();
        WIFIXR_TRY_ASSIGN(volume, render::VolumeRenderer::create(*ctx, *shot.layers));
        volume_layers = shot.layers;
      }
      render::OffscreenTarget target(*ctx, {shot.width, shot.height});
      const float aspect = float(shot.width) / float(shot.height);
      const auto view = render::look_at_view(shot.eye_enu_m, shot.look_at_enu_m,
                                             render::symmetric_fov(shot.fov_y_deg, aspect));
      frames.begin();
      if (shot.layers && shot.user_ptf) {
        WIFIXR_TRY(volume->set_user_ptf(frames, *shot.user_ptf));
      } else if (shot.layers) {
        volume->use_builtin_ptf(frames);
      }
      renderer.record(frames, view, target.ref(), shot.passes);
      if (shot.layers && shot.slice.on) {
        if (!slice) slice = std::make_unique<render::SliceRenderer>(*ctx);
        slice->record(frames, view, target.ref(), *volume, shot.ptf, shot.slice);
      }
      if (shot.layers) volume->record(frames, view, target.ref(), shot.ptf, shot.march);
      frames.submit();
      frames.wait_all();
      WIFIXR_TRY(assets::write_png(shot.out_png, target.read_color()));
    }
    if (validation && ctx->validation().errors > 0)
      return fail("vulkan", std::to_string(ctx->validation().errors) + " validation errors (see above)");
  } catch (const render::VulkanError& e) {
    return fail("vulkan", e.what());
  }
  return Ok{};
}

namespace {
std::string seconds_since(std::chrono::steady_clock::time_point start) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", s);
  return text;
}
}  // namespace

Result<std::filesystem::path> scene_or_default(const std::optional<std::filesystem::path>& requested) {
  std::filesystem::path path;
  if (requested) {
    path = *requested;
  } else {
    const auto dir = assets::default_campus_dir();
    const bool first_run = !std::filesystem::is_regular_file(dir / "scene.json");
    const auto start = std::chrono::steady_clock::now();
    if (first_run)
      std::cout << "generating the default campus into " << dir.string() << " (first run; cached after)"
                << std::endl;
    WIFIXR_TRY_ASSIGN(path, assets::ensure_default_campus());
    if (first_run) std::cout << "  generated in " << seconds_since(start) << " s" << std::endl;
  }
  // A manifest with a survey block gets its layers baked once, by the user pipeline, and cached.
  auto m = assets::load_manifest(path);
  if (!m.ok() || !m->survey) return path;  // load_scene reports manifest errors in full
  auto options = assets::scene_pipeline_options(*m);
  const bool bake = options.ok() && !std::filesystem::exists(options->out);
  if (bake)
    std::cout << "baking " << options->out.string() << " from the scene's survey (first run; cached after)"
              << std::endl;
  const auto start = std::chrono::steady_clock::now();
  WIFIXR_TRY(assets::ensure_scene_layers(*m));
  if (bake) std::cout << "  baked in " << seconds_since(start) << " s" << std::endl;
  return path;
}

}  // namespace wifixr::app
