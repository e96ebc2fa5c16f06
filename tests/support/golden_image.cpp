// @brief matches_golden: per-pixel tolerance comparison, actual/diff output on failure.
#include "golden_image.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace wifixr::test {

namespace {

// Compares `actual` with `expected`; on failure writes the actual and diff images next to
// `actual_path` and calls `failure` with the reason.
template <typename Failure>
::testing::AssertionResult compare(const assets::Rgba8Image& actual, const assets::Rgba8Image& expected,
                                   const std::string& what, const ImageTolerance& tolerance,
                                   const std::filesystem::path& diff_path, Failure failure) {
  if (expected.width != actual.width || expected.height != actual.height) {
    std::ostringstream s;
    s << "size " << actual.width << "x" << actual.height << " differs from " << what << " " << expected.width
      << "x" << expected.height;
    return failure(s.str());
  }
  assets::Rgba8Image diff = actual;
  std::size_t differing = 0;
  int worst = 0;
  const std::size_t pixels = std::size_t{actual.width} * actual.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    int d = 0;
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(int(actual.pixels[i * 4 + c]) - int(expected.pixels[i * 4 + c])));
    worst = std::max(worst, d);
    std::uint8_t* px = &diff.pixels[i * 4];
    if (d > tolerance.max_channel_diff) {
      ++differing;
      px[0] = 255, px[1] = 0, px[2] = 0, px[3] = 255;
    } else {
      px[0] = std::uint8_t(px[0] / 4), px[1] = std::uint8_t(px[1] / 4), px[2] = std::uint8_t(px[2] / 4),
      px[3] = 255;
    }
  }
  const double fraction = double(differing) / double(pixels);
  if (fraction > tolerance.max_differing_fraction) {
    (void)assets::write_png(diff_path, diff);
    std::ostringstream s;
    s << differing << " pixels (" << fraction * 100.0 << "%) differ by more than "
      << tolerance.max_channel_diff << " (allowed " << tolerance.max_differing_fraction * 100.0
      << "%), worst channel difference " << worst << "\n  diff: " << diff_path.string();
    return failure(s.str());
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

::testing::AssertionResult matches_golden(const assets::Rgba8Image& actual, const std::string& name,
                                          const ImageTolerance& tolerance) {
  namespace fs = std::filesystem;
  const fs::path golden_path = fs::path(WIFIXR_SOURCE_DIR) / "tests" / "goldens" / (name + ".png");
  const fs::path out_dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "images";
  const fs::path actual_path = out_dir / (name + ".actual.png");
  const fs::path diff_path = out_dir / (name + ".diff.png");
  fs::create_directories(out_dir);
  fs::remove(actual_path);
  fs::remove(diff_path);

  auto failure = [&](const std::string& why) {
    (void)assets::write_png(actual_path, actual);
    return ::testing::AssertionFailure() << name << ": " << why << "\n  actual: " << actual_path.string()
                                         << "\n  approve after review: scripts/approve-goldens.sh " << name;
  };
  if (!fs::exists(golden_path)) return failure("no golden image at " + golden_path.string());
  auto golden = assets::load_image(golden_path);
  if (!golden.ok()) return failure("golden does not load: " + golden.error().message());
  return compare(actual, *golden, "golden", tolerance, diff_path, failure);
}

::testing::AssertionResult matches_image(const assets::Rgba8Image& actual, const assets::Rgba8Image& expected,
                                         const std::string& name, const ImageTolerance& tolerance) {
  namespace fs = std::filesystem;
  const fs::path out_dir = fs::path(WIFIXR_TEST_OUTPUT_DIR) / "images";
  const fs::path actual_path = out_dir / (name + ".actual.png");
  const fs::path expected_path = out_dir / (name + ".expected.png");
  const fs::path diff_path = out_dir / (name + ".diff.png");
  fs::create_directories(out_dir);
  for (const auto& p : {actual_path, expected_path, diff_path}) fs::remove(p);
  auto failure = [&](const std::string& why) {
    (void)assets::write_png(actual_path, actual);
    (void)assets::write_png(expected_path, expected);
    return ::testing::AssertionFailure() << name << ": " << why << "\n  actual: " << actual_path.string()
                                         << "\n  expected: " << expected_path.string();
  };
  return compare(actual, expected, "expected", tolerance, diff_path, failure);
}

}  // namespace wifixr::test
