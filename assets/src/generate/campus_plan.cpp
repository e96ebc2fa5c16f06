// @brief Campus plan: a road grid, a central mall, parking, a sports field and non-overlapping buildings.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "generate/campus_layout.hpp"

namespace wifixr::assets::campus {

double Rect::distance(glm::dvec2 p) const {
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
  const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return std::sqrt(dx * dx + dy * dy);
}

double Building::max_height_m() const {
  double h = 0.0;
  for (const auto& p : parts) h = std::max(h, p.height_m);
  return h;
}

bool Building::covers(glm::dvec2 p) const {
  for (const auto& part : parts) {
    if (part.rect.contains(p)) return true;
  }
  return false;
}

double Building::distance(glm::dvec2 p) const {
  double d = 1e30;
  for (const auto& part : parts) d = std::min(d, part.rect.distance(p));
  return d;
}

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

bool Layout::open_lawn(glm::dvec2 p, double clearance_m) const {
  if (std::abs(p.x) > half_m - clearance_m || std::abs(p.y) > half_m - clearance_m) return false;
  for (const auto& r : roads) {
    if (segment_distance(p, r.a, r.b) < r.width_m / 2 + sidewalk_m + clearance_m) return false;
  }
  for (const auto& s : paths) {
    if (segment_distance(p, s.a, s.b) < s.width_m / 2 + clearance_m) return false;
  }
  for (const auto& z : plazas) {
    if (glm::length(p - z.centre) < z.radius_m + clearance_m) return false;
  }
  for (const auto& lot : lots) {
    if (lot.rect.distance(p) < clearance_m || lot.rect.contains(p)) return false;
  }
  for (const auto& f : fields) {
    if (f.distance(p) < clearance_m || f.contains(p)) return false;
  }
  for (const auto& b : buildings) {
    if (b.bbox.distance(p) < clearance_m && b.distance(p) < clearance_m) return false;
    if (b.covers(p)) return false;
  }
  return true;
}

namespace {

constexpr double kRoadWidth = 14.0;
constexpr double kBuildingGap = 14.0;  // clear ground between two buildings
constexpr double kSetback = 9.0;       // from the sidewalk
constexpr double kPathWidth = 4.0;

double storey_height(Rng& rng, int lo_floors, int hi_floors) {
  // 3.6 m per floor plus a 1 m parapet: 2 floors → 8.2 m, 10 floors → 37 m.
  return rng.range(lo_floors, hi_floors) * 3.6 + 1.0;
}

/// Footprint parts in local coordinates [0, w] × [0, d], before placement.
std::vector<BuildingPart> make_footprint(Rng& rng, FootprintKind kind, double scale) {
  std::vector<BuildingPart> parts;
  // Most campus buildings are 3–5 floors; a few are towers.
  const double main_h = rng.chance(0.12) ? storey_height(rng, 8, 10) : storey_height(rng, 2, 6);
  auto wing_h = [&] { return rng.chance(0.4) ? std::max(8.2, main_h - 3.6 * rng.range(1, 2)) : main_h; };
  auto s = [&](double lo, double hi) { return std::round(rng.uniform(lo, hi) * scale); };
  switch (kind) {
    case FootprintKind::kRectangle: {
      const double w = s(22, 75), d = s(15, 38);
      parts.push_back({{0, 0, w, d}, main_h});
      break;
    }
    case FootprintKind::kL: {
      const double w = s(40, 80), d = s(35, 70), t = s(14, 22);
      parts.push_back({{0, 0, w, t}, main_h});
      parts.push_back({{0, 0, t, d}, wing_h()});
      break;
    }
    case FootprintKind::kU: {
      const double w = s(50, 90), d = s(38, 70), t = s(14, 20);
      const double wing = wing_h();
      parts.push_back({{0, 0, w, t}, main_h});
      parts.push_back({{0, 0, t, d}, wing});
      parts.push_back({{w - t, 0, w, d}, wing});
      break;
    }
    case FootprintKind::kCourtyard: {
      const double w = s(50, 95), d = s(50, 90), t = s(13, 18);
      parts.push_back({{0, 0, w, t}, main_h});
      parts.push_back({{0, d - t, w, d}, main_h});
      parts.push_back({{0, 0, t, d}, main_h});
      parts.push_back({{w - t, 0, w, d}, main_h});
      break;
    }
  }
  // Random orientation: mirror in x and/or y, optionally swap axes (90° turns of the shape).
  double w = 0, d = 0;
  for (const auto& p : parts) {
    w = std::max(w, p.rect.x1);
    d = std::max(d, p.rect.y1);
  }
  const bool fx = rng.chance(0.5), fy = rng.chance(0.5), swap = rng.chance(0.5);
  for (auto& p : parts) {
    Rect r = p.rect;
    if (fx) r = {w - r.x1, r.y0, w - r.x0, r.y1};
    if (fy) r = {r.x0, d - r.y1, r.x1, d - r.y0};
    if (swap) r = {r.y0, r.x0, r.y1, r.x1};
    p.rect = r;
  }
  return parts;
}

glm::vec3 pick_wall(Rng& rng) {
  // Linear RGB. College Park is mostly red brick with some stone and concrete.
  static const glm::vec3 palette[] = {{0.42f, 0.13f, 0.08f}, {0.36f, 0.11f, 0.07f}, {0.50f, 0.20f, 0.12f},
                                      {0.55f, 0.45f, 0.32f}, {0.58f, 0.57f, 0.54f}, {0.30f, 0.35f, 0.40f}};
  const int i = rng.chance(0.65) ? rng.range(0, 2) : rng.range(3, 5);
  const float jitter = float(rng.uniform(0.92, 1.08));
  return palette[i] * jitter;
}

glm::vec3 pick_roof(Rng& rng) {
  static const glm::vec3 palette[] = {
      {0.18f, 0.18f, 0.19f}, {0.30f, 0.30f, 0.31f}, {0.48f, 0.48f, 0.47f}, {0.22f, 0.26f, 0.24f}};
  return palette[rng.range(0, 3)] * float(rng.uniform(0.92, 1.08));
}

/// Positions of `count` parallel roads across [−half, half], roughly evenly spaced.
std::vector<double> road_positions(Rng& rng, double half, int count) {
  std::vector<double> out;
  const double span = 2.0 * half;
  for (int i = 0; i < count; ++i) {
    const double nominal = -half + span * (i + 0.5) / count;
    out.push_back(std::round(nominal + rng.uniform(-0.06, 0.06) * span / count));
  }
  return out;
}

struct Block {
  Rect rect;  // inside the sidewalks
  enum Use { kBuildings, kMall, kField } use = kBuildings;
  std::vector<Rect> blocked;  // parking, paths: no buildings here
};

// Roads on a jittered grid, and the blocks between them (and the campus edge), inside the
// sidewalks.
std::vector<Block> plan_roads_and_blocks(Rng& rng, double size_m, Layout& L) {
  const double half = L.half_m;
  const int roads_per_axis = std::max(2, int(std::lround(size_m / 300.0)));
  const auto xs = road_positions(rng, half, roads_per_axis);
  const auto ys = road_positions(rng, half, roads_per_axis);
  for (double x : xs) L.roads.push_back({{x, -half}, {x, half}, kRoadWidth});
  for (double y : ys) L.roads.push_back({{-half, y}, {half, y}, kRoadWidth});

  // Blocks between roads (and the campus edge).
  const double edge = kRoadWidth / 2 + L.sidewalk_m;
  std::vector<std::pair<double, double>> xi, yi;
  auto intervals = [&](const std::vector<double>& cuts, std::vector<std::pair<double, double>>& out) {
    double lo = -half;
    for (double c : cuts) {
      out.push_back({lo, c - edge});
      lo = c + edge;
    }
    out.push_back({lo, half});
  };
  intervals(xs, xi);
  intervals(ys, yi);
  std::vector<Block> blocks;
  for (const auto& [y0, y1] : yi) {
    for (const auto& [x0, x1] : xi) blocks.push_back({{x0, y0, x1, y1}});
  }
  return blocks;
}

// The mall (the block nearest the origin: lawn, paths, a plaza) and a sports field in a corner
// block; a corner block too small for the field keeps its buildings.
void plan_mall_and_field(Rng& rng, std::vector<Block>& blocks, Layout& L) {
  const double half = L.half_m;
  auto nearest = [&](glm::dvec2 p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < blocks.size(); ++i) {
      if (blocks[i].rect.distance(p) < blocks[best].rect.distance(p)) best = i;
    }
    return best;
  };
  const std::size_t mall = nearest({0.0, 0.0});
  blocks[mall].use = Block::kMall;
  const double corner = rng.chance(0.5) ? -half : half;
  std::size_t field_block = nearest({corner, rng.chance(0.5) ? -half : half});
  if (field_block == mall) field_block = (mall + 1) % blocks.size();
  blocks[field_block].use = Block::kField;

