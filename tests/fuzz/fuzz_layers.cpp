// @brief libFuzzer: the baked layers file reader (.wfl: header, offsets, CRC, JSON metadata).
#include <span>

#include "assets/bake/layers.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wifixr::assets;
  auto bytes = std::as_bytes(std::span(data, size));
  auto layers = parse_layers("fuzz.wfl", bytes);
  if (layers.ok()) {
    // Whatever parses must be self-consistent enough to index and to check against a scene.
    const BakedLayers& L = layers.value();
    for (std::size_t l = 0; l < L.layers.size(); ++l) (void)L.values(l)[L.layer_size() - 1];
    (void)check_layers_origin(L, L.origin, "fuzz.wfl");
  }
  return 0;
}
