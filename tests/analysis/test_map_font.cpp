// @brief The maps' lettering (MapFont, DejaVu Sans through stb_truetype): where ink lands, widths,
// characters outside ASCII, the fallback '?', fitting labels, the halo, and a missing font.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "assets/analysis/map_plot.hpp"

using namespace wifixr::assets;

namespace {

Rgba8Image paper(std::uint32_t w, std::uint32_t h, std::uint8_t grey = 255) {
  Rgba8Image im;
  im.width = w;
  im.height = h;
  im.pixels.assign(std::size_t{w} * h * 4, grey);
  return im;
}

/// The box of pixels that are not `grey`: {x0, y0, x1, y1} (exclusive ends), x0 = -1 when none.
std::array<int, 4> ink_box(const Rgba8Image& im, std::uint8_t grey = 255) {
  std::array<int, 4> b{-1, -1, -1, -1};
  for (int y = 0; y < int(im.height); ++y) {
    for (int x = 0; x < int(im.width); ++x) {
      if (im.pixels[(std::size_t(y) * im.width + std::size_t(x)) * 4] == grey) continue;
      if (b[0] < 0) b = {x, y, x + 1, y + 1};
      b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x + 1), std::max(b[3], y + 1)};
    }
  }
  return b;
}

Rgba8Image drawn(const MapFont& font, const std::string& text, int size = 1) {
  auto im = paper(200, 60);
  font.draw(im, 10, 20, text, size, {0, 0, 0, 255});
  return im;
}

const MapFont& font() {
  static const MapFont f = [] {
    auto r = map_font();
    if (!r.ok()) ADD_FAILURE() << r.error().message();
    return *r;
  }();
  return f;
}

}  // namespace

TEST(MapFont, CapitalsTopAtYAndInkWithinTheAdvance) {
  auto im = paper(200, 60);
  const int end = font().draw(im, 10, 20, "HIL", 1, {0, 0, 0, 255});
  EXPECT_EQ(end, 10 + font().width("HIL", 1));
  const auto b = ink_box(im);
  ASSERT_GE(b[0], 0) << "nothing drawn";
  EXPECT_NEAR(b[1], 20, 1);        // the capitals' top
  EXPECT_NEAR(b[3] - b[1], 9, 1);  // 9 px capitals at size 1, no descender in "HIL"
  EXPECT_GE(b[0], 10);
  EXPECT_LE(b[2], end + 1);
  im = paper(200, 60);
  font().draw(im, 10, 20, "HIL", 2, {0, 0, 0, 255});
  EXPECT_NEAR(ink_box(im)[3] - ink_box(im)[1], 15, 1);  // headings
}

TEST(MapFont, AntialiasedGreysBetweenInkAndPaper) {
  const auto im = drawn(font(), "Wireless coverage");
  int greys = 0;
  for (std::size_t i = 0; i < im.pixels.size(); i += 4) greys += im.pixels[i] > 0 && im.pixels[i] < 255;
  EXPECT_GT(greys, 40);
}

TEST(MapFont, WidthsGrowWithTextAndSize) {
  EXPECT_EQ(font().width("", 1), 0);
  EXPECT_LT(font().width("eduroam", 1), font().width("eduroam ch11", 1));
  EXPECT_LT(font().width("eduroam", 1), font().width("eduroam", 2));
}

TEST(MapFont, LettersBeyondAsciiAndTheFallback) {
  EXPECT_NE(drawn(font(), "Caf\xC3\xA9").pixels, drawn(font(), "Cafe").pixels);  // é has its accent
  EXPECT_NE(drawn(font(),
                  "\xE2\x88\x92"
                  "67")
                .pixels,
            drawn(font(), "?67").pixels);  // U+2212 minus
  EXPECT_EQ(drawn(font(),
                  "a\xFF"
                  "b")
                .pixels,
            drawn(font(), "a?b").pixels);                                            // not UTF-8
  EXPECT_EQ(drawn(font(), "a\xC3").pixels, drawn(font(), "a?").pixels);              // cut short
  EXPECT_EQ(drawn(font(), "a\xF4\x8F\xBF\xBF").pixels, drawn(font(), "a?").pixels);  // U+10FFFF: no glyph
}

TEST(MapFont, FitShortensWithAnEllipsis) {
  const std::string label = "a network name much longer than the legend has room for";
  EXPECT_EQ(font().fit("short", 1, 200), "short");
  const std::string fitted = font().fit(label, 1, 120);
  EXPECT_LE(font().width(fitted, 1), 120);
  EXPECT_GT(font().width(fitted, 1), 100);
  EXPECT_EQ(fitted.substr(fitted.size() - 3), "\u2026");
  EXPECT_EQ(label.rfind(fitted.substr(0, fitted.size() - 3), 0), 0u);
  const std::string accents = font().fit("\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9", 1, 20);
  EXPECT_EQ((accents.size() - 3) % 2, 0u) << "cut inside a character: " << accents;
}

TEST(MapFont, HaloLightensAroundTheLetters) {
  auto plain = paper(120, 40, 60), haloed = paper(120, 40, 60);
  font().draw(plain, 10, 10, "Lab", 1, {0, 0, 0, 255});
  font().draw(haloed, 10, 10, "Lab", 1, {0, 0, 0, 255}, true);
  int lighter = 0;
  for (std::size_t i = 0; i < plain.pixels.size(); i += 4) lighter += haloed.pixels[i] > plain.pixels[i] + 40;
  EXPECT_GT(lighter, 30);
}

TEST(MapFont, AMissingOrBrokenFontIsAClearError) {
  auto r = MapFont::load("/nonexistent/DejaVuSans.ttf");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "/nonexistent/DejaVuSans.ttf: the report maps' font is missing: install the Debian package "
            "fonts-dejavu-core (scripts/packages.txt)");
  const auto junk = std::filesystem::temp_directory_path() / "wifixr_not_a_font.ttf";
  std::ofstream(junk) << "this is not a font file at all";
  r = MapFont::load(junk);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("not a TrueType font"), std::string::npos) << r.error().message();
  std::filesystem::remove(junk);
}
