// The inspector's ray tree (tracer/render/ray_tree.h) and its re-trace
// through every structure (ray_tree_retrace.h): the tree must be exactly the
// rays a frame traces for the pixel, and every exact structure must find on
// each of them what the shader found.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/render/ray_tree.h"
#include "tracer/render/ray_tree_retrace.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"
#include "tracer/render/traversal_image.h"

namespace tracer {
namespace {

struct Pixel {
  int x, y;
  const char* what;  // the surface the primary ray meets, on the default view
};

// The default view of scenes/default.obj at 1024x768: a diffuse wall, the
// mirror sphere, the glass sphere, the water.
constexpr Pixel kPixels[] = {
    {512, 400, "backWall"}, {350, 450, "mirrorSphere"}, {700, 500, "glassSphere"},
    {400, 600, "water"},    {0, 0, "a corner"},         {1023, 767, "a corner"},
};

std::string replay(const Pixel& p) {
  return "replay: tracelab inspect scenes/default.obj --pixel " + std::to_string(p.x) + "," +
         std::to_string(p.y);
}

bool same_bits(const glm::vec3& a, const glm::vec3& b) {
  for (int c = 0; c < 3; ++c)
    if (std::bit_cast<uint32_t>(a[c]) != std::bit_cast<uint32_t>(b[c])) return false;
  return true;
}

TEST(RayTree, ExactStructuresFindWhatTheShaderFoundOnEveryRay) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  const RenderSettings settings;  // 1024x768, octree, 5 bounces
  bool secondary_rays = false;
  for (const Pixel& p : kPixels) {
    const RayTree tree = renderer.trace_pixel(settings, p.x, p.y);
    ASSERT_FALSE(tree.rays().empty()) << replay(p);
    const TracedRay& primary = tree.rays()[0];
    ASSERT_EQ(primary.kind, RayKind::primary);
    if (primary.hit.found()) {
      const Material& material = scene->material_of(primary.hit.triangle);
      if (material.casts_secondary_rays()) {
        EXPECT_GT(tree.counts().secondary, 0u) << replay(p) << ": " << material.name;
        secondary_rays = true;
      }
    }
    const std::vector<StructureRetrace> structures = retrace_ray_tree(*scene, settings, tree);
    ASSERT_EQ(structures.size(), accel_kinds().size());
    for (const StructureRetrace& column : structures) {
      if (!column.kind->exact) continue;
      ASSERT_EQ(column.rays.size(), tree.rays().size());
      for (size_t i = 0; i < tree.rays().size(); ++i) {
        const TracedRay& r = tree.rays()[i];
        const RetracedRay& c = column.rays[i];
        ASSERT_TRUE(r.traced) << replay(p) << ", ray " << i;
        if (r.kind == RayKind::shadow) {
          EXPECT_EQ(c.occluded, r.occluded)
              << replay(p) << ", shadow ray " << i << " in " << column.kind->name;
        } else {
          EXPECT_EQ(c.hit.triangle, r.hit.triangle) << replay(p) << ", " << ray_kind_name(r.kind)
                                                    << " ray " << i << " in " << column.kind->name;
          EXPECT_TRUE(same_bits(c.hit, r.hit))
              << replay(p) << ", ray " << i << " in " << column.kind->name;
        }
      }
    }
  }
  EXPECT_TRUE(secondary_rays)
      << "no pixel met a mirror or glass: the test checks less than it says";
}

// A tree's parents come before their children; depths follow the parents;
// the mirror pixel has a reflection child of its primary ray.
TEST(RayTree, ParentsComeFirstAndDepthsFollowThem) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  const RenderSettings settings;
  const RayTree tree = renderer.trace_pixel(settings, 700, 500);  // the glass sphere
  bool refraction = false, reflection = false;
  for (size_t i = 0; i < tree.rays().size(); ++i) {
    const TracedRay& r = tree.rays()[i];
    if (r.kind == RayKind::primary) {
      EXPECT_EQ(r.parent, kNoParent);
      EXPECT_EQ(r.depth, 0);
      continue;
    }
    ASSERT_GE(r.parent, 0);
    ASSERT_LT(size_t(r.parent), i);
    const TracedRay& parent = tree.rays()[size_t(r.parent)];
    EXPECT_NE(parent.kind, RayKind::shadow) << "a shadow ray casts nothing";
    EXPECT_TRUE(parent.hit.found()) << "only a hit point casts rays";
    EXPECT_EQ(r.depth, parent.depth + (r.kind == RayKind::shadow ? 0 : 1));
    EXPECT_LE(r.depth, settings.bounces);
    refraction = refraction || r.kind == RayKind::refraction;
    reflection = reflection || r.kind == RayKind::reflection;
  }
  EXPECT_TRUE(refraction && reflection) << "glass casts both";
}

