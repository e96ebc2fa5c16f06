// @brief The walkthrough's render size: `--render-scale auto|F` and the dynamic-resolution
// controller behind `auto` (pure logic, no OpenXR or Vulkan calls; unit-tested on its own).
//
// Units: a render scale is linear, per axis: scale 0.5 renders half the width and half the height
// of the runtime's recommended per-eye size (a quarter of its pixels). Frame times and display
// periods are milliseconds of wall time. The walkthrough keeps its swapchains at the recommended
// size and submits only the rendered part, [0, w) × [0, h) from the image's top-left corner, as
// each projection view's `subImage.imageRect`; the compositor scales it to the display.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace wifixr::app {

/// What `--render-scale` asked for: a fixed scale, or `auto` (FrameBudget).
struct RenderScaleChoice {
  bool automatic = false;
  float fixed = 1.0f;  ///< the scale when !automatic, in (0, 1]
};

/// Parses `--render-scale`: "auto" or a number F with 0 < F ≤ 1 ("0.5", "1", "7.5e-1").
/// Anything else (empty, "nan", "inf", ≤ 0, > 1, trailing text) is an Error naming the option and
/// the value; the CLI reports it as a usage error (exit 2).
Result<RenderScaleChoice> parse_render_scale(const std::string& text);

/// The rendered part of an image of `full` pixels at `scale`: each side rounded to the nearest
/// pixel, at least 1 and at most the full side.
VkExtent2D scaled_extent(VkExtent2D full, float scale);

/// Tuning of the automatic scale; the defaults are what the walkthrough uses.
struct FrameBudgetOptions {
  float floor = 0.3f;  ///< smallest scale `auto` goes down to
  /// Scale of the first frames: half size per axis, raised within about a second where the
  /// device has room. A first frame at full size cost seconds on lavapipe (the realistic campus
  /// at 2×2064×2208: 7.3 s to the first frame at 1, 3.7 s at 0.5).
  float start = 0.5f;
  /// Hysteresis band, as shares of the predicted display period: the scale goes down when the
  /// measured frame time is above `high_share` of the period, up when below `low_share`, and
  /// stays between. New scales aim at `target_share` (frame cost taken as ∝ scale², i.e. pixels).
  float high_share = 0.9f;
  float low_share = 0.6f;
  float target_share = 0.75f;
  float max_raise = 1.15f;  ///< a raise multiplies the scale by at most this
  float quantum = 0.05f;    ///< scales are multiples of this (floor and 1 included): few distinct sizes
  /// Frames after a change whose times are ignored: with frames in flight, the first frames at a
  /// new size still wait for frames recorded at the old one.
  std::uint32_t settle_frames = 2;
  /// Frames ignored at the start: the first draws compile shaders (lavapipe compiles at the
  /// first draw) and the volume's feature pipeline is still being built.
  std::uint32_t warmup_frames = 6;
  /// Frames measured at one scale before a decision, on their median; a decision to go down is
  /// taken after `quick_frames` already when all of them exceed twice the period.
  std::uint32_t window_frames = 8;
  std::uint32_t quick_frames = 4;
};

/// Dynamic resolution: feed it each frame's measured time and the runtime's predicted display
/// period; it answers the scale for the next frames. Deterministic for a given sequence of times.
class FrameBudget {
 public:
  explicit FrameBudget(FrameBudgetOptions options = {});

  /// The scale to render the next frame at, in [floor, 1].
  [[nodiscard]] float scale() const { return scale_; }
  [[nodiscard]] const FrameBudgetOptions& options() const { return options_; }
  /// Median frame time (ms) behind the last change; 0 before the first change.
  [[nodiscard]] double last_decision_ms() const { return last_decision_ms_; }

  /// One frame's time (xrWaitFrame return to xrEndFrame return, ms) at the current scale, and the
  /// runtime's predicted display period (ms, > 0). Returns true when the scale changed; the new
  /// scale applies from the next frame.
  bool add_frame(double frame_ms, double period_ms);

 private:
  [[nodiscard]] float quantized(float s, bool nearest) const;  ///< down, or to the nearest step

  FrameBudgetOptions options_;
  float scale_;
  std::uint32_t settle_left_;
  std::vector<double> samples_;
  double last_decision_ms_ = 0.0;
};

}  // namespace wifixr::app
