/// @brief A uniform 2D grid of nodes in the local ENU frame, the shape of every baked layer.
///
/// Node (i, j) sits at ENU (x0_m + i·cell_m, y0_m + j·cell_m): i runs east (0..nx−1), j runs
/// north (0..ny−1), so row 0 is the southern edge. Values are stored row-major, index j·nx + i.
/// A node's value stands for the square cell of side cell_m centred on it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wifixr::assets {

struct GridSpec {
  double x0_m = 0.0;    ///< ENU east of node (0, 0), the south-west node
  double y0_m = 0.0;    ///< ENU north of node (0, 0)
  double cell_m = 1.0;  ///< node spacing, metres (> 0)
  int nx = 0;           ///< nodes east-west (≥ 2 for a usable grid)
  int ny = 0;           ///< nodes south-north

  [[nodiscard]] double x_m(int i) const { return x0_m + cell_m * i; }
  [[nodiscard]] double y_m(int j) const { return y0_m + cell_m * j; }
  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
};

/// Smallest grid of spacing `cell_m` whose nodes cover [min_x, max_x] × [min_y, max_y] (metres,
/// ENU), centred on that rectangle; at least 2×2 nodes.
GridSpec grid_covering(double min_x_m, double min_y_m, double max_x_m, double max_y_m, double cell_m);

}  // namespace wifixr::assets
