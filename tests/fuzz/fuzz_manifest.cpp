// @brief libFuzzer: the scene manifest reader (JSON, nesting guard, every field's checks).
#include "assets/scene/manifest.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = wifixr::fuzz::as_file(data, size, "_scene.json");
  (void)wifixr::assets::load_manifest(path);
  return 0;
}
