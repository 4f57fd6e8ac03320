#pragma once
// The per-pixel shading, written once for every stage (Whitted 1980):
//   colour = Ke + Kd * (ambient + sum over lights of I * max(0, N.L) * visible)
//          + Ks * reflected                     (mirror: illum 3, 5)
//          + F * reflected + (1 - F) * refracted (dielectric: illum 4, 6, 7)
// with one shadow ray per light, no distance fall-off, and Fresnel F from Ni.
// With light_samples > 0 the emissive triangles are the lights instead (area
// lights, soft shadows): the sum becomes the Monte Carlo estimate of
//   (1/pi) * integral over the emitters of Ke * cos(surface) * cos(light) / d^2
// with light_samples shadow rays to points drawn by AreaLights.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "tracer/accel/accel.h"
#include "tracer/geometry/ray_offset.h"
#include "tracer/render/area_lights.h"
#include "tracer/render/sample_stream.h"
#include "tracer/scene/scene.h"

namespace tracer {

class RayTree;                 // ray_tree.h: the inspector's record of one pixel's rays
enum class RayKind : uint8_t;  // ray_tree.h

struct RayCounts {
  uint64_t primary = 0;
  uint64_t shadow = 0;
  uint64_t secondary = 0;  // reflection and refraction
  uint64_t total() const { return primary + shadow + secondary; }
  RayCounts& operator+=(const RayCounts& o) {
    primary += o.primary;
    shadow += o.shadow;
    secondary += o.secondary;
    return *this;
  }
};

struct ShadingSettings {
  std::vector<PointLight> lights;
  float ambient = 0.1f;
  int bounces = 5;
  // Secondary rays start this far off the surface along the geometric normal,
  // against self-intersection ("shadow acne"). Scaled to the scene's size.
  float ray_offset = 1e-4f;
  OffsetMethod offset = OffsetMethod::epsilon;
  int light_samples = 0;                    // 0: the point lights above
  const AreaLights* area_lights = nullptr;  // used when light_samples > 0
};

class WhittedShader {
 public:
  WhittedShader(const Scene& scene, const Accel& accel, const ShadingSettings& settings);
  // Linear radiance along a primary ray, finite and at most 1e30 per channel
  // (a sample that is not finite is black). samples supplies the path's random
  // numbers (area lights); without them only the point-light model runs.
  // tree, when given, records every ray traced (ray_tree.h): `tracelab
  // inspect`. A frame passes none, and pays one test of the pointer a ray.
  glm::vec3 trace_primary(const Ray& ray, RayCounts& rays, TraversalCounters& traversal,
                          SampleStream* samples = nullptr, RayTree* tree = nullptr) const;
  // The same for a packet of primary rays whose closest hits were traced
  // together (hits[i] = accel.closest_hit(packet.rays[i])), without samples:
  // colours[i] is trace_primary(packet.rays[i]) bit for bit. The shadow rays
  // of the packet's hits to each point light go to the structure as one
  // packet (Accel::occluded_packet): rays from neighbouring surface points to
  // one point are as coherent as the primary rays (Wald et al. 2001).
  void shade_primary_packet(const RayPacket& packet, const Hit* hits, glm::vec3* colours,
                            RayCounts& rays, TraversalCounters& traversal) const;

 private:
  struct Path {  // what every bounce of one primary ray shares
    RayCounts& rays;
    TraversalCounters& traversal;
    SampleStream* samples;
    RayTree* tree;  // nullptr but in the inspector
  };
  glm::vec3 trace(const Ray& ray, int depth, RayKind kind, Path& path) const;
  // trace() with the ray, its hit and the rays its hit point casts recorded in path.tree.
  glm::vec3 trace_recorded(const Ray& ray, int depth, RayKind kind, Path& path) const;
  // True when the shadow ray reaches its light (recorded in path.tree if any).
  bool reaches_light(const Ray& shadow, Path& path) const;
  // What shading needs of a hit point: its material, the normal facing the
  // viewer, and the origins of the rays it casts on either side.
  struct Surface {
    const Material* material;
    glm::vec3 point;
    glm::vec3 geometric;  // facing the incoming ray
    glm::vec3 normal;     // shading normal, on the geometric normal's side
    glm::vec3 above;      // shadow and reflection rays start here
    glm::vec3 below;      // refraction rays
    bool front;           // the ray enters the surface (glass)
  };
  // One hit's; surface_lanes() (shading_lanes.h) is the same for a packet's.
  Surface surface(const Ray& ray, const Hit& hit) const;
  glm::vec3 shade(const Ray& ray, const Hit& hit, int depth, Path& path) const;
  // shade() for each lane of a packet whose closest hits are known (black
  // where there is none), its arithmetic in AVX lanes (shading_lanes.h), the
  // lanes' shadow rays to each light and their reflected and refracted rays
  // each traced as one packet.
  void shade_packet(const RayPacket& packet, const Hit* hits, int depth, glm::vec3* colours,
                    Path& path) const;
  // trace() for each lane of a packet of secondary rays.
  void trace_packet(const RayPacket& packet, int depth, glm::vec3* colours, Path& path) const;
  // trace_packet() once every ray is known to be traceable, without the counts.
  void trace_traceable_packet(const RayPacket& packet, int depth, glm::vec3* colours,
                              Path& path) const;
  // Fewer secondary rays than this go one by one: on one or two rays the
  // packet kernel's set-up outweighs what it shares (CornellBox-Water's
  // wide frame, callgrind: 1.9% fewer instructions than packets of any size).
  static constexpr int kMinSecondaryPacket = 3;
  // colour (emission and direct light) plus the mirror's or glass's bounces.
  // The rays a mirror or glass hit casts and how they weigh (none for a
  // diffuse surface). shade_packet() does the same arithmetic in lanes
  // (bounce_lanes, shading_lanes.h), held to this bit for bit by
  // tests/shading_lanes_test.cpp.
  enum class BounceKind : uint8_t { none, mirror, total_reflection, fresnel };
  struct Bounces {
    BounceKind kind = BounceKind::none;
    Ray reflected;  // mirror, total_reflection, fresnel
    Ray refracted;  // fresnel
    float fresnel = 0.0f;
  };
  static Bounces bounces_of(const Ray& ray, const Surface& surface);
  glm::vec3 add_bounces(const Ray& ray, const Surface& surface, glm::vec3 colour, int depth,
                        Path& path) const;
  glm::vec3 direct_light(const glm::vec3& point, const glm::vec3& normal,
                         const glm::vec3& shadow_origin, Path& path) const;
  glm::vec3 area_light(const glm::vec3& normal, const glm::vec3& shadow_origin, Path& path) const;

  const Scene& scene_;
  const Accel& accel_;
  ShadingSettings settings_;
  bool secondary_rays_;  // false for scenes without mirror or glass
};

}  // namespace tracer
