// @brief Polygon cleaning, ear clipping with hole bridges, prism extrusion, planar 3-D surfaces.
#include "assets/import/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace wifixr::assets {
namespace {

constexpr double kMergeM = 1e-3;  // vertices closer than this are one vertex

/// Standard 2-D cross product of (q − p) × (r − q): > 0 when p, q, r turn counter-clockwise.
double turn(glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) {
  return (q.x - p.x) * (r.y - q.y) - (q.y - p.y) * (r.x - q.x);
}

bool in_triangle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 p) {
  const double d1 = turn(a, b, p), d2 = turn(b, c, p), d3 = turn(c, a, p);
  const bool neg = d1 < 0 || d2 < 0 || d3<0, pos = d1> 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

bool on_segment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

int sign(double v) {
  return (v > 0) - (v < 0);
}

/// True when closed segments p1–p2 and q1–q2 share a point.
bool segments_meet(glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 q1, glm::dvec2 q2) {
  const int o1 = sign(turn(p1, p2, q1)), o2 = sign(turn(p1, p2, q2));
  const int o3 = sign(turn(q1, q2, p1)), o4 = sign(turn(q1, q2, p2));
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(p1, p2, q1)) || (o2 == 0 && on_segment(p1, p2, q2)) ||
         (o3 == 0 && on_segment(q1, q2, p1)) || (o4 == 0 && on_segment(q1, q2, p2));
}

bool point_in_ring(glm::dvec2 p, const Ring2& ring) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const glm::dvec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double line_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double len = glm::length(d);
  if (len < kMergeM) return glm::length(p - a);
  return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len;
}

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double len2 = glm::dot(d, d);
  if (len2 < kMergeM * kMergeM) return glm::length(p - a);
  const double t = std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0);
  return glm::length(p - (a + t * d));
}

/// One linear pass (a stack, then the seam): drops near-duplicates, needle spikes (a vertex whose
/// neighbours coincide) and vertices where the outline doubles back on itself along a line.
/// These are exact degeneracies; nothing here can move the outline by more than kMergeM.
void drop_degeneracies(Ring2& r) {
  auto bad = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    if (glm::length(c - a) < kMergeM) return true;                          // spike
    return line_distance(b, a, c) < kMergeM && glm::dot(b - a, c - b) < 0;  // doubles back
  };
  std::deque<glm::dvec2> st;
  auto push = [&](glm::dvec2 p) {
    if (!st.empty() && glm::length(p - st.back()) < kMergeM) return;
    st.push_back(p);
    while (st.size() >= 3 && bad(st[st.size() - 3], st[st.size() - 2], st[st.size() - 1])) {
      const glm::dvec2 c = st.back();
      st.pop_back();
      st.pop_back();
      if (glm::length(c - st.back()) >= kMergeM) st.push_back(c);
    }
  };
  for (const glm::dvec2& p : r) push(p);
  // The seam: the ring's last vertices against its first ones.
  for (bool changed = true; changed && st.size() >= 3;) {
    changed = false;
    const std::size_t n = st.size();
    if (glm::length(st.front() - st.back()) < kMergeM) {
      st.pop_back();
      changed = true;
    } else if (bad(st[n - 2], st[n - 1], st[0])) {
      st.pop_back();
      changed = true;
    } else if (bad(st[n - 1], st[0], st[1])) {
      st.pop_front();
      changed = true;
    }
  }
  r.assign(st.begin(), st.end());
}

/// Douglas–Peucker on a closed ring with an explicit stack: every dropped vertex lies within
/// `tolerance_m` of the simplified outline (the error does not accumulate, as removing one
/// nearly-straight vertex at a time did: a 20k-vertex ellipse once became a 47-vertex roof).
/// O(n log n) for typical outlines (O(n²) only for adversarial spirals), no recursion.
void simplify_by_tolerance(Ring2& r, double tolerance_m) {
  const std::size_t n = r.size();
  if (n < 3) return;
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (glm::length(r[i] - r[0]) > glm::length(r[far] - r[0])) far = i;
  if (far == 0) return;
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  auto at = [&](std::size_t k) { return r[k % n]; };
  // Largest deviation of the original vertices strictly between a and b (indices may pass n).
  auto worst = [&](std::size_t a, std::size_t b) {
    std::pair<double, std::size_t> w{-1.0, a};
    for (std::size_t k = a + 1; k < b; ++k) w = std::max(w, {segment_distance(at(k), at(a), at(b)), k});
    return w;
  };
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, far}, {far, n}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (b - a < 2) continue;
    const auto [d, k] = worst(a, b);
    if (d > tolerance_m) {
      keep[k % n] = 1;
      todo.push_back({a, k});
      todo.push_back({k, b});
    }
  }
  // The two anchors were kept unconditionally: drop each if the outline holds without it.
  for (std::size_t anchor : {std::size_t{0}, far}) {
    std::size_t p = anchor, q = anchor;
    do p = (p + n - 1) % n;
    while (!keep[p]);
    do q = (q + 1) % n;
    while (!keep[q]);
    if (p == q || p == anchor) continue;
    const std::size_t a = p, b = q > p ? q : q + n;
    if (worst(a, b).first <= tolerance_m) keep[anchor] = 0;
  }
  Ring2 out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(r[i]);
  r = std::move(out);
}

