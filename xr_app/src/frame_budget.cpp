// @brief parse_render_scale, scaled_extent and the FrameBudget controller.
#include "frame_budget.hpp"

#include <algorithm>
#include <cmath>

#include "common/panic.hpp"
#include "common/parse.hpp"

namespace wifixr::app {

Result<RenderScaleChoice> parse_render_scale(const std::string& text) {
  if (text == "auto") return RenderScaleChoice{true, 1.0f};
  const std::string why = "expected 'auto' or a number in (0, 1], got '" + text.substr(0, 40) + "'";
  const auto v = parse_number<double>(text, "--render-scale", {.trim = false});
  if (!v || !(*v > 0.0) || *v > 1.0) return fail("--render-scale", why);
  return RenderScaleChoice{false, float(*v)};
}

VkExtent2D scaled_extent(VkExtent2D full, float scale) {
  auto side = [&](std::uint32_t n) {
    const auto s = static_cast<std::uint32_t>(std::lround(double(n) * double(scale)));
    return std::clamp<std::uint32_t>(s, 1u, std::max(n, 1u));
  };
  return {side(full.width), side(full.height)};
}

FrameBudget::FrameBudget(FrameBudgetOptions options)
    : options_(options), scale_(options.start), settle_left_(options.warmup_frames) {
  WIFIXR_ASSERT(options_.floor > 0.0f && options_.floor <= 1.0f && options_.quantum > 0.0f);
  WIFIXR_ASSERT(options_.low_share < options_.high_share && options_.window_frames >= 1);
  scale_ = std::clamp(scale_, options_.floor, 1.0f);
}

float FrameBudget::quantized(float s, bool nearest) const {
  const double steps = double(s) / options_.quantum;
  // A little slack so 0.3 / 0.05 counts as 6 steps despite rounding in float.
  const double n = nearest ? std::round(steps) : std::floor(steps + 1e-4);
  return std::clamp(float(n * options_.quantum), options_.floor, 1.0f);
}

bool FrameBudget::add_frame(double frame_ms, double period_ms) {
  if (!(period_ms > 0.0) || !std::isfinite(frame_ms)) return false;
  if (settle_left_ > 0) {
    --settle_left_;
    return false;
  }
  samples_.push_back(frame_ms);
  const double high = options_.high_share * period_ms;
  const bool clearly_over =
      samples_.size() >= options_.quick_frames &&
      std::all_of(samples_.begin(), samples_.end(), [&](double t) { return t > 2.0 * period_ms; });
  if (samples_.size() < options_.window_frames && !clearly_over) return false;

  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  samples_.clear();
  const double target = options_.target_share * period_ms;
  // Frame cost taken as proportional to the rendered pixels, scale².
  const double ideal = double(scale_) * std::sqrt(target / std::max(median, 1e-6));
  float next = scale_;
  if (median > high && scale_ > options_.floor) {
    next = quantized(float(ideal), false);
    if (next >= scale_) next = std::max(options_.floor, quantized(scale_ - options_.quantum, false));
  } else if (median < options_.low_share * period_ms && scale_ < 1.0f) {
    next = quantized(float(std::min(ideal, double(scale_) * options_.max_raise)), true);
    if (next <= scale_) next = scale_;  // the raise rounds away: hold
  }
  if (next == scale_) return false;
  scale_ = next;
  last_decision_ms_ = median;
  settle_left_ = options_.settle_frames;
  return true;
}

}  // namespace wifixr::app
