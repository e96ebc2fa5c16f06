/// @brief Golden-image comparison for image tests (Filament-style per-test tolerance).
///
/// Goldens live in tests/goldens/<name>.png and are rendered on lavapipe. A comparison passes
/// when at most `max_differing_fraction` of pixels differ by more than `max_channel_diff` in any
/// channel. On failure (or a missing golden) it writes test-output/<name>.actual.png and
/// <name>.diff.png (differing pixels red over a dimmed actual); scripts/approve-goldens.sh copies
/// reviewed actual images over the goldens.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "assets/scene/map_image.hpp"

namespace wifixr::test {

struct ImageTolerance {
  int max_channel_diff = 3;               ///< 0–255 per channel
  double max_differing_fraction = 0.002;  ///< share of pixels allowed beyond max_channel_diff
};

::testing::AssertionResult matches_golden(const assets::Rgba8Image& actual, const std::string& name,
                                          const ImageTolerance& tolerance = {});

/// The same comparison against an image the test made itself (e.g. a full-size render scaled
/// down). On failure writes test-output/images/<name>.actual.png, <name>.expected.png and
/// <name>.diff.png.
::testing::AssertionResult matches_image(const assets::Rgba8Image& actual, const assets::Rgba8Image& expected,
                                         const std::string& name, const ImageTolerance& tolerance = {});

}  // namespace wifixr::test
