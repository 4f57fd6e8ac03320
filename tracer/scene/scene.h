#pragma once
// The loaded scene, indexed by triangle id (the triangle's order in the file).
// Acceleration structures derive their own layouts from it (the report's list
// of shapes, a flat array, trees); shading reads normals and materials here.
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tracer/geometry/aabb.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/coordinate_range.h"
#include "tracer/scene/material.h"

namespace tracer {

inline constexpr uint32_t kNoNormal = std::numeric_limits<uint32_t>::max();

struct TriangleIndices {
  uint32_t vertex[3];
  uint32_t normal[3];  // kNoNormal when the face has no vn: flat shading
  uint32_t material;
  uint32_t shape;
};

// A named group of triangles (an OBJ `o`/`g` with one material), as in the report.
struct Shape {
  std::string name;
  uint32_t material = 0;
  std::vector<uint32_t> triangles;  // ids, increasing
};

// A point light adds intensity * cosine, with no fall-off: 1e6 is bright
// beyond use and far from float overflow, whatever the number of lights.
inline constexpr float kMaxLightIntensity = 1e6f;

struct PointLight {
  glm::vec3 position{0.0f};
  float intensity = 1.0f;
  bool operator==(const PointLight&) const = default;
};

// What --light and the viewer's light editor accept: a position within
// +-kMaxViewCoordinate, an intensity from 0 to kMaxLightIntensity (false for NaN).
inline bool within_light_range(const PointLight& light) {
  return within_view_range(light.position) && light.intensity >= 0.0f &&
         light.intensity <= kMaxLightIntensity;
}

struct Scene {
  std::string source;  // the file it came from, or a description
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<TriangleIndices> triangles;
  std::vector<Shape> shapes;
  std::vector<Material> materials;  // never empty: index 0 may be the default
  // What the file itself says of the view (glTF's first camera and its
  // KHR_lights_punctual point lights); OBJ and PLY say nothing. Used when
  // the user gives no --camera / --light, before the automatic view.
  std::optional<CameraSettings> camera;
  std::vector<PointLight> lights;

  size_t triangle_count() const { return triangles.size(); }
  glm::vec3 vertex(uint32_t triangle, int corner) const {
    return positions[triangles[triangle].vertex[corner]];
  }
  const Material& material_of(uint32_t triangle) const {
    return materials[triangles[triangle].material];
  }
  Aabb bounds() const;
  bool has_secondary_rays() const;  // any mirror or glass material in use
  size_t memory_bytes() const;      // what the arrays above hold
  // Checks the invariants a hand-built scene (tests) must share with a loaded one.
  void validate() const;
};

// Builds a scene straight from triangle corners, one shape, default material.
Scene make_triangle_scene(const std::vector<glm::vec3>& corners, std::string source);

}  // namespace tracer
