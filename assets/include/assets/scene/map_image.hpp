/// @brief The campus map image (PNG/JPEG) decoded to RGBA8, and where it lies on the ground.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "common/result.hpp"

namespace wifixr::assets {

/// Decoded image, row 0 at the top (north edge for a map), 4 bytes per pixel, sRGB-encoded.
struct Rgba8Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height * 4 bytes
};

/// Decodes PNG or JPEG (stb_image). A file that is missing, empty or does not decode gives an
/// error naming the file and the decoder's reason; a 0-sized image is an error.
Result<Rgba8Image> load_image(const std::filesystem::path& path);

/// Writes an RGBA8 image as PNG, atomically.
Status write_png(const std::filesystem::path& path, const Rgba8Image& image);

}  // namespace wifixr::assets