  // Mall: lawn crossed by paths, with a plaza at the centre.
  {
    const Rect& r = blocks[mall].rect;
    const glm::dvec2 c{(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2};
    L.paths.push_back({{r.x0, c.y}, {r.x1, c.y}, 6.0});
    L.paths.push_back({{c.x, r.y0}, {c.x, r.y1}, 6.0});
    L.paths.push_back({{r.x0, r.y0}, {r.x1, r.y1}, kPathWidth});
    L.paths.push_back({{r.x0, r.y1}, {r.x1, r.y0}, kPathWidth});
    L.plazas.push_back({c, std::min(r.width(), r.depth()) * 0.08});
  }
  // Sports field: a track around a pitch, centred in its block, with parking beside it.
  {
    Block& b = blocks[field_block];
    const Rect& r = b.rect;
    const double fw = std::min(r.width() - 30.0, 175.0), fd = std::min(r.depth() - 30.0, 100.0);
    if (fw > 80.0 && fd > 50.0) {
      const glm::dvec2 c{(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2};
      L.fields.push_back({c.x - fw / 2, c.y - fd / 2, c.x + fw / 2, c.y + fd / 2});
    } else {
      b.use = Block::kBuildings;
    }
  }
}

// Parking lots: a few building blocks give a strip along one road to cars.
void plan_parking(Rng& rng, std::vector<Block>& blocks, Layout& L) {
  for (auto& b : blocks) {
    if (b.use != Block::kBuildings || !rng.chance(0.35)) continue;
    const Rect& r = b.rect;
    if (r.width() < 90.0 || r.depth() < 90.0) continue;
    const bool along_x = rng.chance(0.5);
    const double len = std::round((along_x ? r.width() : r.depth()) * rng.uniform(0.35, 0.6));
    const double deep = rng.chance(0.5) ? 37.0 : 56.0;  // two or three stall rows with aisles
    const double off = std::round(rng.uniform(0.0, (along_x ? r.width() : r.depth()) - len));
    Rect lot;
    if (along_x) {
      const bool south = rng.chance(0.5);
      lot = {r.x0 + off, south ? r.y0 : r.y1 - deep, r.x0 + off + len, south ? r.y0 + deep : r.y1};
    } else {
      const bool west = rng.chance(0.5);
      lot = {west ? r.x0 : r.x1 - deep, r.y0 + off, west ? r.x0 + deep : r.x1, r.y0 + off + len};
    }
    L.lots.push_back({lot, along_x});
    b.blocked.push_back(lot.grown(6.0));
  }
}

// Footpaths across the building blocks, where they cross no parking lot.
void plan_footpaths(Rng& rng, std::vector<Block>& blocks, Layout& L) {
  for (auto& b : blocks) {
    if (b.use != Block::kBuildings || !rng.chance(0.6)) continue;
    const Rect& r = b.rect;
    Strip s;
    s.width_m = kPathWidth;
    if (rng.chance(0.5)) {
      const double x = std::round(rng.uniform(r.x0 + 0.35 * r.width(), r.x1 - 0.35 * r.width()));
      s = {{x, r.y0}, {x, r.y1}, kPathWidth};
      b.blocked.push_back({x - kPathWidth, r.y0, x + kPathWidth, r.y1});
    } else {
      const double y = std::round(rng.uniform(r.y0 + 0.35 * r.depth(), r.y1 - 0.35 * r.depth()));
      s = {{r.x0, y}, {r.x1, y}, kPathWidth};
      b.blocked.push_back({r.x0, y - kPathWidth, r.x1, y + kPathWidth});
    }
    bool crosses_lot = false;
    for (const auto& lot : L.lots) {
      const Rect sr{std::min(s.a.x, s.b.x) - 2, std::min(s.a.y, s.b.y) - 2, std::max(s.a.x, s.b.x) + 2,
                    std::max(s.a.y, s.b.y) + 2};
      crosses_lot = crosses_lot || sr.overlaps(lot.rect);
    }
    if (crosses_lot) {
      b.blocked.pop_back();
    } else {
      L.paths.push_back(s);
    }
  }
}

// Buildings: random footprints dropped into building blocks until the count is reached. Sizes
// shrink a little as attempts fail so a crowded plan still fills.
Status place_buildings(Rng& rng, const std::vector<Block>& blocks, int building_count, Layout& L) {
  std::vector<std::size_t> building_blocks;
  double total_area = 0.0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].use == Block::kBuildings) {
      building_blocks.push_back(i);
      total_area += blocks[i].rect.width() * blocks[i].rect.depth();
    }
  }
  if (building_blocks.empty()) return fail("generate-campus", "campus too small for any building block");
  const int max_attempts = 400 * building_count;
  for (int attempt = 0; attempt < max_attempts && int(L.buildings.size()) < building_count; ++attempt) {
    double pick = rng.uniform(0.0, total_area);
    std::size_t bi = building_blocks.back();
    for (std::size_t i : building_blocks) {
      pick -= blocks[i].rect.width() * blocks[i].rect.depth();
      if (pick < 0) {
        bi = i;
        break;
      }
    }
    const Block& b = blocks[bi];
    const double r = rng.uniform(0.0, 1.0);
    const FootprintKind kind = r < 0.45   ? FootprintKind::kRectangle
                               : r < 0.70 ? FootprintKind::kL
                               : r < 0.87 ? FootprintKind::kU
                                          : FootprintKind::kCourtyard;
    const double scale = std::max(0.6, 1.0 - 0.4 * attempt / max_attempts);
    Building bld;
    bld.kind = kind;
    bld.parts = make_footprint(rng, kind, scale);
    double w = 0, d = 0;
    for (const auto& p : bld.parts) {
      w = std::max(w, p.rect.x1);
      d = std::max(d, p.rect.y1);
    }
    const Rect area = b.rect.grown(-kSetback);
    if (area.width() < w || area.depth() < d) continue;
    const double x0 = std::round(rng.uniform(area.x0, area.x1 - w));
    const double y0 = std::round(rng.uniform(area.y0, area.y1 - d));
    bld.bbox = {x0, y0, x0 + w, y0 + d};
    bool clash = false;
    for (const auto& other : L.buildings) clash = clash || bld.bbox.grown(kBuildingGap).overlaps(other.bbox);
    for (const auto& blocked : b.blocked) clash = clash || bld.bbox.overlaps(blocked);
    if (clash) continue;
    for (auto& p : bld.parts) p.rect = {p.rect.x0 + x0, p.rect.y0 + y0, p.rect.x1 + x0, p.rect.y1 + y0};
    bld.wall_rgb = pick_wall(rng);
    bld.roof_rgb = pick_roof(rng);
    L.buildings.push_back(std::move(bld));
  }
  if (int(L.buildings.size()) < building_count) {
    return fail("generate-campus", "could place only " + std::to_string(L.buildings.size()) + " of " +
                                       std::to_string(building_count) +
                                       " buildings; use a larger --size-m or fewer buildings");
  }

