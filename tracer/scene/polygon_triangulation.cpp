#include "tracer/scene/polygon_triangulation.h"

#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace tracer {
namespace {

using Triangles = std::vector<std::array<size_t, 3>>;

// Newell's normal: robust for any planar-ish polygon, whatever its winding.
glm::dvec3 newell_normal(std::span<const glm::vec3> c) {
  glm::dvec3 n(0.0);
  for (size_t i = 0; i < c.size(); ++i) {
    const glm::dvec3 a(c[i]), b(c[(i + 1) % c.size()]);
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

// The corners projected onto the plane that drops the normal's largest axis,
// wound counter-clockwise.
std::vector<glm::dvec2> project(std::span<const glm::vec3> c, const glm::dvec3& n) {
  const glm::dvec3 a = glm::abs(n);
  const int drop = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const bool flip = n[drop] < 0.0;
  std::vector<glm::dvec2> p(c.size());
  for (size_t i = 0; i < c.size(); ++i)
    p[i] = glm::dvec2(c[i][u], flip ? -double(c[i][v]) : double(c[i][v]));
  return p;
}

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Every turn to the left, or so nearly straight that the file's rounding may
// have bent it: a circle of 100,000 corners written with 6 decimals has
// turns of 1e-13 and rounding errors of 1e-10, so a strict test called it
// concave. The tolerance is an area, relative to the polygon's size; a real
// dent (a star's) is many orders above it.
bool is_convex(const std::vector<glm::dvec2>& p) {
  glm::dvec2 lo = p[0], hi = p[0];
  for (const glm::dvec2& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
  const glm::dvec2 size = hi - lo;
  const double tolerance = 1e-9 * glm::dot(size, size);
  for (size_t i = 0; i < p.size(); ++i)
    if (cross(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]) < -tolerance) return false;
  return true;
}

Triangles fan(size_t n) {
  Triangles out;
  for (size_t i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
  return out;
}

bool inside(const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return cross(a, b, q) >= 0.0 && cross(b, c, q) >= 0.0 && cross(c, a, q) >= 0.0;
}

// Ear clipping (Meisters 1975): cut off a convex corner whose triangle holds
// no other corner, until three remain. A face that is not simple may have no
// ear left; the rest is then fanned, which keeps every corner covered.
Triangles clip_ears(const std::vector<glm::dvec2>& p) {
  std::vector<size_t> left(p.size());
  for (size_t i = 0; i < p.size(); ++i) left[i] = i;
  Triangles out;
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const size_t a = left[(k + left.size() - 1) % left.size()], b = left[k],
                   c = left[(k + 1) % left.size()];
      if (cross(p[a], p[b], p[c]) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (size_t other : left)
        if (other != a && other != b && other != c && inside(p[other], p[a], p[b], p[c])) {
          empty = false;
          break;
        }
      if (!empty) continue;
      out.push_back({a, b, c});
      left.erase(left.begin() + std::ptrdiff_t(k));
      clipped = true;
    }
    if (!clipped) break;
  }
  for (size_t i = 1; i + 1 < left.size(); ++i) out.push_back({left[0], left[i], left[i + 1]});
  return out;
}

}  // namespace

std::optional<Triangles> triangulate_polygon(std::span<const glm::vec3> c) {
  const size_t n = c.size();
  if (n < 3) return Triangles{};
  if (n == 3) return Triangles{{0, 1, 2}};
  if (n == 4) {
    // Float arithmetic as tinyobjloader's, so existing quads split the same.
    const glm::vec3 e02 = c[2] - c[0], e13 = c[3] - c[1];
    const float d02 = e02.x * e02.x + e02.y * e02.y + e02.z * e02.z;
    const float d13 = e13.x * e13.x + e13.y * e13.y + e13.z * e13.z;
    if (d02 < d13) return Triangles{{0, 1, 2}, {0, 2, 3}};
    return Triangles{{0, 1, 3}, {1, 2, 3}};
  }
  const glm::dvec3 normal = newell_normal(c);
  if (!(glm::length(normal) > 0.0)) return fan(n);  // degenerate: no plane to clip in
  const std::vector<glm::dvec2> p = project(c, normal);
  if (is_convex(p)) return fan(n);
  if (n > kMaxEarClippedCorners) return std::nullopt;
  return clip_ears(p);
}

}  // namespace tracer