/// Degeneracies first, then straight-through vertices by kSimplifyToleranceM (polygon.hpp).
void simplify_ring(Ring2& r) {
  drop_degeneracies(r);
  simplify_by_tolerance(r, kSimplifyToleranceM);
  drop_degeneracies(r);
}

std::string ring_name(std::size_t k) {
  return k == 0 ? "outer ring" : "hole " + std::to_string(k);
}

/// Every ring edge as (ring, edge index, a, b).
struct Edge {
  std::size_t ring, index;
  glm::dvec2 a, b;
};

Status check_crossings(const std::vector<const Ring2*>& rings) {
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const Ring2& r = *rings[k];
    for (std::size_t i = 0; i < r.size(); ++i) edges.push_back({k, i, r[i], r[(i + 1) % r.size()]});
  }
  for (std::size_t x = 0; x < edges.size(); ++x) {
    const Edge& e = edges[x];
    const double ex0 = std::min(e.a.x, e.b.x), ex1 = std::max(e.a.x, e.b.x);
    const double ey0 = std::min(e.a.y, e.b.y), ey1 = std::max(e.a.y, e.b.y);
    for (std::size_t y = x + 1; y < edges.size(); ++y) {
      const Edge& f = edges[y];
      if (std::max(f.a.x, f.b.x) < ex0 || std::min(f.a.x, f.b.x) > ex1 || std::max(f.a.y, f.b.y) < ey0 ||
          std::min(f.a.y, f.b.y) > ey1) {
        continue;
      }
      bool meet;
      const std::size_t n = rings[e.ring]->size();
      const bool adjacent =
          e.ring == f.ring && (f.index == e.index + 1 || (e.index == 0 && f.index == n - 1));
      if (adjacent) {
        // Neighbours share a vertex; they only meet elsewhere when one doubles back on the other.
        const glm::dvec2 d1 = e.b - e.a, d2 = f.b - f.a;
        meet = std::abs(d1.x * d2.y - d1.y * d2.x) < 1e-12 * glm::length(d1) * glm::length(d2) + 1e-12 &&
               glm::dot(d1, d2) < 0.0;
      } else {
        meet = segments_meet(e.a, e.b, f.a, f.b);
      }
      if (meet) {
        return fail("", "self-intersecting: " + ring_name(e.ring) + " edge " + std::to_string(e.index) +
                            (e.ring == f.ring ? " and edge " : " and " + ring_name(f.ring) + " edge ") +
                            std::to_string(f.index) + " cross or touch");
      }
    }
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Ear clipping over a doubly linked list of vertices.

struct Node {
  glm::dvec2 p;
  std::uint32_t index;  // into the polygon's vertices
  int prev = -1, next = -1;
};

class EarClipper {
 public:
  int add_ring(const Ring2& ring, std::uint32_t first_index) {
    const int first = int(nodes_.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      Node n{ring[i], first_index + std::uint32_t(i)};
      n.prev = i == 0 ? first + int(ring.size()) - 1 : first + int(i) - 1;
      n.next = i + 1 == ring.size() ? first : first + int(i) + 1;
      nodes_.push_back(n);
    }
    return first;
  }

  /// Joins the hole ring starting at node `hole_start` into the outer list through `outer`.
  bool eliminate_hole(int hole_start, int outer) {
    int h = hole_start;  // leftmost hole vertex
    for (int p = nodes_[std::size_t(hole_start)].next; p != hole_start; p = nx(p)) {
      if (pt(p).x < pt(h).x || (pt(p).x == pt(h).x && pt(p).y < pt(h).y)) h = p;
    }
    const int bridge = find_bridge(h, outer);
    if (bridge < 0) return false;
    split(bridge, h);
    return true;
  }

  /// Leftmost vertex of a hole ring (used to order holes left to right).
  [[nodiscard]] double leftmost_x(int start) const {
    double x = pt(start).x;
    for (int p = nx(start); p != start; p = nx(p)) x = std::min(x, pt(p).x);
    return x;
  }

  Result<std::vector<std::uint32_t>> clip(int start, std::size_t count) {
    std::vector<std::uint32_t> tris;
    tris.reserve(3 * (count - 2));
    int ear = start, stop = start;
    bool allow_flat = false;
    while (count > 3) {
      if (is_ear(ear, allow_flat)) {
        const int a = pv(ear), c = nx(ear);
        tris.insert(tris.end(), {nodes_[std::size_t(a)].index, nodes_[std::size_t(ear)].index,
                                 nodes_[std::size_t(c)].index});
        nodes_[std::size_t(a)].next = c;
        nodes_[std::size_t(c)].prev = a;
        --count;
        ear = nx(c);
        stop = ear;
        allow_flat = false;
        continue;
      }
      ear = nx(ear);
      if (ear == stop) {
        // A full pass without an ear: let a zero-area ear (collinear vertices along a hole
        // bridge) go once, which keeps the mesh closed; otherwise give up.
        if (allow_flat) return fail("", "triangulation found no ear (polygon too irregular)");
        allow_flat = true;
      }
    }
    tris.insert(tris.end(), {nodes_[std::size_t(pv(ear))].index, nodes_[std::size_t(ear)].index,
                             nodes_[std::size_t(nx(ear))].index});
    return tris;
  }

 private:
  [[nodiscard]] glm::dvec2 pt(int i) const { return nodes_[std::size_t(i)].p; }
  [[nodiscard]] int nx(int i) const { return nodes_[std::size_t(i)].next; }
  [[nodiscard]] int pv(int i) const { return nodes_[std::size_t(i)].prev; }

  bool is_ear(int b, bool allow_flat) const {
    const int a = pv(b), c = nx(b);
    const glm::dvec2 pa = pt(a), pb = pt(b), pc = pt(c);
    const double t = turn(pa, pb, pc);
    if (allow_flat ? t < 0 : t <= 0) return false;
    for (int p = nx(c); p != a; p = nx(p)) {
      const glm::dvec2 q = pt(p);
      if (q == pa || q == pb || q == pc) continue;  // bridge duplicates of the ear's corners
      if (in_triangle(pa, pb, pc, q) && turn(pt(pv(p)), q, pt(nx(p))) <= 0) return false;
    }
    return true;
  }

  /// Is the diagonal a→b inside the polygon near a?
  bool locally_inside(int a, int b) const {
    const glm::dvec2 pa = pt(a), pb = pt(b), prev = pt(pv(a)), next = pt(nx(a));
    if (turn(prev, pa, next) > 0) return turn(pa, pb, next) <= 0 && turn(pa, prev, pb) <= 0;
    return turn(pa, pb, prev) > 0 || turn(pa, next, pb) > 0;
  }

  bool sector_contains_sector(int m, int p) const {
    return turn(pt(pv(m)), pt(m), pt(pv(p))) > 0 && turn(pt(nx(p)), pt(m), pt(nx(m))) > 0;
  }

  /// The outer vertex a bridge from hole vertex h can reach: cast a ray towards −x, take the
  /// nearest edge it hits, then the visible vertex closest in angle to the ray.
  int find_bridge(int h, int outer) const {
    const glm::dvec2 ph = pt(h);
    double qx = -std::numeric_limits<double>::infinity();
    int m = -1;
    int p = outer;
    do {
      const glm::dvec2 a = pt(p), b = pt(nx(p));
      if (ph.y <= a.y && ph.y >= b.y && b.y != a.y) {
        const double x = a.x + (ph.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x <= ph.x && x > qx) {
          qx = x;
          m = a.x < b.x ? p : nx(p);
          if (x == ph.x) return m;
        }
      }
      p = nx(p);
    } while (p != outer);
    if (m < 0) return -1;
    const int stop = m;
    const glm::dvec2 pm = pt(m);
    double tan_min = std::numeric_limits<double>::infinity();
    p = m;
    do {
      const glm::dvec2 q = pt(p);
      const glm::dvec2 t0 = ph.y < pm.y ? ph : glm::dvec2{qx, ph.y};
      const glm::dvec2 t2 = ph.y < pm.y ? glm::dvec2{qx, ph.y} : ph;
      if (ph.x >= q.x && q.x >= pm.x && ph.x != q.x && in_triangle(t0, pm, t2, q)) {
        const double tan = std::abs(ph.y - q.y) / (ph.x - q.x);
        if (locally_inside(p, h) &&
            (tan < tan_min ||
             (tan == tan_min && (q.x > pt(m).x || (q.x == pt(m).x && sector_contains_sector(m, p)))))) {
          m = p;
          tan_min = tan;
        }
      }
      p = nx(p);
    } while (p != stop);
    return m;
  }

  /// Links a → b with a two-way bridge: a → b … (b's ring) … b' → a' → a.next.
  void split(int a, int b) {
    Node a2 = nodes_[std::size_t(a)], b2 = nodes_[std::size_t(b)];
    const int ia2 = int(nodes_.size()), ib2 = ia2 + 1;
    const int an = nx(a), bp = pv(b);
    nodes_[std::size_t(a)].next = b;
    nodes_[std::size_t(b)].prev = a;
    a2.next = an;
    a2.prev = ib2;
    b2.next = ia2;
    b2.prev = bp;
    nodes_.push_back(a2);
    nodes_.push_back(b2);
    nodes_[std::size_t(an)].prev = ia2;
    nodes_[std::size_t(bp)].next = ib2;
  }

  std::vector<Node> nodes_;
};

}  // namespace

