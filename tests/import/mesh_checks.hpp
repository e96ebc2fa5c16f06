// @brief Mesh properties the import tests assert: closed (watertight), consistently outward,
// normals that match the faces, enclosed volume.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <tuple>

#include "assets/scene/mesh.hpp"

namespace wifixr::test {

using Key = std::tuple<float, float, float>;
inline Key key_of(const glm::vec3& p) {
  return {p.x, p.y, p.z};
}

/// Every directed edge (by vertex position) appears exactly once and its reverse exactly once:
/// the surface is closed and consistently oriented. Zero-area triangles are left out.
inline ::testing::AssertionResult is_watertight(const assets::Mesh& m) {
  std::map<std::pair<Key, Key>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const Key a = key_of(m.vertices[m.indices[t + std::size_t(e)]].position);
      const Key b = key_of(m.vertices[m.indices[t + std::size_t((e + 1) % 3)]].position);
      if (a == b) return ::testing::AssertionFailure() << "triangle " << t / 3 << " has a zero-length edge";
      ++edges[{a, b}];
    }
  }
  for (const auto& [e, n] : edges) {
    const auto rev = edges.find({e.second, e.first});
    if (n != 1 || rev == edges.end() || rev->second != 1) {
      return ::testing::AssertionFailure()
             << "edge (" << std::get<0>(e.first) << ", " << std::get<1>(e.first) << ", "
             << std::get<2>(e.first) << ") → (" << std::get<0>(e.second) << ", " << std::get<1>(e.second)
             << ", " << std::get<2>(e.second) << ") used " << n << " times, its reverse "
             << (rev == edges.end() ? 0 : rev->second);
    }
  }
  return ::testing::AssertionSuccess();
}

/// Signed volume (m³) by the divergence theorem; positive when faces wind outward.
inline double signed_volume(const assets::Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.vertices[m.indices[t]].position), b(m.vertices[m.indices[t + 1]].position),
        c(m.vertices[m.indices[t + 2]].position);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

/// Each triangle's stored vertex normals point along its winding normal (within ~8°).
inline ::testing::AssertionResult normals_follow_winding(const assets::Mesh& m) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto& a = m.vertices[m.indices[t]];
    const auto& b = m.vertices[m.indices[t + 1]];
    const auto& c = m.vertices[m.indices[t + 2]];
    const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::length(n) < 1e-6f)
      return ::testing::AssertionFailure() << "triangle " << t / 3 << " has no area";
    const glm::vec3 u = glm::normalize(n);
    for (const auto* v : {&a, &b, &c}) {
      if (glm::dot(u, v->normal) < 0.99f) {
        return ::testing::AssertionFailure()
               << "triangle " << t / 3 << ": stored normal (" << v->normal.x << ", " << v->normal.y << ", "
               << v->normal.z << ") vs winding (" << u.x << ", " << u.y << ", " << u.z << ")";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace wifixr::test
