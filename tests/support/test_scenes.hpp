/// @brief Small hand-built scenes for render tests whose answers are known analytically.
#pragma once

#include <glm/vec3.hpp>

#include "assets/scene/scene.hpp"

namespace wifixr::test {

/// Appends an axis-aligned box (ENU metres) with outward flat normals and CCW faces.
void append_box(assets::Mesh& mesh, glm::vec3 min, glm::vec3 max, glm::vec3 color);

/// A scene with one map quad (checkerboard, `half_size_m` around the origin), the given
/// buildings mesh, and no trees. Sun from the south-east at 45°.
assets::Scene make_test_scene(assets::Mesh buildings, float half_size_m = 200.0f);

}  // namespace wifixr::test
