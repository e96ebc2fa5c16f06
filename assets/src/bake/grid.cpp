// @brief Grid construction.
#include "assets/bake/grid.hpp"

#include <cmath>

namespace wifixr::assets {

GridSpec grid_covering(double min_x_m, double min_y_m, double max_x_m, double max_y_m, double cell_m) {
  GridSpec g;
  g.cell_m = cell_m;
  const double w = std::max(0.0, max_x_m - min_x_m), h = std::max(0.0, max_y_m - min_y_m);
  g.nx = std::max(2, static_cast<int>(std::ceil(w / cell_m - 1e-9)) + 1);
  g.ny = std::max(2, static_cast<int>(std::ceil(h / cell_m - 1e-9)) + 1);
  g.x0_m = 0.5 * (min_x_m + max_x_m) - 0.5 * cell_m * (g.nx - 1);
  g.y0_m = 0.5 * (min_y_m + max_y_m) - 0.5 * cell_m * (g.ny - 1);
  return g;
}

}  // namespace wifixr::assets
