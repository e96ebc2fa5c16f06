/// @brief Live user PTFs in a render loop: polls a ptf::PtfLibrary and swaps its current PTF into
/// a VolumeRenderer at a frame boundary.
///
/// Call before_frame() once per frame, after FrameRing::begin() and before recording the volume
/// pass. Every frame it updates the library (applies finished background compiles, a new
/// selection, due value saves); every `poll_every_frames` frames it also checks the watched files.
/// When the current PTF's module changed it hands it to VolumeRenderer::set_user_ptf (the old
/// pipeline is destroyed through the ring's deferred deletion); a PTF that failed keeps the last
/// good module drawing. Every frame it writes the current parameter values into `params.user` (a
/// uniform write: no rebuild). So a saved file is drawn at most `poll_every_frames` frames after
/// the save plus the compile's time (with a background library the frames go on meanwhile; with a
/// synchronous one the compile happens inside that frame), and a selection the frame after.
#pragma once

#include <cstdint>
#include <string>

#include "ptf/ptf_library.hpp"
#include "render/frame_ring.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::render {

class LivePtf {
 public:
  /// `library` must outlive this object.
  explicit LivePtf(ptf::PtfLibrary& library, std::uint32_t poll_every_frames = 15);

  /// True when this call swapped the renderer's PTF.
  bool before_frame(FrameRing& frames, VolumeRenderer& volume, ptf::PtfParams& params);

  [[nodiscard]] ptf::PtfLibrary& library() { return library_; }
  /// The latest swap failure (pipeline creation), empty when none.
  [[nodiscard]] const std::string& swap_error() const { return swap_error_; }

 private:
  ptf::PtfLibrary& library_;
  std::uint32_t every_;
  std::uint64_t frames_ = 0;
  std::string swap_error_;
  std::string failed_key_;  ///< a module whose pipeline failed: not retried every frame
};

}  // namespace wifixr::render
