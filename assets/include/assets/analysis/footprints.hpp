/// @brief Building footprints recovered from a buildings mesh, for the propagation model
/// (walls) and the indoor/outdoor region: works for any scene, generated or imported.
///
/// Every vertical wall triangle (|normal.z| < 0.1) projects to a segment in the ENU plane; the
/// distinct segments are chained end to end (endpoints matched within 5 cm) into closed rings.
/// A courtyard's inner wall becomes a ring of its own, so under the even–odd rule of
/// inside_polygon() per ring the courtyard counts as indoors for the indoor loss (walls are still
/// counted correctly). Open chains (a mesh with holes) are dropped and counted.
#pragma once

#include <vector>

#include "assets/scene/mesh.hpp"
#include "assets/survey/propagation.hpp"

namespace wifixr::assets {

struct MeshFootprints {
  std::vector<CampusFootprint> rings;
  std::size_t open_chains = 0;
};

MeshFootprints footprints_from_mesh(const Mesh& buildings);

}  // namespace wifixr::assets
