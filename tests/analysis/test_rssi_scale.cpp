// @brief The report's dBm colour scale and the texels the height slice samples it from.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/analysis/metrics.hpp"
#include "assets/analysis/report.hpp"
#include "assets/analysis/rssi_scale.hpp"

using namespace wifixr;

namespace {

int worst_difference(const assets::Rgba& a, const assets::Rgba& b) {
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
  return worst;
}

}  // namespace

// The slice's lookup: texel i holds scale_colour(i / 256), and a linear lookup between texels
// (what the GPU's filter does at u = (t · 256 + 0.5) / 257) gives scale_colour(t) to rounding.
TEST(RssiScale, RampTexelsReproduceTheReportsScale) {
  const auto texels = assets::rssi_ramp_texels();
  ASSERT_EQ(texels.size(), std::size_t(4 * assets::kRssiRampTexels));
  for (int k = 0; k <= 4; ++k) {  // the scale's stops fall on texels
    const std::size_t i = std::size_t(64 * k) * 4;
    EXPECT_EQ(worst_difference({texels[i], texels[i + 1], texels[i + 2], texels[i + 3]},
                               assets::scale_colour(k / 4.0)),
              0)
        << k;
  }
  for (double dbm = -110.0; dbm <= -20.0; dbm += 0.37) {
    const double t = std::clamp(assets::rssi_scale_t(dbm), 0.0, 1.0) * 256.0;
    const int i0 = std::min(255, int(t));
    const double f = t - i0;
    assets::Rgba lerp{};
    for (int c = 0; c < 4; ++c)
      lerp[std::size_t(c)] = std::uint8_t(std::lround((1.0 - f) * texels[std::size_t(i0 * 4 + c)] +
                                                      f * texels[std::size_t((i0 + 1) * 4 + c)]));
    EXPECT_LE(worst_difference(lerp, assets::rssi_colour(dbm)), 1) << dbm << " dBm";
  }
}

// The scale's ends and direction: −100 dBm dark blue, −30 dBm yellow, clamped beyond.
TEST(RssiScale, EndsAndClamp) {
  EXPECT_EQ(assets::rssi_colour(-100.0), assets::scale_colour(0.0));
  EXPECT_EQ(assets::rssi_colour(-30.0), assets::scale_colour(1.0));
  EXPECT_EQ(assets::rssi_colour(-140.0), assets::rssi_colour(-100.0));
  EXPECT_EQ(assets::rssi_colour(-10.0), assets::rssi_colour(-30.0));
  EXPECT_EQ(assets::rssi_colour(-65.0), assets::scale_colour(0.5));
}
