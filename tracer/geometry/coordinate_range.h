#pragma once
// The largest |coordinate| anything may have: scene vertices, the camera,
// lights. Ray-triangle tests multiply three differences of coordinates
// (Moller-Trumbore's t is a dot product of a cross product), so (2e12)^3
// must stay below float's 3.4e38; beyond it a ray's arithmetic overflows to
// infinity and NaN. Loaders and flags refuse what lies beyond, naming it.
namespace tracer {

inline constexpr float kMaxCoordinate = 1e12f;

// The smallest extent a scene may have: a ray-triangle determinant is a
// product of two edge lengths, and below about 1e-19 each it underflows to 0
// (every ray misses); 1e-12 keeps a margin for the products around it.
inline constexpr float kMinSceneExtent = 1e-12f;

}  // namespace tracer
