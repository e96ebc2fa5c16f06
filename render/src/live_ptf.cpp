// @brief LivePtf: library update every frame (files checked every N frames), the PTF pipeline
// built (in the background or not) and installed at a frame boundary, parameter values.
#include "render/live_ptf.hpp"

namespace wifixr::render {

LivePtf::LivePtf(ptf::PtfLibrary& library, std::uint32_t poll_every_frames, bool background_pipelines)
    : library_(library), every_(poll_every_frames == 0 ? 1 : poll_every_frames) {
  if (background_pipelines) worker_ = std::make_unique<BackgroundWorker>();
}

LivePtf::~LivePtf() {
  worker_.reset();
}

bool LivePtf::building() const {
  return worker_ && worker_->busy();
}

void LivePtf::wait_for_pipeline() {
  if (worker_) worker_->wait_idle();
}

bool LivePtf::before_frame(FrameRing& frames, VolumeRenderer& volume, ptf::PtfParams& params) {
  library_.update(frames_++ % every_ == 0);
  // Compared by key rather than by update()'s answer, so a change consumed elsewhere (e.g. by
  // PtfLibrary::wait_for_compiles at start-up) is still drawn.
  const ptf::PtfEntry* e = library_.current();
  const ptf::CompiledPtf* want = e && e->good ? &*e->good : nullptr;
  const std::string want_key = want ? want->key : std::string();
  bool swapped = false;
  const auto install = [&](const std::string& key, Result<PreparedPtf> r) {
    if (r.ok()) {
      volume.install_ptf(frames, std::move(r).value());
      swap_error_.clear();
      failed_key_.clear();
      swapped = true;
    } else {
      swap_error_ = r.error().message();
      failed_key_ = key;
    }
  };

  if (worker_) {
    std::optional<Built> built;
    {
      std::lock_guard lock(built_mutex_);
      built.swap(built_);
    }
    if (built) {
      pending_key_.reset();
      if (built->key == want_key) install(built->key, std::move(built->result));  // else: no longer wanted
    }
  }
  // Values are written only for the module being drawn: while a new version builds, the old one
  // keeps the values laid out for its own declarations.
  const auto write_params = [&] {
    if (!want_key.empty() && want_key == volume.user_ptf_key()) library_.write_params(params);
  };
  if (want_key == volume.user_ptf_key() || (!want_key.empty() && want_key == failed_key_) ||
      pending_key_ == want_key) {
    write_params();
    return swapped;
  }
  if (!worker_) {
    install(want_key, want ? volume.prepare_user_ptf(*want) : volume.prepare_builtin_ptf());
  } else if (!pending_key_) {
    pending_key_ = want_key;
    std::optional<ptf::CompiledPtf> job;  // a copy: the library may replace its entry meanwhile
    if (want) job = *want;
    worker_->post("pipeline", [this, &volume, key = want_key, job = std::move(job)] {
      Built b{key, job ? volume.prepare_user_ptf(*job) : volume.prepare_builtin_ptf()};
      std::lock_guard lock(built_mutex_);
      built_ = std::move(b);
    });
  }
  write_params();
  return swapped;
}

}  // namespace wifixr::render
