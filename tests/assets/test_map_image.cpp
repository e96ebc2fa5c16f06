// @brief Map images: decode errors name the file; PNG write/read round trip is exact.
#include <gtest/gtest.h>

#include "assets/scene/map_image.hpp"
#include "test_util.hpp"

namespace wifixr::assets {
namespace {

namespace fs = std::filesystem;

Rgba8Image small_image() {
  Rgba8Image img;
  img.width = 3;
  img.height = 2;
  img.pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40, 200, 100, 50, 0, 1, 2, 3, 4};
  return img;
}

TEST(MapImage, PngRoundTripIsExact) {
  const fs::path p = test::scratch_dir() / "small.png";
  ASSERT_TRUE(write_png(p, small_image()).ok());
  auto back = load_image(p);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->width, 3u);
  EXPECT_EQ(back->height, 2u);
  EXPECT_EQ(back->pixels, small_image().pixels);
}

TEST(MapImage, FileThatDoesNotDecodeIsAnError) {
  const fs::path p = test::scratch_dir() / "map.png";
  test::write_text(p, "<html>404 not found</html>");
  auto img = load_image(p);
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().where, p.string());
  EXPECT_NE(img.error().reason.find("does not decode"), std::string::npos) << img.error().message();
}

TEST(MapImage, TruncatedPngIsAnError) {
  const fs::path dir = test::scratch_dir();
  Rgba8Image big;
  big.width = big.height = 64;
  big.pixels.resize(64 * 64 * 4);
  for (std::size_t i = 0; i < big.pixels.size(); ++i) big.pixels[i] = std::uint8_t(i * 7);
  ASSERT_TRUE(write_png(dir / "full.png", big).ok());
  const std::string bytes = test::read_text(dir / "full.png");
  test::write_text(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  auto img = load_image(dir / "cut.png");
  ASSERT_FALSE(img.ok());
  EXPECT_NE(img.error().message().find("cut.png"), std::string::npos);
}

TEST(MapImage, MissingAndEmptyFilesAreErrors) {
  const fs::path dir = test::scratch_dir();
  auto missing = load_image(dir / "none.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().reason.find("does not exist"), std::string::npos);
  test::write_text(dir / "empty.png", "");
  auto empty = load_image(dir / "empty.png");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().reason.find("empty"), std::string::npos);
}

TEST(MapImage, WritePngRejectsInconsistentImages) {
  const fs::path dir = test::scratch_dir();
  Rgba8Image bad = small_image();
  bad.pixels.pop_back();
  EXPECT_FALSE(write_png(dir / "bad.png", bad).ok());
  EXPECT_FALSE(write_png(dir / "zero.png", Rgba8Image{}).ok());
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace wifixr::assets