std::size_t Polygon2::vertex_count() const {
  std::size_t n = outer.size();
  for (const auto& h : holes) n += h.size();
  return n;
}

double signed_area(const Ring2& ring) {
  double a = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    a += (ring[j].x - ring[i].x) * (ring[j].y + ring[i].y);
  }
  return a / 2.0;
}

Result<Polygon2> clean_polygon(Polygon2 poly, double min_area_m2) {
  std::vector<Ring2*> rings{&poly.outer};
  for (auto& h : poly.holes) rings.push_back(&h);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    Ring2& r = *rings[k];
    for (const glm::dvec2& p : r) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return fail("", ring_name(k) + " has a non-finite coordinate");
    }
    simplify_ring(r);
    if (r.size() < 3) return fail("", "degenerate: " + ring_name(k) + " has fewer than 3 distinct vertices");
  }
  // Crossings first: a bow tie has no net area but is self-intersecting, not degenerate.
  std::vector<const Ring2*> all(rings.begin(), rings.end());
  WIFIXR_TRY(check_crossings(all));
  for (std::size_t k = 0; k < rings.size(); ++k) {
    Ring2& r = *rings[k];
    const double area = signed_area(r);
    if (std::abs(area) < min_area_m2) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " has an area of %.3g m² (under %.3g m²)", std::abs(area), min_area_m2);
      return fail("", "degenerate: " + ring_name(k) + buf);
    }
    if ((k == 0) != (area > 0)) std::reverse(r.begin(), r.end());
  }
  for (std::size_t k = 0; k < poly.holes.size(); ++k) {
    if (!point_in_ring(poly.holes[k][0], poly.outer)) {
      return fail("", ring_name(k + 1) + " lies outside the outer ring");
    }
    for (std::size_t j = 0; j < poly.holes.size(); ++j) {
      if (j != k && point_in_ring(poly.holes[k][0], poly.holes[j])) {
        return fail("", ring_name(k + 1) + " lies inside " + ring_name(j + 1));
      }
    }
  }
  return poly;
}