// The brute-force structures test every triangle for every closest-hit ray,
// and flat tests up to the first triangle in a shadow ray's way.
TEST(RayTree, BruteForceStructuresTestEveryTriangle) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  const RenderSettings settings;
  const uint64_t n = scene->triangle_count();
  for (const Pixel& p : kPixels) {
    const RayTree tree = renderer.trace_pixel(settings, p.x, p.y);
    for (const StructureRetrace& column : retrace_ray_tree(*scene, settings, tree)) {
      const std::string name = column.kind->name;
      if (name != "flat" && name != "nested") continue;
      for (size_t i = 0; i < tree.rays().size(); ++i) {
        const RetracedRay& c = column.rays[i];
        EXPECT_EQ(c.counters.boxes_tested, 0u) << replay(p) << ", ray " << i << " in " << name;
        if (tree.rays()[i].kind != RayKind::shadow) {
          EXPECT_EQ(c.counters.triangles_tested, n) << replay(p) << ", ray " << i << " in " << name;
        } else if (name == "flat") {
          EXPECT_EQ(c.counters.triangles_tested, c.occluded ? uint64_t(c.occluder) + 1 : n)
              << replay(p) << ", shadow ray " << i;
        }
      }
    }
  }
}

// The flat structure names the lowest triangle id in a shadow ray's way.
TEST(RayTree, FlatNamesTheFirstOccluder) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  const RenderSettings settings;
  const RayTree tree = renderer.trace_pixel(settings, 700, 500);
  const std::vector<StructureRetrace> structures = retrace_ray_tree(*scene, settings, tree);
  int occluded = 0;
  for (size_t i = 0; i < tree.rays().size(); ++i) {
    const TracedRay& r = tree.rays()[i];
    if (r.kind != RayKind::shadow) {
      EXPECT_EQ(tree_triangle(structures, tree, i), r.hit.triangle);
      continue;
    }
    const uint32_t occluder = tree_triangle(structures, tree, i);
    EXPECT_EQ(occluder != kNoTriangle, r.occluded) << "shadow ray " << i;
    if (occluder == kNoTriangle) continue;
    ++occluded;
    // No lower id blocks it: each triangle alone, as a scene of its own.
    for (uint32_t id = 0; id <= occluder; ++id) {
      const Scene one = make_triangle_scene(
          {scene->vertex(id, 0), scene->vertex(id, 1), scene->vertex(id, 2)}, "one triangle");
      TraversalCounters counters;
      EXPECT_EQ(find_accel("flat")->build(one, settings)->occluded(r.ray, counters), id == occluder)
          << "shadow ray " << i << ", triangle " << id;
    }
  }
  EXPECT_GT(occluded, 0) << "pixel 700,500 has shadow rays inside the glass";
}

// The view of a 1x1 image whose one pixel lies on the glass sphere: it
// points at where the glass pixel's primary ray hits, and is narrow, so
// jittered samples stay on the sphere.
RenderSettings one_pixel_at_the_glass(Renderer& renderer) {
  const RenderSettings full;
  const RayTree glass = renderer.trace_pixel(full, 700, 500);
  const TracedRay& primary = glass.rays()[0];
  CameraSettings camera = renderer.camera_for(full);
  camera.target = primary.ray.origin + primary.hit.t * primary.ray.direction;
  camera.vertical_fov_degrees = 0.5f;
  RenderSettings s;
  s.width = 1;
  s.height = 1;
  s.camera = camera;
  s.scheduler = "sequential";
  return s;
}

