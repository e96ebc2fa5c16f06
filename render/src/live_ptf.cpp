// @brief LivePtf: library poll every N frames, PTF swap into the volume renderer, parameter values.
#include "render/live_ptf.hpp"

namespace wifixr::render {

LivePtf::LivePtf(ptf::PtfLibrary& library, std::uint32_t poll_every_frames)
    : library_(library), every_(poll_every_frames == 0 ? 1 : poll_every_frames) {}

bool LivePtf::before_frame(FrameRing& frames, VolumeRenderer& volume, ptf::PtfParams& params) {
  bool swapped = false;
  if (frames_++ % every_ == 0 && library_.poll()) {
    const ptf::PtfEntry* e = library_.current();
    if (e && e->good) {
      if (e->good->key != volume.user_ptf_key()) {
        auto s = volume.set_user_ptf(frames, *e->good);
        swap_error_ = s.ok() ? std::string() : s.error().message();
        swapped = s.ok();
      }
    } else if (!volume.user_ptf_key().empty()) {
      volume.use_builtin_ptf(frames);
      swapped = true;
    }
  }
  library_.write_params(params);
  return swapped;
}

}  // namespace wifixr::render