Result<std::vector<std::uint32_t>> triangulate(const Polygon2& poly) {
  EarClipper clipper;
  const int outer = clipper.add_ring(poly.outer, 0);
  std::uint32_t next_index = std::uint32_t(poly.outer.size());
  std::vector<std::pair<double, int>> holes;
  for (const auto& h : poly.holes) {
    const int start = clipper.add_ring(h, next_index);
    next_index += std::uint32_t(h.size());
    holes.emplace_back(clipper.leftmost_x(start), start);
  }
  std::sort(holes.begin(), holes.end());
  for (const auto& [x, start] : holes) {
    if (!clipper.eliminate_hole(start, outer)) return fail("", "cannot connect a hole to the outer ring");
  }
  return clipper.clip(outer, poly.vertex_count() + 2 * poly.holes.size());
}

Status extrude_polygon(Mesh& mesh, const Polygon2& poly, double base_m, double top_m,
                       const ExtrudeColors& colors) {
  WIFIXR_TRY_ASSIGN(const auto tris, triangulate(poly));
  std::vector<glm::dvec2> flat;
  flat.reserve(poly.vertex_count());
  flat.insert(flat.end(), poly.outer.begin(), poly.outer.end());
  for (const auto& h : poly.holes) flat.insert(flat.end(), h.begin(), h.end());
  const float z0 = float(base_m), z1 = float(top_m);
  auto vertex = [&](glm::dvec2 p, float z, glm::vec3 n, glm::vec3 c) {
    const glm::vec3 pos(float(p.x), float(p.y), z);
    mesh.vertices.push_back(MeshVertex{pos, n, c});
    mesh.bounds.extend(pos);
    return std::uint32_t(mesh.vertices.size() - 1);
  };
  // Roof and floor share the triangulation; each has its own vertices (flat shading).
  const auto roof = std::uint32_t(mesh.vertices.size());
  for (const glm::dvec2& p : flat) vertex(p, z1, {0, 0, 1}, colors.roof);
  const auto floor = std::uint32_t(mesh.vertices.size());
  for (const glm::dvec2& p : flat) vertex(p, z0, {0, 0, -1}, colors.wall);
  const auto& t = tris;
  for (std::size_t i = 0; i < t.size(); i += 3) {
    mesh.indices.insert(mesh.indices.end(), {roof + t[i], roof + t[i + 1], roof + t[i + 2]});
    mesh.indices.insert(mesh.indices.end(), {floor + t[i], floor + t[i + 2], floor + t[i + 1]});
  }
  // Walls: the outer ring is counter-clockwise and holes clockwise, so the solid is always on
  // the left of an edge a→b and its outward normal is to the right.
  auto walls = [&](const Ring2& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const glm::dvec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      const glm::dvec2 right = glm::normalize(glm::dvec2(b.y - a.y, a.x - b.x));
      const glm::vec3 n(float(right.x), float(right.y), 0.0f);
      const std::uint32_t a0 = vertex(a, z0, n, colors.wall), b0 = vertex(b, z0, n, colors.wall);
      const std::uint32_t b1 = vertex(b, z1, n, colors.wall), a1 = vertex(a, z1, n, colors.wall);
      mesh.indices.insert(mesh.indices.end(), {a0, b0, b1, a0, b1, a1});
    }
  };
  walls(poly.outer);
  for (const auto& h : poly.holes) walls(h);
  return Ok{};
}

