// The shader's packet path (shade_primary_packet, its arithmetic in AVX lanes:
// shading_lanes.h) against its scalar definition (trace_primary), lane by
// lane and bit for bit, on scenes made to reach every branch the lanes must
// reproduce: back faces, vertex normals that point away or cancel out,
// mirrors, glass seen from outside and from inside (total internal
// reflection), emitters, black surfaces, misses, both ray offsets, and scales
// where the geometric normal leaves glm::normalize's range (unit_vector's
// rescaling).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tracer/render/stage_table.h"
#include "tracer/render/whitted_shader.h"

namespace tracer {
namespace {

// Random triangles in a box of the given size, each with one of the
// materials below, half of them with vertex normals (some pointing away from
// the face, some summing to zero).
Scene lanes_scene(float size, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-size, size);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Scene scene;
  scene.source = "shading lanes test scene";
  Material diffuse;
  Material emitter;
  emitter.emission = glm::vec3(2.0f, 1.0f, 0.5f);
  Material black;
  black.diffuse = glm::vec3(0.0f);
  black.emission = glm::vec3(0.25f);
  Material mirror;
  mirror.kind = MaterialKind::mirror;
  mirror.specular = glm::vec3(0.9f, 0.8f, 0.7f);
  mirror.diffuse = glm::vec3(0.1f);
  Material glass;
  glass.kind = MaterialKind::dielectric;
  glass.diffuse = glm::vec3(0.0f);
  Material dense = glass;
  dense.index_of_refraction = 9.5f;
  Material thin = glass;
  thin.index_of_refraction = 0.4f;  // total internal reflection from outside
  scene.materials = {diffuse, emitter, black, mirror, glass, dense, thin};
  // A shape per material, as a loaded scene has (has_secondary_rays() reads them).
  for (uint32_t m = 0; m < uint32_t(scene.materials.size()); ++m)
    scene.shapes.push_back(Shape{"material " + std::to_string(m), m, {}});
  const int triangles = 160;
  for (uint32_t id = 0; id < uint32_t(triangles); ++id) {
    const glm::vec3 centre(coordinate(random), coordinate(random), coordinate(random));
    TriangleIndices tri{};
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 corner =
          centre + 0.4f * size * glm::vec3(unit(random), unit(random), unit(random));
      tri.vertex[c] = uint32_t(scene.positions.size());
      scene.positions.push_back(corner);
      tri.normal[c] = kNoNormal;
    }
    if (id % 2 == 1) {
      const glm::vec3 n(unit(random), unit(random), unit(random));
      const uint32_t first = uint32_t(scene.normals.size());
      if (id % 6 == 1) {  // they sum to zero wherever u = v
        scene.normals.insert(scene.normals.end(), {glm::vec3(0.0f), n, -n});
      } else {
        scene.normals.insert(scene.normals.end(),
                             {n, glm::vec3(unit(random), unit(random), unit(random)), -n});
      }
      for (int c = 0; c < 3; ++c) tri.normal[c] = first + uint32_t(c);
    }
    tri.material = id % uint32_t(scene.materials.size());
    tri.shape = tri.material;
    scene.triangles.push_back(tri);
    scene.shapes[tri.shape].triangles.push_back(id);
  }
  scene.validate();
  return scene;
}

bool same_colour(const glm::vec3& a, const glm::vec3& b) {
  return std::bit_cast<uint32_t>(a.x) == std::bit_cast<uint32_t>(b.x) &&
         std::bit_cast<uint32_t>(a.y) == std::bit_cast<uint32_t>(b.y) &&
         std::bit_cast<uint32_t>(a.z) == std::bit_cast<uint32_t>(b.z);
}

constexpr int kPackets = 300;  // of 1 to 8 rays in turn

const AccelKind& wide_kind() {
  for (const AccelKind& kind : accel_kinds())
    if (std::string(kind.name) == "wide") return kind;
  throw std::logic_error("no wide structure");
}

