// @brief Exact biharmonic spline (dense Eigen solve) and the coarse-to-fine thin-plate grid solver.
#include "assets/bake/biharmonic.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include "common/parallel_for.hpp"

namespace wifixr::assets {

double biharmonic_green(double r) {
  return r > 0.0 ? r * r * (std::log(r) - 1.0) : 0.0;
}

Result<BiharmonicSpline> BiharmonicSpline::fit(std::span<const ScatteredPoint> points, double smoothing_m2,
                                               bool linear_trend) {
  if (points.empty()) return fail("biharmonic", "no data points");
  if (smoothing_m2 < 0.0 || !std::isfinite(smoothing_m2)) return fail("biharmonic", "smoothing must be ≥ 0");
  // Average coincident points: G would have two equal rows.
  std::map<std::pair<double, double>, std::pair<double, int>> unique;
  for (const auto& p : points) {
    auto& [sum, n] = unique[{p.x_m, p.y_m}];
    sum += p.value;
    ++n;
  }
  BiharmonicSpline s;
  double cx = 0, cy = 0;
  for (const auto& [xy, v] : unique) {
    cx += xy.first;
    cy += xy.second;
  }
  cx /= static_cast<double>(unique.size());
  cy /= static_cast<double>(unique.size());
  s.cx_ = cx;
  s.cy_ = cy;
  std::vector<double> z;
  for (const auto& [xy, v] : unique) {
    s.x_.push_back(xy.first - cx);
    s.y_.push_back(xy.second - cy);
    z.push_back(v.first / v.second);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(s.x_.size());
  if (n == 1) {  // a single point: the spline is its value everywhere
    s.w_ = {0.0};
    s.a0_ = z[0];
    return s;
  }
  if (linear_trend) {
    // Collinear points cannot fix a plane: fall back to the pure Green's-function sum ('v4').
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < s.x_.size(); ++i) {
      sxx += s.x_[i] * s.x_[i];
      sxy += s.x_[i] * s.y_[i];
      syy += s.y_[i] * s.y_[i];
    }
    const double det = sxx * syy - sxy * sxy, tr = sxx + syy;
    if (n < 3 || det <= 1e-10 * tr * tr) linear_trend = false;
  }
  const Eigen::Index m = n + (linear_trend ? 3 : 0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  const double diag = 8.0 * std::numbers::pi * smoothing_m2;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = s.x_[static_cast<std::size_t>(i)] - s.x_[static_cast<std::size_t>(j)];
      const double dy = s.y_[static_cast<std::size_t>(i)] - s.y_[static_cast<std::size_t>(j)];
      a(i, j) = biharmonic_green(std::sqrt(dx * dx + dy * dy));
    }
    a(j, j) += diag;
    b(j) = z[static_cast<std::size_t>(j)];
  }
  if (linear_trend) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double px[3] = {1.0, s.x_[static_cast<std::size_t>(i)], s.y_[static_cast<std::size_t>(i)]};
      for (int k = 0; k < 3; ++k) {
        a(i, n + k) = px[k];
        a(n + k, i) = px[k];
      }
    }
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  Eigen::VectorXd w = lu.solve(b);
  // PartialPivLU does not report singularity: check the solution instead.
  const double residual = (a * w - b).norm() / std::max(1e-300, b.norm());
  if (!w.allFinite() || residual > 1e-6) {
    return fail("biharmonic", "singular system (collinear or repeated points?): relative residual " +
                                  std::to_string(residual));
  }
  s.w_.assign(w.data(), w.data() + n);
  if (linear_trend) {
    s.a0_ = w(n);
    s.a1_ = w(n + 1);
    s.a2_ = w(n + 2);
  }
  return s;
}

double BiharmonicSpline::evaluate(double x_m, double y_m) const {
  const double x = x_m - cx_, y = y_m - cy_;
  double v = a0_ + a1_ * x + a2_ * y;
  for (std::size_t j = 0; j < x_.size(); ++j) {
    const double dx = x - x_[j], dy = y - y_[j];
    const double r2 = dx * dx + dy * dy;
    // r²(ln r − 1) = r²(½ ln r² − 1)
    if (r2 > 0.0) v += w_[j] * r2 * (0.5 * std::log(r2) - 1.0);
  }
  return v;
}