// The tree is what the renderer traces: a 1x1 render of the pixel counts the
// tree's rays, by kind, and gives its radiance bit for bit; with samples and
// area lights too.
TEST(RayTree, CountsWhatAOnePixelRenderCounts) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  RenderSettings base = one_pixel_at_the_glass(renderer);
  for (const char* accel : {"octree", "wide", "flat"}) {
    for (int sampled = 0; sampled < 2; ++sampled) {
      RenderSettings s = base;
      s.accel = accel;
      if (sampled) {
        s.spp = 3;
        s.light_samples = 2;
        s.seed = 5;
      }
      const RayTree tree = renderer.trace_pixel(s, 0, 0);
      Image image;
      FloatImage linear;
      const FrameStats frame = renderer.render(s, image, nullptr, nullptr, &linear);
      const RayCounts counts = tree.counts();
      const std::string what = std::string(accel) + (sampled ? ", 3 spp, 2 light samples" : "");
      EXPECT_EQ(counts.primary, frame.rays.primary) << what;
      EXPECT_EQ(counts.shadow, frame.rays.shadow) << what;
      EXPECT_EQ(counts.secondary, frame.rays.secondary) << what;
      EXPECT_GT(counts.secondary, 0u) << what << ": the pixel is on the glass sphere";
      EXPECT_TRUE(same_bits(tree.radiance, linear.at(0, 0))) << what;
    }
  }
}

// Every pixel of a small frame: the trees' rays, by kind, sum to the frame's
// counts; each tree, traced again through the frame's structure, tests the
// boxes and triangles the frame's cost image gives that pixel; and its
// radiance is the pixel's.
TEST(RayTree, EveryPixelsTreeIsWhatTheFrameTraced) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  for (int sampled = 0; sampled < 2; ++sampled) {
    RenderSettings s;
    s.width = 32;
    s.height = 24;
    s.scheduler = "sequential";
    if (sampled) {
      s.spp = 2;
      s.light_samples = 1;
    }
    Image image;
    FloatImage linear;
    TraversalImage costs;
    const FrameStats frame = renderer.render(s, image, nullptr, &costs, &linear);
    RayCounts sum;
    for (int y = 0; y < s.height; ++y) {
      for (int x = 0; x < s.width; ++x) {
        const RayTree tree = renderer.trace_pixel(s, x, y);
        sum += tree.counts();
        TraversalCounters work;
        for (const TracedRay& r : tree.rays()) {
          if (!r.traced) continue;
          if (r.kind == RayKind::shadow)
            renderer.accelerator().occluded(r.ray, work);
          else
            renderer.accelerator().closest_hit(r.ray, work);
        }
        const size_t i = costs.index(x, y);
        ASSERT_EQ(work.boxes_tested, costs.boxes[i]) << "pixel " << x << "," << y;
        ASSERT_EQ(work.triangles_tested, costs.triangles[i]) << "pixel " << x << "," << y;
        ASSERT_TRUE(same_bits(tree.radiance, linear.at(x, y))) << "pixel " << x << "," << y;
      }
    }
    EXPECT_EQ(sum.primary, frame.rays.primary);
    EXPECT_EQ(sum.shadow, frame.rays.shadow);
    EXPECT_EQ(sum.secondary, frame.rays.secondary);
    EXPECT_GT(sum.secondary, 0u);
  }
}

TEST(RayTree, PixelOutsideTheImageIsAnInputErrorNamingTheFlag) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Renderer renderer(scene);
  RenderSettings s;
  s.width = 8;
  s.height = 6;
  for (const auto& [x, y] : {std::pair{8, 0}, {0, 6}, {-1, 0}, {0, -1}}) {
    try {
      renderer.trace_pixel(s, x, y);
      ADD_FAILURE() << x << "," << y << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--pixel"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tracer