struct LanesCompared {
  int lanes = 0;
  std::vector<int> hits_by_material;  // lanes whose primary ray hit each material
};

// Fails on the first lane that differs; returns what was compared.
LanesCompared expect_lanes_match_scalar(const Scene& scene, float size, OffsetMethod offset,
                                        int bounces, uint32_t seed) {
  RenderSettings render_settings;
  const std::unique_ptr<Accel> accel = wide_kind().build(scene, render_settings);
  ShadingSettings settings;
  settings.lights = {{glm::vec3(0.3f, 0.9f, 0.2f) * size, 1.0f},
                     {glm::vec3(-0.5f, 0.1f, 0.7f) * size, 0.5f}};
  settings.bounces = bounces;
  settings.ray_offset = 1e-4f * size;
  settings.offset = offset;
  const WhittedShader shader(scene, *accel, settings);
  EXPECT_TRUE(scene.has_secondary_rays());

  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  LanesCompared compared;
  compared.hits_by_material.assign(scene.materials.size(), 0);
  for (int p = 0; p < kPackets; ++p) {
    RayPacket packet;
    packet.count = 1 + p % RayPacket::kSize;
    const glm::vec3 origin = size * glm::vec3(unit(random), unit(random), unit(random));
    const glm::vec3 towards(unit(random), unit(random), unit(random));
    for (int i = 0; i < packet.count; ++i) {  // a coherent bundle, as a 4x2 block's
      packet.rays[i].origin = origin;
      packet.rays[i].direction =
          towards + 0.05f * glm::vec3(unit(random), unit(random), unit(random));
    }
    Hit hits[RayPacket::kSize];
    TraversalCounters counters;
    accel->closest_hit_packet(packet, hits, counters);
    glm::vec3 colours[RayPacket::kSize];
    RayCounts packet_rays;
    shader.shade_primary_packet(packet, hits, colours, packet_rays, counters);
    RayCounts single_rays;
    for (int i = 0; i < packet.count; ++i) {
      const glm::vec3 single = shader.trace_primary(packet.rays[i], single_rays, counters);
      EXPECT_TRUE(same_colour(colours[i], single))
          << "packet " << p << " lane " << i << ": " << colours[i].x << " " << colours[i].y << " "
          << colours[i].z << " against " << single.x << " " << single.y << " " << single.z;
      if (!same_colour(colours[i], single)) return compared;
      ++compared.lanes;
      if (hits[i].found()) ++compared.hits_by_material[scene.triangles[hits[i].triangle].material];
    }
    EXPECT_EQ(packet_rays.total(), single_rays.total()) << "packet " << p;
    EXPECT_EQ(packet_rays.shadow, single_rays.shadow) << "packet " << p;
  }
  return compared;
}

TEST(ShadingLanes, PacketShadingIsTheScalarShadingBitForBit) {
  // At 1e-9 and 1e9 the cross product's squared length (size^4) is out of
  // [1e-30, 1e30], where unit_vector rescales, and the triangle test's
  // products (size^3) are still in float's range.
  for (const float size : {1.0f, 1e-9f, 1e9f}) {
    const Scene scene = lanes_scene(size, 11);
    for (const OffsetMethod offset : {OffsetMethod::epsilon, OffsetMethod::robust})
      for (const int bounces : {0, 5}) {
        SCOPED_TRACE("size 1e" + std::to_string(int(std::lround(std::log10(size)))) + ", offset " +
                     offset_method_name(offset) + ", bounces " + std::to_string(bounces));
        const LanesCompared compared = expect_lanes_match_scalar(scene, size, offset, bounces, 5);
        int lanes = 0;
        for (int p = 0; p < kPackets; ++p) lanes += 1 + p % RayPacket::kSize;
        EXPECT_EQ(compared.lanes, lanes);
        for (size_t m = 0; m < scene.materials.size(); ++m)
          EXPECT_GT(compared.hits_by_material[m], 10) << "material " << m << " barely reached";
      }
  }
}

}  // namespace
}  // namespace tracer
