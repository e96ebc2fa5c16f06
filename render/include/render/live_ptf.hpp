/// @brief Live user PTFs in a render loop: updates a ptf::PtfLibrary and swaps its current PTF
/// into a VolumeRenderer at a frame boundary.
///
/// Call before_frame() once per frame, after FrameRing::begin() and before recording the volume
/// pass. Every frame it updates the library (applies finished background compiles, a new
/// selection, due value saves); every `poll_every_frames` frames it also checks the watched
/// files. When the PTF to draw (the current entry's last good module, or the built-in PTF when
/// there is none) differs from the renderer's, it builds that pipeline and installs it with
/// VolumeRenderer::install_ptf (the old pipeline is destroyed through the ring's deferred
/// deletion); a PTF that failed keeps the last good module drawing. Every frame in which the
/// renderer draws the current module it writes the current parameter values into `params.user`
/// (a uniform write: no rebuild); while another module is still drawn, `params.user` is left as
/// it was (the values laid out for that module's declarations).
///
/// With `background_pipelines` the pipeline is built on this object's worker thread
/// (VolumeRenderer::prepare_*), and installed by the first before_frame() after it is ready;
/// until then the previous PTF keeps drawing. Without, it is built inside before_frame(). So a
/// saved file is drawn `poll_every_frames` frames after the save plus the compile and the
/// pipeline build (frames go on meanwhile with a background library and background pipelines).
///
/// One VolumeRenderer per LivePtf: the one passed to before_frame() must outlive this object
/// (its worker may be building a pipeline for it).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "common/background_worker.hpp"
#include "ptf/ptf_library.hpp"
#include "render/frame_ring.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::render {

class LivePtf {
 public:
  /// `library` must outlive this object.
  explicit LivePtf(ptf::PtfLibrary& library, std::uint32_t poll_every_frames = 15,
                   bool background_pipelines = false);
  ~LivePtf();
  LivePtf(const LivePtf&) = delete;
  LivePtf& operator=(const LivePtf&) = delete;

  /// True when this call swapped the renderer's PTF.
  bool before_frame(FrameRing& frames, VolumeRenderer& volume, ptf::PtfParams& params);

  [[nodiscard]] ptf::PtfLibrary& library() { return library_; }
  /// The latest swap failure (pipeline creation), empty when none.
  [[nodiscard]] const std::string& swap_error() const { return swap_error_; }
  /// Whether a pipeline is being built in the background.
  [[nodiscard]] bool building() const;
  /// Blocks until a background pipeline build has finished (it is installed by the next
  /// before_frame()). For start-up and tests.
  void wait_for_pipeline();

 private:
  struct Built {
    std::string key;  ///< what was asked for ("" = built-in)
    Result<PreparedPtf> result;
  };
  ptf::PtfLibrary& library_;
  std::uint32_t every_;
  std::uint64_t frames_ = 0;
  std::string swap_error_;
  std::string failed_key_;                  ///< a module whose pipeline failed: not retried every frame
  std::optional<std::string> pending_key_;  ///< being built in the background
  mutable std::mutex built_mutex_;
  std::optional<Built> built_;                ///< a finished background build
  std::unique_ptr<BackgroundWorker> worker_;  ///< last: stopped before the rest goes
};

}  // namespace wifixr::render
