// @brief Wall segments of a buildings mesh chained into footprint rings.
#include "assets/analysis/footprints.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <set>

namespace wifixr::assets {

MeshFootprints footprints_from_mesh(const Mesh& mesh) {
  using Key = std::pair<long long, long long>;
  auto key = [](glm::dvec2 p) { return Key{std::llround(p.x * 20.0), std::llround(p.y * 20.0)}; };
  std::map<Key, glm::dvec2> where;
  std::map<Key, double> top;
  std::set<std::pair<Key, Key>> segments;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.vertices[mesh.indices[t]].position,
                    b = mesh.vertices[mesh.indices[t + 1]].position,
                    c = mesh.vertices[mesh.indices[t + 2]].position;
    const glm::vec3 nrm = glm::cross(b - a, c - a);
    const float len = glm::length(nrm);
    if (len < 1e-6f || std::fabs(nrm.z / len) > 0.1f) continue;
    // The triangle's footprint is a segment: its two most distant projected points.
    const glm::dvec2 p[3] = {{a.x, a.y}, {b.x, b.y}, {c.x, c.y}};
    int u = 0, v = 1;
    double best = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (double d = glm::length(p[i] - p[j]); d > best) best = d, u = i, v = j;
    if (best < 0.05) continue;
    Key ku = key(p[u]), kv = key(p[v]);
    where[ku] = p[u];
    where[kv] = p[v];
    const double h = std::max({a.z, b.z, c.z});
    top[ku] = std::max(top[ku], h);
    top[kv] = std::max(top[kv], h);
    segments.insert(ku < kv ? std::pair{ku, kv} : std::pair{kv, ku});
  }
  std::multimap<Key, Key> adj;
  for (const auto& [a, b] : segments) {
    adj.emplace(a, b);
    adj.emplace(b, a);
  }
  std::set<std::pair<Key, Key>> used;
  MeshFootprints out;
  for (const auto& [a0, b0] : segments) {
    if (used.count({a0, b0})) continue;
    std::vector<Key> ring{a0};
    Key prev = a0, cur = b0;
    used.insert({a0, b0});
    bool closed = false;
    for (std::size_t guard = 0; guard <= segments.size(); ++guard) {
      if (cur == a0) {
        closed = true;
        break;
      }
      ring.push_back(cur);
      bool advanced = false;
      auto [lo, hi] = adj.equal_range(cur);
      for (auto it = lo; it != hi; ++it) {
        const Key next = it->second;
        const auto s = cur < next ? std::pair{cur, next} : std::pair{next, cur};
        if (next == prev || used.count(s)) continue;
        used.insert(s);
        prev = cur;
        cur = next;
        advanced = true;
        break;
      }
      if (!advanced) break;
    }
    if (!closed || ring.size() < 3) {
      ++out.open_chains;
      continue;
    }
    CampusFootprint f;
    f.height_m = 0.0;
    for (const Key& k : ring) {
      f.ring_m.push_back(where[k]);
      f.height_m = std::max(f.height_m, top[k]);
    }
    out.rings.push_back(std::move(f));
  }
  return out;
}

}  // namespace wifixr::assets