Status append_planar_surface(Mesh& mesh, const std::vector<std::vector<glm::dvec3>>& rings, glm::vec3 color) {
  if (rings.empty() || rings[0].size() < 3)
    return fail("", "degenerate: a surface with fewer than 3 vertices");
  glm::dvec3 n(0.0);
  const auto& outer = rings[0];
  for (std::size_t i = 0; i < outer.size(); ++i) {
    const glm::dvec3 a = outer[i], b = outer[(i + 1) % outer.size()];
    n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double len = glm::length(n);
  if (!(len > 1e-9)) return fail("", "degenerate: a surface with no area");
  n /= len;
  // An in-plane basis (u, v) with u × v = n, so the outer ring stays counter-clockwise in 2-D.
  const glm::dvec3 helper = std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, n)), v = glm::cross(n, u);
  Polygon2 poly;
  std::map<std::pair<double, double>, glm::dvec3> back;  // 2-D → the original 3-D vertex
  for (std::size_t k = 0; k < rings.size(); ++k) {
    Ring2 r;
    for (const glm::dvec3& p : rings[k]) {
      const glm::dvec2 q(glm::dot(p, u), glm::dot(p, v));
      r.push_back(q);
      back.emplace(std::make_pair(q.x, q.y), p);
    }
    (k == 0 ? poly.outer : poly.holes.emplace_back()) = std::move(r);
  }
  WIFIXR_TRY_ASSIGN(const auto clean, clean_polygon(std::move(poly), 1e-4));
  WIFIXR_TRY_ASSIGN(const auto tris, triangulate(clean));
  const auto first = std::uint32_t(mesh.vertices.size());
  const glm::vec3 nf(n);
  auto emit = [&](const Ring2& r) {
    for (const glm::dvec2& q : r) {
      const glm::vec3 p(back.at({q.x, q.y}));
      mesh.vertices.push_back({p, nf, color});
      mesh.bounds.extend(p);
    }
  };
  emit(clean.outer);
  for (const auto& h : clean.holes) emit(h);
  for (std::uint32_t i : tris) mesh.indices.push_back(first + i);
  return Ok{};
}

}  // namespace wifixr::assets
