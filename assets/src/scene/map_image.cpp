// @brief PNG/JPEG decode and PNG encode through Debian's libstb (implementations live in libstb.so).
#include "assets/scene/map_image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/read_file.hpp"

namespace wifixr::assets {

Result<Rgba8Image> load_image(const std::filesystem::path& path) {
  // Regular files only, at most 1 GiB: a FIFO or /dev/zero as the map once read forever.
  WIFIXR_TRY_ASSIGN(auto read, read_file(path, "image file", kMaxLargeFileBytes));
  const std::string& data = read;
  if (data.empty()) return fail(path.string(), "image file is empty");
  if (data.size() > std::size_t(std::numeric_limits<int>::max()))
    return fail(path.string(), "image file too large");

  int w = 0, h = 0, channels = 0;
  const auto* bytes = reinterpret_cast<const stbi_uc*>(data.data());
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes, int(data.size()), &w, &h, &channels, 4), &stbi_image_free);
  if (!pixels) {
    const char* why = stbi_failure_reason();
    return fail(path.string(), std::string("image does not decode: ") + (why ? why : "unknown reason"));
  }
  if (w <= 0 || h <= 0) return fail(path.string(), "image has zero size");
  Rgba8Image img;
  img.width = std::uint32_t(w);
  img.height = std::uint32_t(h);
  const std::size_t n = std::size_t(w) * std::size_t(h) * 4;
  img.pixels.assign(pixels.get(), pixels.get() + n);
  return img;
}

Status write_png(const std::filesystem::path& path, const Rgba8Image& image) {
  if (image.width == 0 || image.height == 0) return fail(path.string(), "refusing to write a 0-sized image");
  if (image.width > 65535 || image.height > 65535)
    return fail(path.string(), "image too large for PNG writer");
  if (image.pixels.size() != std::size_t(image.width) * image.height * 4) {
    return fail(path.string(), "pixel buffer size does not match width × height × 4");
  }
  std::vector<std::byte> png;
  auto sink = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::byte>*>(context);
    const auto* b = static_cast<const std::byte*>(data);
    out->insert(out->end(), b, b + size);
  };
  if (!stbi_write_png_to_func(sink, &png, int(image.width), int(image.height), 4, image.pixels.data(),
                              int(image.width * 4)) ||
      png.empty()) {
    return fail(path.string(), "PNG encoding failed");
  }
  return write_file_atomic(path, std::span<const std::byte>(png));
}

}  // namespace wifixr::assets
