/// @brief glTF 2.0 (.glb / .gltf) → one flattened Mesh in the ENU frame (via tinygltf).
#pragma once

#include <filesystem>

#include "assets/scene/mesh.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

/// Loads every triangle primitive of the default scene (or all nodes when none), applies node
/// transforms, converts glTF axes to ENU (x, −z, y), and merges them into one mesh. Normals come
/// from NORMAL (or are computed flat when absent); colours from COLOR_0, else the material's
/// baseColorFactor, else 0.8 grey. Errors (missing file, not glTF, bad accessor, no triangles)
/// name the file and the reason.
Result<Mesh> load_gltf_mesh(const std::filesystem::path& path);

/// Writes `mesh` (ENU positions, converted back to glTF axes) as a binary .glb with POSITION,
/// NORMAL, COLOR_0 and 32-bit indices. Atomic (temp file + rename).
Status write_glb(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace wifixr::assets
