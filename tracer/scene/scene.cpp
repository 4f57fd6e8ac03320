#include "tracer/scene/scene.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "tracer/base/error.h"

namespace tracer {

Aabb Scene::bounds() const {
  Aabb box;
  for (const TriangleIndices& tri : triangles)
    for (uint32_t index : tri.vertex) box.extend(positions[index]);
  return box;
}

bool Scene::has_secondary_rays() const {
  for (const Shape& shape : shapes)
    if (!shape.triangles.empty() && materials[shape.material].casts_secondary_rays()) return true;
  return false;
}

size_t Scene::memory_bytes() const {
  size_t bytes = positions.size() * sizeof(glm::vec3) + normals.size() * sizeof(glm::vec3) +
                 triangles.size() * sizeof(TriangleIndices);
  for (const Shape& shape : shapes)
    bytes += sizeof(Shape) + shape.triangles.size() * sizeof(uint32_t);
  bytes += materials.size() * sizeof(Material);
  return bytes;
}

void Scene::validate() const {
  if (materials.empty()) throw InputError(source + ": scene has no material");
  for (size_t id = 0; id < triangles.size(); ++id) {
    const TriangleIndices& tri = triangles[id];
    for (int c = 0; c < 3; ++c) {
      if (tri.vertex[c] >= positions.size())
        throw InputError(source + ": triangle " + std::to_string(id) +
                         ": vertex index out of range");
      const glm::vec3& p = positions[tri.vertex[c]];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(source + ": triangle " + std::to_string(id) + ": NaN or infinite vertex");
      if (tri.normal[c] != kNoNormal && tri.normal[c] >= normals.size())
        throw InputError(source + ": triangle " + std::to_string(id) +
                         ": normal index out of range");
    }
    if (tri.material >= materials.size() || tri.shape >= shapes.size())
      throw InputError(source + ": triangle " + std::to_string(id) + ": bad material or shape");
  }
}

Scene make_triangle_scene(const std::vector<glm::vec3>& corners, std::string source) {
  Scene scene;
  scene.source = std::move(source);
  scene.materials.push_back(default_material());
  scene.shapes.push_back(Shape{"triangles", 0, {}});
  scene.positions = corners;
  for (uint32_t id = 0; id < corners.size() / 3; ++id) {
    scene.triangles.push_back(
        {{3 * id, 3 * id + 1, 3 * id + 2}, {kNoNormal, kNoNormal, kNoNormal}, 0, 0});
    scene.shapes[0].triangles.push_back(id);
  }
  return scene;
}

}  // namespace tracer