std::vector<float> BiharmonicSpline::evaluate_grid(const GridSpec& grid, int threads) const {
  std::vector<float> out(grid.count());
  parallel_for(static_cast<std::size_t>(grid.ny), threads, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        out[grid.index(i, static_cast<int>(j))] =
            static_cast<float>(evaluate(grid.x_m(i), grid.y_m(static_cast<int>(j))));
      }
    }
  });
  return out;
}

namespace {

constexpr double kLambdaFloorPerCell2 = 0.01;

// One level of the grid solver: the normal-equation operator in matrix-free form.
struct Level {
  GridSpec g;
  std::vector<double> blocks;  // per cell: 10 entries of the symmetric 4×4 AᵀA block
  std::vector<double> rhs;     // Aᵀ(z − mean) per node
  std::vector<double> diag;    // operator diagonal (Jacobi preconditioner)
  double penalty = 0.0;        // λ / h²
  double ridge = 0.0;
  std::size_t used = 0;
  std::vector<double> coef;    // 13-point stencil per node (see assemble())
  std::vector<double> padded;  // scratch: input with a 2-node halo
};

// Index of entry (a, b), a ≤ b, in the 10-entry packed 4×4 block.
constexpr int kPacked[4][4] = {{0, 1, 2, 3}, {1, 4, 5, 6}, {2, 5, 7, 8}, {3, 6, 8, 9}};

void accumulate(Level& L, std::span<const ScatteredPoint> pts, double mean) {
  const GridSpec& g = L.g;
  const std::size_t cells = static_cast<std::size_t>(g.nx - 1) * static_cast<std::size_t>(g.ny - 1);
  L.blocks.assign(cells * 10, 0.0);
  L.rhs.assign(g.count(), 0.0);
  L.used = 0;
  const double xmax = g.nx - 1, ymax = g.ny - 1;
  for (const auto& p : pts) {
    const double fx = (p.x_m - g.x0_m) / g.cell_m, fy = (p.y_m - g.y0_m) / g.cell_m;
    if (!(fx >= 0.0 && fx <= xmax && fy >= 0.0 && fy <= ymax)) continue;
    const int i = std::min(static_cast<int>(fx), g.nx - 2), j = std::min(static_cast<int>(fy), g.ny - 2);
    const double tx = fx - i, ty = fy - j;
    const double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    double* blk = &L.blocks[(static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx - 1) +
                             static_cast<std::size_t>(i)) *
                            10];
    for (int a = 0; a < 4; ++a) {
      for (int b = a; b < 4; ++b) blk[kPacked[a][b]] += w[a] * w[b];
    }
    const double z = p.value - mean;
    L.rhs[g.index(i, j)] += w[0] * z;
    L.rhs[g.index(i + 1, j)] += w[1] * z;
    L.rhs[g.index(i, j + 1)] += w[2] * z;
    L.rhs[g.index(i + 1, j + 1)] += w[3] * z;
    ++L.used;
  }
}

// The operator couples a node with 13 neighbours: |di|,|dj| ≤ 1 and (±2, 0), (0, ±2).
constexpr int kOffsets = 13;
constexpr int kOffDi[kOffsets] = {0, -1, 1, 0, 0, -1, 1, -1, 1, -2, 2, 0, 0};
constexpr int kOffDj[kOffsets] = {0, 0, 0, -1, 1, -1, -1, 1, 1, 0, 0, -2, 2};
int offset_index(int di, int dj) {
  for (int k = 0; k < kOffsets; ++k) {
    if (kOffDi[k] == di && kOffDj[k] == dj) return k;
  }
  return -1;
}

