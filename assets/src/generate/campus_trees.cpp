// @brief Tree planting: rows along roads and paths, then clusters on open lawn; never on hard ground.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <unordered_map>

#include "generate/campus_layout.hpp"

namespace wifixr::assets::campus {
namespace {

struct Species {
  const char* name;
  double h_lo, h_hi;          // height, metres
  double crown_lo, crown_hi;  // crown diameter as a share of height
};

// Common street and campus trees of the Maryland Piedmont.
constexpr Species kSpecies[] = {
    {"red maple", 9, 18, 0.55, 0.8},      {"willow oak", 12, 22, 0.6, 0.85},
    {"tulip poplar", 15, 26, 0.4, 0.55},  {"white oak", 12, 22, 0.7, 0.95},
    {"american elm", 12, 22, 0.6, 0.85},  {"eastern redbud", 5, 9, 0.8, 1.1},
    {"loblolly pine", 12, 24, 0.3, 0.45}, {"ginkgo", 9, 16, 0.45, 0.65},
};

class Planter {
 public:
  explicit Planter(Layout& layout) : L_(layout) {}

  Tree make(Rng& rng, glm::dvec2 p) const {
    const Species& s = kSpecies[rng.range(0, int(std::size(kSpecies)) - 1)];
    Tree t;
    t.pos = {std::round(p.x * 100.0) / 100.0, std::round(p.y * 100.0) / 100.0};
    t.height_m = std::round(rng.uniform(s.h_lo, s.h_hi) * 10.0) / 10.0;
    t.crown_m = std::round(t.height_m * rng.uniform(s.crown_lo, s.crown_hi) * 10.0) / 10.0;
    t.rotation_deg = double(rng.range(0, 359));
    t.species = s.name;
    return t;
  }

  /// Plants `t` when its trunk stands on lawn, its crown clears every building, and it keeps
  /// its distance from trees already planted.
  bool try_plant(const Tree& t) {
    const double r = t.crown_m / 2;
    constexpr double kTrunkClear = 1.5;
    if (!L_.open_lawn(t.pos, kTrunkClear)) return false;
    if (std::abs(t.pos.x) > L_.half_m - r || std::abs(t.pos.y) > L_.half_m - r) return false;
    for (const auto& b : L_.buildings) {
      if (b.bbox.distance(t.pos) < r + 1.0 && b.distance(t.pos) < r + 1.0) return false;
    }
    const auto [cx, cy] = cell_of(t.pos);
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        auto it = grid_.find(key(cx + dx, cy + dy));
        if (it == grid_.end()) continue;
        for (std::size_t k : it->second) {
          const Tree& o = L_.trees[k];
          if (glm::length(o.pos - t.pos) < std::max(3.5, 0.42 * (o.crown_m + t.crown_m))) return false;
        }
      }
    }
    grid_[key(cx, cy)].push_back(L_.trees.size());
    L_.trees.push_back(t);
    return true;
  }

 private:
  static constexpr double kCell = 10.0;  // larger than half the largest spacing tested
  std::pair<int, int> cell_of(glm::dvec2 p) const {
    return {int(std::floor(p.x / kCell)), int(std::floor(p.y / kCell))};
  }
  static std::int64_t key(int x, int y) { return (std::int64_t(x) << 32) ^ std::int64_t(std::uint32_t(y)); }

  Layout& L_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid_;
};

}  // namespace

Status plant_trees(std::uint64_t seed, Layout& L, int count) {
  Rng rng(seed ^ 0x7265657453ull);
  Planter planter(L);
  L.trees.clear();
  if (count <= 0) return Ok{};

  // Rows beside roads (beyond the sidewalk) and paths, both sides, ~10–16 m apart.
  std::vector<glm::dvec2> candidates;
  auto line_up = [&](const Strip& s, double offset) {
    const double len = glm::length(s.b - s.a);
    if (len < 1.0) return;
    const glm::dvec2 u = (s.b - s.a) / len, nrm{-u.y, u.x};
    for (int side = -1; side <= 1; side += 2) {
      for (double t = rng.uniform(2.0, 8.0); t < len; t += rng.uniform(10.0, 16.0)) {
        candidates.push_back(s.a + u * t + nrm * (side * offset) +
                             glm::dvec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)));
      }
    }
  };
  for (const auto& r : L.roads) line_up(r, r.width_m / 2 + L.sidewalk_m + 3.0);
  for (const auto& p : L.paths) line_up(p, p.width_m / 2 + 3.0);
  for (std::size_t i = candidates.size(); i > 1; --i) {
    std::swap(candidates[i - 1], candidates[std::size_t(rng.next() % i)]);
  }
  const int row_target = count * 11 / 20;
  for (const auto& c : candidates) {
    if (int(L.trees.size()) >= row_target) break;
    planter.try_plant(planter.make(rng, c));
  }

  // The rest in loose groves and as solitary trees on open lawn.
  const long max_attempts = 400L * count;
  long attempts = 0;
  while (int(L.trees.size()) < count && attempts < max_attempts) {
    const glm::dvec2 centre{rng.uniform(-L.half_m, L.half_m), rng.uniform(-L.half_m, L.half_m)};
    ++attempts;
    if (!L.open_lawn(centre, 1.5)) continue;
    const int group = rng.chance(0.3) ? 1 : rng.range(3, 10);
    for (int k = 0; k < group && int(L.trees.size()) < count; ++k, ++attempts) {
      const glm::dvec2 off{(rng.uniform(0, 1) + rng.uniform(0, 1) - 1.0) * 22.0,
                           (rng.uniform(0, 1) + rng.uniform(0, 1) - 1.0) * 22.0};
      planter.try_plant(planter.make(rng, centre + off));
    }
  }
  if (int(L.trees.size()) < count) {
    return fail("generate-campus", "could plant only " + std::to_string(L.trees.size()) + " of " +
                                       std::to_string(count) +
                                       " trees on the open lawn; ask for fewer trees");
  }
  return Ok{};
}

}  // namespace wifixr::assets::campus
