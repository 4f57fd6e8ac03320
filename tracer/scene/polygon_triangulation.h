#pragma once
// Splitting an OBJ face of n corners into n - 2 triangles, in time bounded
// by the face's size (tinyobjloader's own ear clipping is quadratic per ear
// and hung for minutes on one 100,000-corner face):
//   3 corners: the triangle;
//   4: along the shorter diagonal (0-2 when strictly shorter, else 1-3), as
//      tinyobjloader has always split them, so quads give the same triangles;
//   5 or more, convex: a fan from corner 0, O(n);
//   5 to kMaxEarClippedCorners, not convex: ear clipping in the face's
//      plane, O(n^2) per ear at most;
//   more, not convex: an error the loader reports with FILE:LINE.
#include <array>
#include <cstddef>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

namespace tracer {

inline constexpr size_t kMaxEarClippedCorners = 256;

// Triangles as corner positions within the face (0 .. n - 1), in the face's
// winding; empty (nullopt) for a concave face above kMaxEarClippedCorners.
std::optional<std::vector<std::array<size_t, 3>>> triangulate_polygon(
    std::span<const glm::vec3> corners);

}  // namespace tracer