// Assembles the normal-equation operator (data blocks + λ/h² thin-plate penalty + ridge) as a
// 13-point stencil per node, so that apply() is one tight loop.
void assemble(Level& L) {
  const GridSpec& g = L.g;
  const int nx = g.nx, ny = g.ny;
  L.coef.assign(g.count() * kOffsets, 0.0);
  auto add = [&](int i, int j, int i2, int j2, double v) {
    L.coef[g.index(i, j) * kOffsets + static_cast<std::size_t>(offset_index(i2 - i, j2 - j))] += v;
  };
  double data_sum = 0.0;
  for (int cj = 0; cj < ny - 1; ++cj) {
    for (int ci = 0; ci < nx - 1; ++ci) {
      const double* blk = &L.blocks[(static_cast<std::size_t>(cj) * static_cast<std::size_t>(nx - 1) +
                                     static_cast<std::size_t>(ci)) *
                                    10];
      const int ni[4] = {ci, ci + 1, ci, ci + 1}, nj[4] = {cj, cj, cj + 1, cj + 1};
      for (int a = 0; a < 4; ++a) {
        data_sum += blk[kPacked[a][a]];
        for (int b = 0; b < 4; ++b) add(ni[a], nj[a], ni[b], nj[b], blk[kPacked[a][b]]);
      }
    }
  }
  const double s = L.penalty;
  static constexpr double kSecond[3] = {1.0, -2.0, 1.0};
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i >= 1 && i <= nx - 2) {
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) add(i - 1 + a, j, i - 1 + b, j, s * kSecond[a] * kSecond[b]);
        }
      }
      if (j >= 1 && j <= ny - 2) {
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) add(i, j - 1 + a, i, j - 1 + b, s * kSecond[a] * kSecond[b]);
        }
      }
      if (i < nx - 1 && j < ny - 1) {
        static constexpr double kCross[4] = {1.0, -1.0, -1.0, 1.0};
        const int ni[4] = {i, i + 1, i, i + 1}, nj[4] = {j, j, j + 1, j + 1};
        for (int a = 0; a < 4; ++a) {
          for (int b = 0; b < 4; ++b) add(ni[a], nj[a], ni[b], nj[b], 2.0 * s * kCross[a] * kCross[b]);
        }
      }
    }
  }
  L.ridge = 1e-7 * (L.penalty + data_sum / static_cast<double>(g.count())) + 1e-12;
  L.diag.resize(g.count());
  for (std::size_t p = 0; p < g.count(); ++p) {
    L.coef[p * kOffsets] += L.ridge;
    L.diag[p] = L.coef[p * kOffsets];
  }
  L.blocks.clear();
  L.blocks.shrink_to_fit();
}

void apply(Level& L, const std::vector<double>& u, std::vector<double>& y, int threads) {
  const GridSpec& g = L.g;
  const int nx = g.nx, ny = g.ny, px = nx + 4;
  // Copy into a 2-node halo of zeros so the stencil loop needs no bounds checks (coefficients
  // towards missing neighbours are zero).
  L.padded.assign(static_cast<std::size_t>(px) * static_cast<std::size_t>(ny + 4), 0.0);
  for (int j = 0; j < ny; ++j) {
    std::copy(u.begin() + static_cast<std::ptrdiff_t>(g.index(0, j)),
              u.begin() + static_cast<std::ptrdiff_t>(g.index(0, j)) + nx,
              L.padded.begin() + static_cast<std::ptrdiff_t>((j + 2) * px + 2));
  }
  std::ptrdiff_t off[kOffsets];
  for (int k = 0; k < kOffsets; ++k) off[k] = kOffDj[k] * px + kOffDi[k];
  parallel_for(static_cast<std::size_t>(ny), threads, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j) {
      const double* up = L.padded.data() + (static_cast<std::ptrdiff_t>(j) + 2) * px + 2;
      const double* c = L.coef.data() + g.index(0, static_cast<int>(j)) * kOffsets;
      double* yp = y.data() + g.index(0, static_cast<int>(j));
      for (int i = 0; i < nx; ++i, c += kOffsets) {
        const double* q = up + i;
        double acc = 0.0;
        for (int k = 0; k < kOffsets; ++k) acc += c[k] * q[off[k]];
        yp[i] = acc;
      }
    }
  });
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Fine node (i, j) on the coarse grid of half its resolution: the corners of the coarse cell it
// lies in and their bilinear weights.
struct CoarseStencil {
  std::size_t c00, c10, c01, c11;
  double w00, w10, w01, w11;
};

