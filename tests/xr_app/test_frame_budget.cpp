// @brief `--render-scale` parsing, the rendered part of an image, and the automatic scale's
// decisions on synthetic frame times (no clock involved: each test feeds the times it wants).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "frame_budget.hpp"

namespace wifixr::app {
namespace {

TEST(RenderScaleParse, ParsesAutoAndScalesInTheUnitInterval) {
  auto a = parse_render_scale("auto");
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a->automatic);
  for (const auto& [text, value] :
       {std::pair{"1", 1.0f}, {"0.5", 0.5f}, {"7.5e-1", 0.75f}, {"0.01", 0.01f}}) {
    auto f = parse_render_scale(text);
    ASSERT_TRUE(f.ok()) << text;
    EXPECT_FALSE(f->automatic);
    EXPECT_FLOAT_EQ(f->fixed, value) << text;
  }
}

TEST(RenderScaleParse, RefusesValuesOutsideTheUnitIntervalAndJunk) {
  for (const char* text : {"", "0", "-0.5", "1.0001", "2", "nan", "NaN", "inf", "-inf", "0.5x", " 0.5",
                           "0.5 ", "Auto", "1e400", "0x1p-1x"}) {
    auto r = parse_render_scale(text);
    ASSERT_FALSE(r.ok()) << "'" << text << "' was accepted";
    EXPECT_EQ(r.error().where, "--render-scale");
    EXPECT_NE(r.error().reason.find("(0, 1]"), std::string::npos) << r.error().reason;
  }
}

TEST(RenderScaleParse, ScaledExtentRoundsEachSideAndKeepsAPixel) {
  EXPECT_EQ(scaled_extent({128, 128}, 0.5f).width, 64u);
  EXPECT_EQ(scaled_extent({128, 128}, 0.5f).height, 64u);
  const VkExtent2D odd = scaled_extent({2064, 2208}, 0.3f);
  EXPECT_EQ(odd.width, 619u);   // 619.2
  EXPECT_EQ(odd.height, 662u);  // 662.4
  EXPECT_EQ(scaled_extent({640, 720}, 1.0f).width, 640u);
  EXPECT_EQ(scaled_extent({3, 3}, 0.01f).width, 1u);
}

// The controller's tests start from full size (the walkthrough's default start is lower).
FrameBudgetOptions from_full_size() {
  FrameBudgetOptions o;
  o.start = 1.0f;
  return o;
}

// Feeds `frames` frames whose time is cost_at_full × scale² + fixed (a frame whose cost follows
// its pixels), returns the scale after them.
float run(FrameBudget& b, int frames, double cost_at_full_ms, double period_ms, double fixed_ms = 0.0) {
  for (int i = 0; i < frames; ++i) {
    const double s = b.scale();
    b.add_frame(cost_at_full_ms * s * s + fixed_ms, period_ms);
  }
  return b.scale();
}

TEST(FrameBudget, AnImpossibleBudgetTakesTheScaleToTheFloorAndHoldsIt) {
  FrameBudget b(from_full_size());
  EXPECT_FLOAT_EQ(b.scale(), 1.0f);
  // 500 ms at full size against an 11.1 ms period (90 Hz): even the floor is over budget.
  const float s = run(b, 40, 500.0, 1000.0 / 90.0);
  EXPECT_FLOAT_EQ(s, 0.3f);
  EXPECT_FLOAT_EQ(run(b, 100, 500.0, 1000.0 / 90.0), 0.3f);
}

TEST(FrameBudget, ClearlyOverFramesDecideEarlyAndSettleFramesAreIgnored) {
  FrameBudgetOptions o = from_full_size();
  FrameBudget b(o);
  int changed_at = -1;
  for (int i = 0; i < 20 && changed_at < 0; ++i)
    if (b.add_frame(25.0, 10.0)) changed_at = i;
  // The warm-up frames, then quick_frames all over twice the period.
  EXPECT_EQ(changed_at, int(o.warmup_frames + o.quick_frames) - 1);
  EXPECT_LT(b.scale(), 1.0f);
  EXPECT_NEAR(b.last_decision_ms(), 25.0, 1e-9);
  EXPECT_FLOAT_EQ(b.scale(), 0.5f);  // sqrt(7.5 / 25) = 0.55, down to the step below
  // After a change only settle_frames are ignored; a window of ordinary times decides on its
  // median (here: still over, so down again).
  int next = -1;
  for (int i = 0; i < 40 && next < 0; ++i)
    if (b.add_frame(i % 2 ? 14.0 : 12.0, 10.0)) next = i;
  EXPECT_EQ(next, int(o.settle_frames + o.window_frames) - 1);
}

TEST(FrameBudget, SettlesInsideTheHysteresisBand) {
  FrameBudget b(from_full_size());
  // 40 ms at full size, 20 ms period: the scale should land where the frame is 12–18 ms.
  const float s = run(b, 200, 40.0, 20.0);
  const double t = 40.0 * s * s;
  EXPECT_GT(s, 0.3f);
  EXPECT_LT(s, 1.0f);
  EXPECT_LE(t, 0.9 * 20.0) << "scale " << s;
  EXPECT_GE(t, 0.6 * 20.0) << "scale " << s;  // below the band it would have raised
  // And it stays there: no oscillation once inside the band.
  int changes = 0;
  for (int i = 0; i < 200; ++i) changes += b.add_frame(40.0 * b.scale() * b.scale(), 20.0);
  EXPECT_EQ(changes, 0);
}

TEST(FrameBudget, RaisesBackWhenTheLoadDropsButNotAboveOne) {
  FrameBudget b(from_full_size());
  run(b, 60, 500.0, 10.0);
  ASSERT_FLOAT_EQ(b.scale(), 0.3f);
  // The load drops: full size now takes 2 ms of a 10 ms period.
  const float s = run(b, 400, 2.0, 10.0);
  EXPECT_FLOAT_EQ(s, 1.0f);
}

TEST(FrameBudget, RaisesAreBoundedAndScalesAreQuantized) {
  FrameBudgetOptions o = from_full_size();
  FrameBudget b(o);
  run(b, 60, 500.0, 10.0);
  ASSERT_FLOAT_EQ(b.scale(), 0.3f);
  float before = b.scale();
  for (int i = 0; i < 400; ++i) {
    if (b.add_frame(0.1, 10.0)) {
      EXPECT_LE(b.scale(), before * o.max_raise + 0.5f * o.quantum + 1e-5f);
      const float steps = b.scale() / o.quantum;
      EXPECT_NEAR(steps, std::round(steps), 1e-3) << b.scale();
      before = b.scale();
    }
  }
  EXPECT_FLOAT_EQ(b.scale(), 1.0f);
}

TEST(FrameBudget, TimesInsideTheBandNeverChangeTheScale) {
  FrameBudget b(from_full_size());
  int changes = 0;
  for (int i = 0; i < 500; ++i) changes += b.add_frame(i % 2 ? 7.0 : 8.5, 10.0);  // 70–85 % of the period
  EXPECT_EQ(changes, 0);
  EXPECT_FLOAT_EQ(b.scale(), 1.0f);
  // At 0.5 (25 ms frames against 10 ms: down to sqrt(7.5 / 25) = 0.55, then the step below), frames
  // just inside either edge of the band hold it, though the 75 % aim alone would move it: 65 %
  // of the period (0.5 · sqrt(75 / 65) rounds to 0.55) and 88 % (to 0.45).
  for (int i = 0; i < 20 && b.scale() == 1.0f; ++i) b.add_frame(25.0, 10.0);
  ASSERT_FLOAT_EQ(b.scale(), 0.5f);
  for (double t : {6.5, 8.8})
    for (int i = 0; i < 200; ++i) changes += b.add_frame(t, 10.0);
  EXPECT_EQ(changes, 0);
  EXPECT_FLOAT_EQ(b.scale(), 0.5f);
}

TEST(FrameBudget, StartsAtHalfSizeAndRisesToFullWhereTheDeviceHasRoom) {
  FrameBudget b;
  EXPECT_FLOAT_EQ(b.scale(), 0.5f);
  // A device that renders full size in 2 ms of an 11.1 ms period: full size within 120 frames.
  EXPECT_FLOAT_EQ(run(b, 120, 2.0, 1000.0 / 90.0), 1.0f);
}

TEST(FrameBudget, IgnoresNonsensePeriodsAndTimes) {
  FrameBudget b(from_full_size());
  for (int i = 0; i < 50; ++i) {
    EXPECT_FALSE(b.add_frame(100.0, 0.0));
    EXPECT_FALSE(b.add_frame(std::numeric_limits<double>::quiet_NaN(), 10.0));
  }
  EXPECT_FLOAT_EQ(b.scale(), 1.0f);
}

}  // namespace
}  // namespace wifixr::app
