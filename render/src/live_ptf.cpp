// @brief LivePtf: library update every frame (files checked every N frames), PTF swap into the
// volume renderer, parameter values.
#include "render/live_ptf.hpp"

namespace wifixr::render {

LivePtf::LivePtf(ptf::PtfLibrary& library, std::uint32_t poll_every_frames)
    : library_(library), every_(poll_every_frames == 0 ? 1 : poll_every_frames) {}

bool LivePtf::before_frame(FrameRing& frames, VolumeRenderer& volume, ptf::PtfParams& params) {
  library_.update(frames_++ % every_ == 0);
  // Compared by key rather than by update()'s answer, so a change consumed elsewhere (e.g. by
  // PtfLibrary::wait_for_compiles at start-up) is still drawn.
  bool swapped = false;
  const ptf::PtfEntry* e = library_.current();
  if (e && e->good) {
    if (e->good->key != volume.user_ptf_key() && e->good->key != failed_key_) {
      auto s = volume.set_user_ptf(frames, *e->good);
      swap_error_ = s.ok() ? std::string() : s.error().message();
      failed_key_ = s.ok() ? std::string() : e->good->key;
      swapped = s.ok();
    }
  } else if (!volume.user_ptf_key().empty()) {
    volume.use_builtin_ptf(frames);
    swapped = true;
  }
  library_.write_params(params);
  return swapped;
}

}  // namespace wifixr::render
