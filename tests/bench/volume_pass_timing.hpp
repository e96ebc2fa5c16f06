// @brief Shared by the volume benchmarks: process CPU time, and the CPU time of one volume pass.
#pragma once

#include <ctime>

#include "ptf/ptf_params.hpp"
#include "render/frame_ring.hpp"
#include "render/render_target.hpp"
#include "render/view.hpp"
#include "render/volume_renderer.hpp"

namespace wifixr::bench {

/// CPU time of this process so far (all threads, lavapipe's workers included), in ms. Less
/// disturbed than wall time when other jobs share the cores.
inline double cpu_ms_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

/// Process CPU ms of recording, submitting and completing one command buffer that holds only the
/// volume pass over `target` (whose colour and depth the caller's scene pass left in place).
inline double volume_pass_cpu_ms(render::FrameRing& ring, render::VolumeRenderer& volume,
                                 const render::View& view, const render::RenderTargetRef& target,
                                 const ptf::PtfParams& params, render::MarchMode mode) {
  const double c0 = cpu_ms_now();
  ring.begin();
  volume.record(ring, view, target, params, mode);
  ring.submit();
  ring.wait_all();
  return cpu_ms_now() - c0;
}

}  // namespace wifixr::bench
