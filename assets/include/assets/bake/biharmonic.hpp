/// @brief Scattered-data interpolation onto a grid: the exact biharmonic spline (Sandwell 1987,
/// MATLAB griddata 'v4') and a scalable grid solver for the same smoothing functional.
///
/// All positions are ENU metres; values are whatever the caller passes (dBm in the bake).
///
/// **Exact** (`BiharmonicSpline`): s(x) = Σ_j w_j g(|x − x_j|) [+ a0 + a1·x + a2·y] with
/// Sandwell's Green's function g(r) = r²(ln r − 1) (g(0) = 0), weights from a dense solve of
/// (G + 8πλ·I) w [+ P a] = z. λ = 0 interpolates the data exactly. Without the linear trend this
/// is MATLAB's 'v4'; with it (and Pᵀw = 0) it is the thin-plate smoothing spline minimising
///     Σ_i (z_i − s(x_i))² + λ ∫∫ (s_xx² + 2 s_xy² + s_yy²) dx dy,
/// because g = 8π·E − r² with E = r² ln r /(8π) the fundamental solution of the biharmonic
/// operator (Δ²E = δ), and the −r² part is a quadratic that the constraints turn into a
/// constant. Cost O(N³) time, O(N²) memory: use for N up to a few thousand.
///
/// **Grid** (`solve_thin_plate_grid`): minimises the same functional over grid-node values u,
/// with s = bilinear interpolation of u and the integral replaced by finite differences on the
/// grid (natural boundary conditions). The normal equations (AᵀA + λ/h²·Dᵀ D) u = Aᵀz are
/// solved matrix-free by Jacobi-preconditioned conjugate gradients, coarse-to-fine (each level
/// starts from the bilinear prolongation of the coarser solution, as in Briggs' minimum
/// curvature gridding and GMT's `surface`). The samples enter only through per-cell 4×4 sums,
/// so the cost is O(N) to accumulate plus O(grid · iterations), independent of N.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "assets/bake/grid.hpp"
#include "common/result.hpp"

namespace wifixr::assets {

struct ScatteredPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double value = 0.0;
};

/// Sandwell's biharmonic Green's function r²(ln r − 1), 0 at r = 0.
double biharmonic_green(double r_m);

class BiharmonicSpline {
 public:
  /// Fits the spline. `smoothing_m2` is λ (m², ≥ 0). Points at identical positions are
  /// averaged first; with fewer than 3 non-collinear points the linear trend is dropped. Fails
  /// when the system is still singular. Memory: 8·(N+3)² bytes.
  static Result<BiharmonicSpline> fit(std::span<const ScatteredPoint> points, double smoothing_m2,
                                      bool linear_trend);

  [[nodiscard]] double evaluate(double x_m, double y_m) const;
  /// Values at every node of `grid`, row-major, using `threads` threads.
  [[nodiscard]] std::vector<float> evaluate_grid(const GridSpec& grid, int threads) const;
  [[nodiscard]] std::size_t size() const { return x_.size(); }

 private:
  std::vector<double> x_, y_, w_;
  double a0_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double cx_ = 0.0, cy_ = 0.0;  // centring for numerical conditioning
};

struct GridSolveOptions {
  /// λ, m², ≥ 0 (same meaning as for BiharmonicSpline). Values below 0.01·cell² are raised to
  /// that floor: exact interpolation has no grid analogue (the grid is a least-squares fit).
  double smoothing_m2 = 0.0;
  /// Relative residual ‖r‖/‖Aᵀz‖ at which CG stops, per level. 1e-4 changes results by < 0.001 dB
  /// against 1e-6 on the tests' cases (the discretisation error is far larger).
  double tolerance = 1e-4;
  int max_iterations = 4000;  ///< per level
  int threads = 2;
};

struct GridSolveStats {
  int levels = 0;
  int fine_iterations = 0;
  int total_iterations = 0;
  double fine_relative_residual = 0.0;
  std::size_t points_used = 0;  ///< points inside the grid (others are ignored)
};

/// Solves the thin-plate smoothing problem on `grid`. Points outside the grid's node rectangle
/// are ignored. Fails when no point lies inside. Returned values are row-major over `grid`.
Result<std::vector<float>> solve_thin_plate_grid(std::span<const ScatteredPoint> points, const GridSpec& grid,
                                                 const GridSolveOptions& options,
                                                 GridSolveStats* stats = nullptr);

/// Distance (metres) from each node of `grid` to the nearest point, by an exact Euclidean
/// distance transform seeded with each point's offset from its nearest node (the result is
/// within one cell_m of the true distance). Points outside the grid count too if within one
/// cell of it. Row-major; +inf everywhere when no point is near the grid.
std::vector<float> distance_to_nearest(std::span<const ScatteredPoint> points, const GridSpec& grid);

}  // namespace wifixr::assets
