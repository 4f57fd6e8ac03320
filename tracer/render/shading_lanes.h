#pragma once
// The shader's per-hit arithmetic for the 8 lanes of a packet at once: what
// WhittedShader::surface() and bounces_of() compute for one hit, here for
// up to 8 in AVX lanes (Vec3Lanes, the same float operations in the same
// order), so lane i is the scalar shader's value for hit i bit for bit. The
// scalar code stays the definition; this is its packet form, where the scalar
// loop over a packet's lanes spent a third of a wide frame in branches that
// the lanes' values decide at random (front or back, glass or not) and in
// copies of its structs (perf, CornellBox-Water, 2026-12-16).
#include <cstdint>

#include "tracer/geometry/ray_offset.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/geometry/vec3_lanes.h"
#include "tracer/scene/scene.h"

namespace tracer {

// What shading needs of up to 8 hit points; lanes outside `found` hold
// values of no meaning, which nothing reads.
struct SurfaceLanes {
  uint32_t found = 0;  // bit per lane with a hit
  const Material* material[RayPacket::kSize] = {};
  Vec3Lanes direction;  // the incoming rays' directions
  Vec3Lanes point;
  Vec3Lanes geometric;  // facing the incoming ray
  Vec3Lanes normal;     // shading normal, on the geometric normal's side
  Vec3Lanes above;      // shadow and reflection rays start here
  Vec3Lanes below;      // refraction rays
  __m256 front;         // all ones where the ray enters the surface (glass)
};

// WhittedShader::surface() of each hit of the packet (rays[i] and hits[i],
// i < packet.count). ray_offset and offset as in ShadingSettings.
SurfaceLanes surface_lanes(const Scene& scene, const RayPacket& packet, const Hit* hits,
                           float ray_offset, OffsetMethod offset);

// WhittedShader::bounces_of() in lanes: the rays a mirror or glass hit casts
// and how they weigh. Lanes of a diffuse material cast none.
struct BounceLanes {
  uint32_t reflects = 0;                 // mirror, total internal reflection or Fresnel glass
  uint32_t refracts = 0;                 // Fresnel glass: also a refracted ray
  uint32_t total = 0;                    // total internal reflection: the reflection unweighted
  Vec3Lanes reflected;                   // directions; reflected rays start at above
  Vec3Lanes refracted;                   // refracted rays start at below
  __m256 fresnel = _mm256_setzero_ps();  // the reflected ray's weight where refracts
};
BounceLanes bounce_lanes(const SurfaceLanes& surface);

}  // namespace tracer
