#include "app/io/ray_tree_json.h"

#include <cmath>
#include <cstdio>
#include <glm/vec3.hpp>
#include <sstream>

#include "app/io/stats_json.h"

namespace tracelab {
namespace {

// Round-trips a float; JSON has no infinity or NaN, so those are null.
std::string number(float value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", double(value));
  return buffer;
}

std::string vec3(const glm::vec3& v) {
  return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
}

std::string triangle_or_null(uint32_t id) {
  return id == tracer::kNoTriangle ? "null" : std::to_string(id);
}

}  // namespace

std::string ray_tree_json(const tracer::Scene& scene, const tracer::RenderSettings& s, int x, int y,
                          const tracer::RayTree& tree,
                          const std::vector<tracer::StructureRetrace>& structures) {
  const tracer::RayCounts counts = tree.counts();
  std::ostringstream j;
  j << "{\n";
  j << "  \"scene\": " << json_quoted(scene.source) << ",\n";
  j << "  \"triangles\": " << scene.triangle_count() << ",\n";
  j << "  \"pixel\": [" << x << ", " << y << "],\n";
  j << "  \"width\": " << s.width << ",\n";
  j << "  \"height\": " << s.height << ",\n";
  j << "  \"accel\": " << json_quoted(s.accel) << ",\n";
  j << "  \"intersector\": " << json_quoted(tracer::intersector_name(s.intersector)) << ",\n";
  j << "  \"spp\": " << s.spp << ",\n";
  j << "  \"light_samples\": " << s.light_samples << ",\n";
  j << "  \"bounces\": " << s.bounces << ",\n";
  j << "  \"radiance\": " << vec3(tree.radiance) << ",\n";
  j << "  \"rays_primary\": " << counts.primary << ",\n";
  j << "  \"rays_shadow\": " << counts.shadow << ",\n";
  j << "  \"rays_secondary\": " << counts.secondary << ",\n";
  j << "  \"rays\": [";
  const std::vector<tracer::TracedRay>& rays = tree.rays();
  for (size_t i = 0; i < rays.size(); ++i) {
    const tracer::TracedRay& r = rays[i];
    const bool shadow = r.kind == tracer::RayKind::shadow;
    const uint32_t triangle = tracer::tree_triangle(structures, tree, i);
    j << (i ? "," : "") << "\n    {";
    j << "\"index\": " << i;
    j << ", \"kind\": " << json_quoted(tracer::ray_kind_name(r.kind));
    j << ", \"depth\": " << r.depth;
    j << ", \"parent\": " << (r.parent == tracer::kNoParent ? "null" : std::to_string(r.parent));
    j << ", \"sample\": " << r.sample;
    j << ", \"origin\": " << vec3(r.ray.origin);
    j << ", \"direction\": " << vec3(r.ray.direction);
    j << ", \"t_min\": " << number(r.ray.t_min);
    j << ", \"t_max\": " << number(r.ray.t_max);
    j << ", \"traced\": " << (r.traced ? "true" : "false");
    if (shadow) j << ", \"occluded\": " << (r.occluded ? "true" : "false");
    j << ", \"hit_triangle\": " << triangle_or_null(triangle);
    j << ", \"t\": " << (shadow || !r.hit.found() ? "null" : number(r.hit.t));
    if (triangle == tracer::kNoTriangle) {
      j << ", \"shape\": null, \"material\": null";
    } else {
      const tracer::TriangleIndices& t = scene.triangles[triangle];
      j << ", \"shape\": " << json_quoted(scene.shapes[t.shape].name);
      j << ", \"material\": " << json_quoted(scene.materials[t.material].name);
    }
    j << ",\n     \"structures\": {";
    for (size_t k = 0; k < structures.size(); ++k) {
      const tracer::StructureRetrace& column = structures[k];
      const tracer::RetracedRay& c = column.rays[i];
      const bool counted = column.kind->counts_traversal && c.traced;
      j << (k ? ", " : "") << json_quoted(column.kind->name) << ": {";
      j << "\"boxes\": " << (counted ? std::to_string(c.counters.boxes_tested) : "null");
      j << ", \"triangles\": " << (counted ? std::to_string(c.counters.triangles_tested) : "null");
      if (shadow) {
        j << ", \"occluded\": " << (c.occluded ? "true" : "false");
        j << ", \"hit_triangle\": " << triangle_or_null(c.occluder);
      } else {
        j << ", \"hit_triangle\": " << triangle_or_null(c.hit.triangle);
      }
      j << "}";
    }
    j << "}}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

}  // namespace tracelab