// f(fine index, stencil) for every fine node: prolong() and its transpose share the stencil.
template <typename F>
void for_each_fine_node(const GridSpec& coarse, const GridSpec& fine, F&& f) {
  for (int j = 0; j < fine.ny; ++j) {
    const double fy = std::min(0.5 * j, coarse.ny - 1.0);
    const int cj = std::min(static_cast<int>(fy), coarse.ny - 2);
    const double ty = fy - cj;
    for (int i = 0; i < fine.nx; ++i) {
      const double fx = std::min(0.5 * i, coarse.nx - 1.0);
      const int ci = std::min(static_cast<int>(fx), coarse.nx - 2);
      const double tx = fx - ci;
      f(fine.index(i, j), CoarseStencil{coarse.index(ci, cj), coarse.index(ci + 1, cj),
                                        coarse.index(ci, cj + 1), coarse.index(ci + 1, cj + 1),
                                        (1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty});
    }
  }
}

std::vector<double> prolong(const GridSpec& coarse, const std::vector<double>& uc, const GridSpec& fine) {
  std::vector<double> uf(fine.count());
  for_each_fine_node(coarse, fine, [&](std::size_t f, const CoarseStencil& s) {
    uf[f] = s.w00 * uc[s.c00] + s.w10 * uc[s.c10] + s.w01 * uc[s.c01] + s.w11 * uc[s.c11];
  });
  return uf;
}

// Transpose of prolong(): the restriction that keeps the V-cycle symmetric.
std::vector<double> restrict_to(const GridSpec& coarse, const std::vector<double>& rf, const GridSpec& fine) {
  std::vector<double> rc(coarse.count(), 0.0);
  for_each_fine_node(coarse, fine, [&](std::size_t f, const CoarseStencil& s) {
    const double v = rf[f];
    rc[s.c00] += s.w00 * v;
    rc[s.c10] += s.w10 * v;
    rc[s.c01] += s.w01 * v;
    rc[s.c11] += s.w11 * v;
  });
  return rc;
}

// Multigrid V-cycle preconditioner over levels[k..]: damped Jacobi smoothing, rediscretised
// coarse operators (exact Galerkin for the data term, because bilinear∘bilinear is bilinear),
// dense Cholesky on the coarsest level.
struct Multigrid {
  std::vector<Level>& levels;
  int threads;
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> coarsest;  // per possible coarsest level index
  static constexpr int kSweeps = 2;
  static constexpr double kOmega = 0.6;

  static constexpr std::size_t kDenseMax = 3000;

  void factor_coarsest() {
    Level& L = levels.back();
    const std::size_t n = L.g.count();
    coarsest.clear();
    if (n > kDenseMax) return;  // elongated grid: coarsest level is smoothed, not solved
    Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    std::vector<double> e(n, 0.0), col(n);
    for (std::size_t c = 0; c < n; ++c) {
      e[c] = 1.0;
      apply(L, e, col, 1);
      e[c] = 0.0;
      for (std::size_t r = 0; r < n; ++r)
        a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = col[r];
    }
    coarsest.emplace_back(a);
  }

  void smooth(Level& L, const std::vector<double>& b, std::vector<double>& x, std::vector<double>& tmp) {
    for (int s = 0; s < kSweeps; ++s) {
      apply(L, x, tmp, threads);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += kOmega * (b[i] - tmp[i]) / L.diag[i];
    }
  }

  std::vector<double> vcycle(std::size_t k, const std::vector<double>& b) {
    Level& L = levels[k];
    if (k + 1 == levels.size()) {
      if (coarsest.empty()) {
        std::vector<double> x(b.size(), 0.0), tmp(b.size());
        for (int s = 0; s < 20; ++s) smooth(L, b, x, tmp);
        return x;
      }
      Eigen::Map<const Eigen::VectorXd> bb(b.data(), static_cast<Eigen::Index>(b.size()));
      Eigen::VectorXd x = coarsest.front().solve(bb);
      return std::vector<double>(x.data(), x.data() + x.size());
    }
    std::vector<double> x(b.size(), 0.0), tmp(b.size());
    smooth(L, b, x, tmp);
    apply(L, x, tmp, threads);
    for (std::size_t i = 0; i < x.size(); ++i) tmp[i] = b[i] - tmp[i];
    const Level& C = levels[k + 1];
    auto xc = vcycle(k + 1, restrict_to(C.g, tmp, L.g));
    auto corr = prolong(C.g, xc, L.g);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += corr[i];
    smooth(L, b, x, tmp);
    return x;
  }
};

// Multigrid-preconditioned CG on level k from the initial guess in u.
std::pair<int, double> pcg(Multigrid& mg, std::size_t k, std::vector<double>& u,
                           const GridSolveOptions& opt) {
  Level& L = mg.levels[k];
  const std::size_t n = u.size();
  std::vector<double> r(n), p(n), q(n);
  apply(L, u, q, opt.threads);
  for (std::size_t i = 0; i < n; ++i) r[i] = L.rhs[i] - q[i];
  const double bnorm = std::sqrt(dot(L.rhs, L.rhs));
  if (bnorm == 0.0) {
    std::fill(u.begin(), u.end(), 0.0);
    return {0, 0.0};
  }
  double rel = std::sqrt(dot(r, r)) / bnorm;
  if (rel <= opt.tolerance) return {0, rel};
  std::vector<double> z = mg.vcycle(k, r);
  p = z;
  double rz = dot(r, z);
  int it = 0;
  while (it < opt.max_iterations && rel > opt.tolerance) {
    apply(L, p, q, opt.threads);
    const double pq = dot(p, q);
    if (!(pq > 0.0)) break;
    const double alpha = rz / pq;
    double rr = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      u[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      rr += r[i] * r[i];
    }
    rel = std::sqrt(rr) / bnorm;
    ++it;
    if (rel <= opt.tolerance) break;
    z = mg.vcycle(k, r);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  return {it, rel};
}

}  // namespace

Result<std::vector<float>> solve_thin_plate_grid(std::span<const ScatteredPoint> points, const GridSpec& grid,
                                                 const GridSolveOptions& options, GridSolveStats* stats) {
  if (grid.nx < 2 || grid.ny < 2 || !(grid.cell_m > 0.0))
    return fail("grid solve", "grid must be at least 2×2 with cell > 0");
  if (options.smoothing_m2 < 0.0 || !std::isfinite(options.smoothing_m2))
    return fail("grid solve", "smoothing must be ≥ 0");
  // Levels from fine (0) to coarse: each halves the node count per axis.
  std::vector<Level> levels;
  GridSpec g = grid;
  for (;;) {
    Level L;
    L.g = g;
    levels.push_back(std::move(L));
    if (g.nx <= 12 || g.ny <= 12 || g.count() <= 400) break;
    GridSpec c = g;
    c.cell_m = 2.0 * g.cell_m;
    c.nx = g.nx / 2 + 1;
    c.ny = g.ny / 2 + 1;
    g = c;
  }
  double mean = 0.0;
  std::size_t inside = 0;
  {
    const double x1 = grid.x_m(grid.nx - 1), y1 = grid.y_m(grid.ny - 1);
    for (const auto& p : points) {
      if (p.x_m >= grid.x0_m && p.x_m <= x1 && p.y_m >= grid.y0_m && p.y_m <= y1) {
        mean += p.value;
        ++inside;
      }
    }
  }
  if (inside == 0) return fail("grid solve", "no data point lies inside the grid");
  mean /= static_cast<double>(inside);

  for (auto& L : levels) {
    // λ = 0 (interpolation) has no grid analogue: the floor keeps the energy term alive where
    // there are no data; at 1 m cells it changes the result by < 0.1 dB RMS (tests).
    const double lambda = std::max(options.smoothing_m2, kLambdaFloorPerCell2 * grid.cell_m * grid.cell_m);
    L.penalty = lambda / (L.g.cell_m * L.g.cell_m);
    accumulate(L, points, mean);
    assemble(L);
  }
  Multigrid mg{levels, options.threads, {}};
  mg.factor_coarsest();

  GridSolveStats st;
  st.levels = static_cast<int>(levels.size());
  // Nested iteration: solve each level from the prolonged coarser solution.
  std::vector<double> u(levels.back().g.count(), 0.0);
  {
    auto [it, rel] = pcg(mg, levels.size() - 1, u, options);
    st.total_iterations += it;
    if (levels.size() == 1) {
      st.fine_iterations = it;
      st.fine_relative_residual = rel;
    }
  }
  for (std::size_t k = levels.size() - 1; k-- > 0;) {
    u = prolong(levels[k + 1].g, u, levels[k].g);
    auto [it, rel] = pcg(mg, k, u, options);
    st.total_iterations += it;
    if (k == 0) {
      st.fine_iterations = it;
      st.fine_relative_residual = rel;
    }
  }
  st.points_used = levels.front().used;
  std::vector<float> out(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) out[i] = static_cast<float>(u[i] + mean);
  if (stats) *stats = st;
  return out;
}

std::vector<float> distance_to_nearest(std::span<const ScatteredPoint> points, const GridSpec& g) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> f(g.count(), kInf);
  for (const auto& p : points) {
    const double fx = (p.x_m - g.x0_m) / g.cell_m, fy = (p.y_m - g.y0_m) / g.cell_m;
    if (!(fx >= -1.0 && fx <= g.nx && fy >= -1.0 && fy <= g.ny)) continue;
    const int i = std::clamp(static_cast<int>(std::lround(fx)), 0, g.nx - 1);
    const int j = std::clamp(static_cast<int>(std::lround(fy)), 0, g.ny - 1);
    const double dx = p.x_m - g.x_m(i), dy = p.y_m - g.y_m(j);
    double& cur = f[g.index(i, j)];
    cur = std::min(cur, dx * dx + dy * dy);
  }
  // Felzenszwalb–Huttenlocher lower envelope of parabolas, first along rows then columns.
  auto transform = [](const double* in, double* out, int n, std::ptrdiff_t stride, double h2) {
    std::vector<int> v(static_cast<std::size_t>(n));
    std::vector<double> zb(static_cast<std::size_t>(n) + 1);
    int k = -1;
    for (int q = 0; q < n; ++q) {
      const double fq = in[q * stride];
      if (fq == kInf) continue;
      double s = 0.0;
      while (k >= 0) {
        const int p = v[static_cast<std::size_t>(k)];
        s = ((fq + h2 * q * q) - (in[p * stride] + h2 * p * p)) / (2.0 * h2 * (q - p));
        if (s <= zb[static_cast<std::size_t>(k)]) {
          --k;
        } else {
          break;
        }
      }
      ++k;
      v[static_cast<std::size_t>(k)] = q;
      zb[static_cast<std::size_t>(k)] = k == 0 ? -kInf : s;
      zb[static_cast<std::size_t>(k) + 1] = kInf;
    }
    if (k < 0) {
      for (int q = 0; q < n; ++q) out[q * stride] = kInf;
      return;
    }
    int m = 0;
    for (int q = 0; q < n; ++q) {
      while (zb[static_cast<std::size_t>(m) + 1] < q) ++m;
      const int p = v[static_cast<std::size_t>(m)];
      out[q * stride] = h2 * (q - p) * (q - p) + in[p * stride];
    }
  };
  const double h2 = g.cell_m * g.cell_m;
  std::vector<double> tmp(g.count());
  for (int j = 0; j < g.ny; ++j) transform(&f[g.index(0, j)], &tmp[g.index(0, j)], g.nx, 1, h2);
  for (int i = 0; i < g.nx; ++i) transform(&tmp[g.index(i, 0)], &f[g.index(i, 0)], g.ny, g.nx, h2);
  std::vector<float> out(g.count());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(std::sqrt(f[i]));
  return out;
}

}  // namespace wifixr::assets
