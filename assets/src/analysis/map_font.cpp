// @brief The maps' lettering: a TrueType font rasterised by stb_truetype (implementation in
// Debian's libstb), blended as coverage over the figure.
#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/blend.hpp"
#include "assets/analysis/map_plot.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

struct MapFont::Face {
  std::string bytes;  // stbtt_fontinfo points into these
  stbtt_fontinfo info{};
  int cap_units = 0;  // the capital H's height, font units
  int fallback = 0;   // the glyph of '?'
};

namespace {

constexpr std::size_t kMaxFontBytes = std::size_t{64} << 20;

float em_px(int size) {
  return static_cast<float>(4 + 8 * std::max(size, 1));
}

// The next code point of UTF-8 `s` from `i` (advanced past it); '?' for a byte that starts no
// valid sequence (that byte alone is consumed).
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  if (b < 0x80) return b;
  const int extra = b >= 0xF5 ? -1 : b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC2 ? 1 : -1;
  if (extra < 0 || i + static_cast<std::size_t>(extra) > s.size()) return U'?';
  char32_t cp = b & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
    if ((c & 0xC0) != 0x80) return U'?';
    cp = (cp << 6) | (c & 0x3F);
  }
  const char32_t least[] = {0, 0x80, 0x800, 0x10000};
  if (cp < least[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp < 0xE000)) return U'?';
  i += static_cast<std::size_t>(extra);
  return cp;
}

// The font's glyphs for `text`, '?' standing in for what it lacks.
std::vector<int> glyphs_of(const stbtt_fontinfo& info, int fallback, std::string_view text) {
  std::vector<int> out;
  for (std::size_t i = 0; i < text.size();) {
    const int g = stbtt_FindGlyphIndex(&info, static_cast<int>(next_code_point(text, i)));
    out.push_back(g ? g : fallback);
  }
  return out;
}

// Pen positions (pixels from the start) of each glyph and, last, the end: advances plus kerning.
std::vector<float> pen_positions(const stbtt_fontinfo& info, const std::vector<int>& glyphs, float scale) {
  std::vector<float> pen{0.0f};
  for (std::size_t k = 0; k < glyphs.size(); ++k) {
    int advance = 0, lsb = 0;
    stbtt_GetGlyphHMetrics(&info, glyphs[k], &advance, &lsb);
    const int kern = k + 1 < glyphs.size() ? stbtt_GetGlyphKernAdvance(&info, glyphs[k], glyphs[k + 1]) : 0;
    pen.push_back(pen.back() + static_cast<float>(advance + kern) * scale);
  }
  return pen;
}

// One glyph's coverage bitmap at a sub-pixel x, blended with its box's top-left at (x0, y0)
// plus the glyph's own offsets; `spread` > 0 blends the bitmap's dilation instead (the halo).
void draw_glyph(Rgba8Image& im, const stbtt_fontinfo& info, int glyph, float scale, float pen_x, int baseline,
                Rgba colour, int spread) {
  const float whole = std::floor(pen_x), shift = pen_x - whole;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  stbtt_GetGlyphBitmapBoxSubpixel(&info, glyph, scale, scale, shift, 0.0f, &x0, &y0, &x1, &y1);
  const int w = x1 - x0, h = y1 - y0;
  if (w <= 0 || h <= 0) return;
  std::vector<unsigned char> cov(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  stbtt_MakeGlyphBitmapSubpixel(&info, cov.data(), w, h, w, scale, scale, shift, 0.0f, glyph);
  const int ox = static_cast<int>(whole) + x0, oy = baseline + y0;
  for (int y = -spread; y < h + spread; ++y) {
    for (int x = -spread; x < w + spread; ++x) {
      int c = 0;
      for (int dy = -spread; dy <= spread; ++dy) {
        for (int dx = -spread; dx <= spread; ++dx) {
          const int sx = x + dx, sy = y + dy;
          if (sx >= 0 && sy >= 0 && sx < w && sy < h)
            c = std::max<int>(c, cov[static_cast<std::size_t>(sy * w + sx)]);
        }
      }
      analysis_detail::blend(im, ox + x, oy + y, colour, c);
    }
  }
}

}  // namespace

Result<MapFont> MapFont::load(const std::filesystem::path& ttf) {
  auto read = read_file(ttf, "font file", kMaxFontBytes);
  if (!read.ok() && read.error().kind == ErrorKind::kNotFound) {
    return fail(ttf.string(),
                "the report maps' font is missing: install the Debian package fonts-dejavu-core "
                "(scripts/packages.txt)",
                ErrorKind::kNotFound);
  }
  WIFIXR_TRY_ASSIGN(auto bytes, std::move(read));
  auto face = std::make_shared<Face>();
  face->bytes = std::move(bytes);
  const auto* data = reinterpret_cast<const unsigned char*>(face->bytes.data());
  const int offset = face->bytes.size() >= 12 ? stbtt_GetFontOffsetForIndex(data, 0) : -1;
  if (offset < 0 || !stbtt_InitFont(&face->info, data, offset)) {
    return fail(ttf.string(), "not a TrueType font (stb_truetype cannot read it)");
  }
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  face->fallback = stbtt_FindGlyphIndex(&face->info, '?');
  if (!face->fallback || !stbtt_GetCodepointBox(&face->info, 'H', &x0, &y0, &x1, &y1) || y1 <= 0) {
    return fail(ttf.string(), "the font has no Latin letters ('H', '?')");
  }
  face->cap_units = y1;
  return MapFont(std::move(face));
}

int MapFont::draw(Rgba8Image& image, int x, int y, std::string_view text, int size, Rgba colour,
                  bool halo) const {
  const stbtt_fontinfo& info = face_->info;
  const float scale = stbtt_ScaleForMappingEmToPixels(&info, em_px(size));
  const int baseline = y + static_cast<int>(std::lround(static_cast<float>(face_->cap_units) * scale));
  const std::vector<int> glyphs = glyphs_of(info, face_->fallback, text);
  const std::vector<float> pen = pen_positions(info, glyphs, scale);
  const auto fx = static_cast<float>(x);
  if (halo) {
    const Rgba light{255, 255, 255, static_cast<std::uint8_t>(colour[3] * 3 / 4)};
    for (std::size_t k = 0; k < glyphs.size(); ++k)
      draw_glyph(image, info, glyphs[k], scale, fx + pen[k], baseline, light, 1);
  }
  for (std::size_t k = 0; k < glyphs.size(); ++k)
    draw_glyph(image, info, glyphs[k], scale, fx + pen[k], baseline, colour, 0);
  return x + static_cast<int>(std::ceil(pen.back()));
}

int MapFont::width(std::string_view text, int size) const {
  const stbtt_fontinfo& info = face_->info;
  const float scale = stbtt_ScaleForMappingEmToPixels(&info, em_px(size));
  return static_cast<int>(
      std::ceil(pen_positions(info, glyphs_of(info, face_->fallback, text), scale).back()));
}

std::string MapFont::fit(std::string_view text, int size, int max_px) const {
  if (width(text, size) <= max_px) return std::string(text);
  std::vector<std::size_t> ends;  // byte offsets after each character
  for (std::size_t i = 0; i < text.size();) {
    next_code_point(text, i);
    ends.push_back(i);
  }
  for (std::size_t n = ends.size(); n-- > 0;) {
    std::string s = std::string(text.substr(0, ends[n])) + "\u2026";
    if (width(s, size) <= max_px) return s;
  }
  return "\u2026";
}

Result<MapFont> map_font() {
  static const Result<MapFont> font = MapFont::load(kMapFontPath);
  return font;
}

}  // namespace wifixr::assets