  return Ok{};
}

// A short walk from each building's longest side to the nearest sidewalk, where it is clear.
void plan_entrance_walks(const std::vector<Block>& blocks, Layout& L) {
  for (std::size_t i = 0; i < L.buildings.size(); ++i) {
    const Rect& bb = L.buildings[i].bbox;
    std::size_t bi = 0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      if (blocks[k].rect.contains(bb)) bi = k;
    }
    const Rect& r = blocks[bi].rect;
    const double to_s = bb.y0 - r.y0, to_n = r.y1 - bb.y1, to_w = bb.x0 - r.x0, to_e = r.x1 - bb.x1;
    const double m = std::min({to_s, to_n, to_w, to_e});
    Strip s;
    s.width_m = 3.0;
    // The entrance is the middle of the widest part that reaches the facing side.
    auto widest_touching = [&](auto touches, auto extent) {
      const BuildingPart* best = &L.buildings[i].parts.front();
      double best_len = -1.0;
      for (const auto& p : L.buildings[i].parts) {
        if (touches(p.rect) && extent(p.rect) > best_len) {
          best = &p;
          best_len = extent(p.rect);
        }
      }
      return best->rect;
    };
    if (m == to_s || m == to_n) {
      const bool south = m == to_s;
      const Rect pr = widest_touching([&](const Rect& q) { return south ? q.y0 == bb.y0 : q.y1 == bb.y1; },
                                      [](const Rect& q) { return q.width(); });
      const double x = (pr.x0 + pr.x1) / 2;
      s.a = {x, south ? bb.y0 : bb.y1};
      s.b = {x, south ? r.y0 : r.y1};
    } else {
      const bool west = m == to_w;
      const Rect pr = widest_touching([&](const Rect& q) { return west ? q.x0 == bb.x0 : q.x1 == bb.x1; },
                                      [](const Rect& q) { return q.depth(); });
      const double y = (pr.y0 + pr.y1) / 2;
      s.a = {west ? bb.x0 : bb.x1, y};
      s.b = {west ? r.x0 : r.x1, y};
    }
    const Rect sr{std::min(s.a.x, s.b.x) - 1.5, std::min(s.a.y, s.b.y) - 1.5, std::max(s.a.x, s.b.x) + 1.5,
                  std::max(s.a.y, s.b.y) + 1.5};
    bool clear = true;
    for (std::size_t k = 0; k < L.buildings.size(); ++k) {
      if (k != i && sr.overlaps(L.buildings[k].bbox)) clear = false;
    }
    for (const auto& lot : L.lots) clear = clear && !sr.overlaps(lot.rect);
    if (clear) L.paths.push_back(s);
  }
}

}  // namespace

Result<Layout> plan_campus(std::uint64_t seed, double size_m, int building_count) {
  Rng rng(seed);
  Layout L;
  L.half_m = size_m / 2.0;
  std::vector<Block> blocks = plan_roads_and_blocks(rng, size_m, L);
  plan_mall_and_field(rng, blocks, L);
  plan_parking(rng, blocks, L);
  plan_footpaths(rng, blocks, L);
  WIFIXR_TRY(place_buildings(rng, blocks, building_count, L));
  plan_entrance_walks(blocks, L);
  return L;
}

}  // namespace wifixr::assets::campus
