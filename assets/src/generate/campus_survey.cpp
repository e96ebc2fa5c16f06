// @brief The generated campus as survey geometry: part footprints as walls, roads + paths as a walk graph.
#include <algorithm>
#include <glm/geometric.hpp>

#include "assets/generate/campus_generator.hpp"
#include "generate/campus_layout.hpp"

namespace wifixr::assets {

namespace {

// Splits every strip where another crosses it or ends on it (within `snap_m`, the end extended
// to it), so the walk
// graph's junctions are shared vertices, as the simulator expects.
std::vector<std::vector<glm::dvec2>> walk_graph(const std::vector<campus::Strip>& strips, double snap_m) {
  const std::size_t n = strips.size();
  std::vector<std::vector<glm::dvec2>> cuts(n);
  for (std::size_t i = 0; i < n; ++i) cuts[i] = {strips[i].a, strips[i].b};
  auto param = [](const campus::Strip& s, glm::dvec2 p) {
    const glm::dvec2 d = s.b - s.a;
    return glm::dot(p - s.a, d) / std::max(1e-12, glm::dot(d, d));
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const campus::Strip &s = strips[i], &t = strips[j];
      const glm::dvec2 d = s.b - s.a, e = t.b - t.a;
      const double den = d.x * e.y - d.y * e.x;
      if (std::abs(den) > 1e-9) {  // proper crossing
        const glm::dvec2 ap = t.a - s.a;
        const double u = (ap.x * e.y - ap.y * e.x) / den, v = (ap.x * d.y - ap.y * d.x) / den;
        const double tol_u = snap_m / glm::length(d), tol_v = snap_m / glm::length(e);
        if (u > -tol_u && u < 1 + tol_u && v > -tol_v && v < 1 + tol_v) {
          const glm::dvec2 p = s.a + std::clamp(u, 0.0, 1.0) * d;
          cuts[i].push_back(p);
          cuts[j].push_back(p);
          continue;
        }
      }
      // end points lying on the other strip (T junctions, collinear touches)
      for (const auto& [from, onto, fi, oi] : {std::tuple{&s, &t, i, j}, std::tuple{&t, &s, j, i}}) {
        for (glm::dvec2 end : {from->a, from->b}) {
          if (campus::segment_distance(end, onto->a, onto->b) < snap_m) {
            const glm::dvec2 p = onto->a + std::clamp(param(*onto, end), 0.0, 1.0) * (onto->b - onto->a);
            cuts[oi].push_back(p);
            cuts[fi].push_back(p);
          }
        }
      }
    }
  }
  std::vector<std::vector<glm::dvec2>> lines;
  for (std::size_t i = 0; i < n; ++i) {
    auto& c = cuts[i];
    std::sort(c.begin(), c.end(),
              [&](glm::dvec2 p, glm::dvec2 q) { return param(strips[i], p) < param(strips[i], q); });
    std::vector<glm::dvec2> line;
    for (const auto& p : c) {
      if (line.empty() || glm::length(p - line.back()) > 0.25) line.push_back(p);
    }
    if (line.size() >= 2) lines.push_back(std::move(line));
  }
  return lines;
}

}  // namespace

Result<SurveyCampus> generated_survey_campus(const CampusOptions& options) {
  WIFIXR_TRY_ASSIGN(const auto layout,
                    campus::plan_campus(options.seed, options.size_m, options.building_count));
  SurveyCampus c;
  c.origin = options.origin;
  c.min_x_m = c.min_y_m = -layout.half_m;
  c.max_x_m = c.max_y_m = layout.half_m;
  for (const auto& b : layout.buildings) {
    for (const auto& part : b.parts) {
      const campus::Rect& r = part.rect;
      c.buildings.push_back({{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, part.height_m});
    }
  }
  std::vector<campus::Strip> strips = layout.roads;
  strips.insert(strips.end(), layout.paths.begin(), layout.paths.end());
  // Keep walkers a step inside the campus edge.
  const double edge = layout.half_m - 2.0;
  for (auto& s : strips) {
    s.a = glm::clamp(s.a, glm::dvec2(-edge), glm::dvec2(edge));
    s.b = glm::clamp(s.b, glm::dvec2(-edge), glm::dvec2(edge));
  }
  // Footpaths end at their block's edge, a sidewalk and half a road short of the road centre line.
  c.paths = walk_graph(strips, 12.0);
  return c;
}

}  // namespace wifixr::assets
