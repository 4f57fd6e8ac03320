// Every stage, and every (structure, scheduler) pair of the tables, must give
// the image `nested` + `sequential` gives, bit for bit, whatever the thread
// count, octree depth or build mode (STYLE.md points 5 and 7). Below that, the
// structures must agree ray by ray: same triangle, t, u and v, same occlusion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/accel/nested_shapes.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/accel/sah_bvh.h"
#include "tracer/accel/wide_bvh.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

constexpr int kThreadCounts[] = {1, 2, 3, 7};
constexpr int kBvhDepths[] = {0, 1, 4, -1};  // -1: auto_octree_depth()
constexpr BuildMode kBuildModes[] = {BuildMode::sequential, BuildMode::parallel};

// A frame to render with every stage: the scene and what all stages share.
struct ParityScene {
  std::string path;
  RenderSettings settings;             // size, camera, lights; the stage fields are set per run
  std::string replay_flags;            // the camera and lights again, as `tracelab render` flags
  std::shared_ptr<const Scene> scene;  // built in code; when unset, loaded from path
};

ParityScene bundled(const std::string& relative) {
  ParityScene parity{tests::scene_path(relative), {}, "", nullptr};
  parity.settings.width = 48;
  parity.settings.height = 36;
  parity.settings.bounces = 5;
  return parity;
}

// Every preset's pair first, then every other pair the two tables allow.
std::vector<std::pair<std::string, std::string>> pairs_to_check() {
  std::vector<std::pair<std::string, std::string>> pairs;
  const auto add = [&](const std::string& accel, const std::string& scheduler) {
    const std::pair<std::string, std::string> pair{accel, scheduler};
    if (std::find(pairs.begin(), pairs.end(), pair) == pairs.end()) pairs.push_back(pair);
  };
  // A structure that is not exact (Embree) has its own agreement test instead.
  const auto exact = [](const char* name) { return find_accel(name)->exact; };
  for (const StagePreset& stage : stage_presets())
    if (exact(stage.accel)) add(stage.accel, stage.scheduler);
  for (const AccelKind& accel : accel_kinds())
    for (const SchedulerKind& scheduler : scheduler_kinds())
      if (accel.exact) add(accel.name, scheduler.name);
  return pairs;
}

// The command that renders the failing frame on its own.
std::string replay_command(const ParityScene& parity, const RenderSettings& s) {
  std::ostringstream out;
  const StagePreset* stage = stage_of(s);
  out << "stage " << (stage ? stage->name : "custom") << "; replay: tracelab render " << parity.path
      << " --width " << s.width << " --height " << s.height << " --bounces " << s.bounces
      << parity.replay_flags << " --accel " << s.accel << " --scheduler " << s.scheduler;
  if (s.spp != 1) out << " --spp " << s.spp;
  if (s.light_samples != 0) out << " --light-samples " << s.light_samples;
  if (s.offset != OffsetMethod::epsilon) out << " --offset " << offset_method_name(s.offset);
  if (s.intersector != Intersector::moller_trumbore)
    out << " --intersector " << intersector_name(s.intersector);
  if (s.seed != 0) out << " --seed " << s.seed;
  if (find_scheduler(s.scheduler)->uses_threads) out << " --threads " << s.threads;
  if (find_accel(s.accel)->uses_tree_settings) {
    if (s.bvh_depth >= 0) out << " --bvh-depth " << s.bvh_depth;
    out << " --build " << build_mode_name(s.build);
  }
  return out.str();
}

std::string first_difference(const Image& image, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height)
    return "size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           ", reference " + std::to_string(reference.width) + "x" +
           std::to_string(reference.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* a = image.pixel(x, y);
      const uint8_t* b = reference.pixel(x, y);
      if (std::equal(a, a + 4, b)) continue;
      std::ostringstream out;
      out << "first differing pixel (" << x << ", " << y << "): rgba " << int(a[0]) << " "
          << int(a[1]) << " " << int(a[2]) << " " << int(a[3]) << ", reference " << int(b[0]) << " "
          << int(b[1]) << " " << int(b[2]) << " " << int(b[3]);
      return out.str();
    }
  return "no differing pixel";
}

// Renders the reference once, then every structure setting with one Renderer
// (so the scheduler changes reuse the structure); returns the reference.
Image expect_every_stage_matches_reference(const ParityScene& parity) {
  const std::shared_ptr<const Scene> scene =
      parity.scene ? parity.scene : tests::load_scene(parity.path);
  RenderSettings reference_settings = parity.settings;
  reference_settings.accel = "nested";
  reference_settings.scheduler = "sequential";
  const Image reference = tests::render_image(scene, reference_settings);

  const auto pairs = pairs_to_check();
  std::vector<std::string> accelerations;
  for (const auto& [accel, scheduler] : pairs)
    if (std::find(accelerations.begin(), accelerations.end(), accel) == accelerations.end())
      accelerations.push_back(accel);

  for (const std::string& acceleration_name : accelerations) {
    const AccelKind* accel = find_accel(acceleration_name);
    EXPECT_NE(accel, nullptr) << acceleration_name;
    if (!accel) continue;
    std::vector<std::pair<int, BuildMode>> tree_settings{{-1, BuildMode::sequential}};
    if (accel->uses_tree_settings) {
      tree_settings.clear();
      for (int depth : kBvhDepths)
        for (BuildMode build : kBuildModes) tree_settings.emplace_back(depth, build);
    }
    for (const auto& [depth, build] : tree_settings) {
      Renderer renderer(scene);
      for (const auto& [pair_acceleration, scheduler_name] : pairs) {
        if (pair_acceleration != acceleration_name) continue;
        const SchedulerKind* scheduler = find_scheduler(scheduler_name);
        EXPECT_NE(scheduler, nullptr) << scheduler_name;
        if (!scheduler) continue;
        std::vector<int> thread_counts{1};
        if (scheduler->uses_threads)
          thread_counts.assign(std::begin(kThreadCounts), std::end(kThreadCounts));
        for (int threads : thread_counts) {
          RenderSettings s = parity.settings;
          s.accel = acceleration_name;
          s.scheduler = scheduler_name;
          s.threads = threads;
          s.bvh_depth = depth;
          s.build = build;
          SCOPED_TRACE(replay_command(parity, s));
          Image image;
          renderer.render(s, image);
          EXPECT_EQ(count_differing_pixels(image, reference), 0)
              << first_difference(image, reference);
        }
      }
    }
  }
  return reference;
}

TEST(StageParity, DefaultScene) {
  const Image reference = expect_every_stage_matches_reference(bundled("default.obj"));
  EXPECT_GT(tests::count_lit_pixels(reference), 48 * 36 / 2) << "the scene should fill the frame";
}

// Samples per pixel and area lights draw random numbers: they come from
// (seed, pixel, sample, dimension), so every stage and thread count still
// gives the same image.
TEST(StageParity, DefaultSceneWithSamplesAndAreaLights) {
  ParityScene parity = bundled("default.obj");
  parity.settings.spp = 2;
  parity.settings.light_samples = 1;
  parity.settings.offset = OffsetMethod::robust;
  parity.settings.seed = 7;
  const Image reference = expect_every_stage_matches_reference(parity);
  RenderSettings centre = parity.settings;
  centre.spp = 1;
  centre.light_samples = 0;
  EXPECT_GT(count_differing_pixels(reference,
                                   tests::render_image(tests::load_scene(parity.path), centre)),
            48 * 36 / 4)
      << "samples and area lights should change the picture";
}

// The watertight test in every structure: the stages still agree bit for bit
// (one test, one set of corners, the same tie rule).
TEST(StageParity, DefaultSceneWatertight) {
  ParityScene parity = bundled("default.obj");
  parity.settings.intersector = Intersector::watertight;
  const Image reference = expect_every_stage_matches_reference(parity);
  EXPECT_GT(tests::count_lit_pixels(reference), 48 * 36 / 2);
}

TEST(StageParity, SphereWatertightWithSamples) {
  ParityScene parity = bundled("tests/sphere.obj");
  parity.settings.intersector = Intersector::watertight;
  parity.settings.spp = 2;
  parity.settings.offset = OffsetMethod::robust;
  const Image reference = expect_every_stage_matches_reference(parity);
  EXPECT_GT(tests::count_lit_pixels(reference), 0);
}

TEST(StageParity, Cube) {
  const Image reference = expect_every_stage_matches_reference(bundled("tests/cube.obj"));
  EXPECT_GT(tests::count_lit_pixels(reference), 0);
}

TEST(StageParity, Sphere) {
  const Image reference = expect_every_stage_matches_reference(bundled("tests/sphere.obj"));
  EXPECT_GT(tests::count_lit_pixels(reference), 0);
}

TEST(StageParity, OneTriangle) {
  const Image reference = expect_every_stage_matches_reference(bundled("tests/one_triangle.obj"));
  EXPECT_GT(tests::count_lit_pixels(reference), 0);
}

// A scene with no triangle (built in code: the loader refuses such a file).
TEST(StageParity, EmptySceneRendersBlack) {
  ParityScene empty = bundled("default.obj");
  empty.path = "(empty scene)";
  empty.scene = std::make_shared<const Scene>(make_triangle_scene({}, "empty scene"));
  const Image reference = expect_every_stage_matches_reference(empty);
  ASSERT_EQ(reference.width, 48);
  ASSERT_EQ(reference.height, 36);
  EXPECT_EQ(tests::count_lit_pixels(reference), 0);
  for (size_t i = 3; i < reference.rgba.size(); i += 4) ASSERT_EQ(reference.rgba[i], 255) << i;
}

TEST(StageParity, CornellBoxWater) {
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP() << tests::shared_scene_path("CornellBox-Water.obj")
                 << " not found: the shared scenes are optional";
  ParityScene parity{tests::shared_scene_path("CornellBox-Water.obj"), {}, "", nullptr};
  parity.settings.width = 40;
  parity.settings.height = 30;
  parity.settings.bounces = 5;
  parity.settings.camera =
      CameraSettings{{0.0f, 0.8f, 2.9f}, {0.0f, 0.8f, 0.0f}, {0.0f, 1.0f, 0.0f}, 45.0f};
  parity.settings.lights = {PointLight{{0.0f, 1.5f, 0.0f}, 1.0f}};
  parity.replay_flags = " --eye 0,0.8,2.9 --target 0,0.8,0 --up 0,1,0 --fov 45 --light 0,1.5,0";
  const Image reference = expect_every_stage_matches_reference(parity);
  EXPECT_GT(tests::count_lit_pixels(reference), 40 * 30 / 2);
}

// --- ray by ray ------------------------------------------------------------------

std::string describe(const Ray& ray) {
  std::ostringstream out;
  out << std::hexfloat << "ray origin (" << ray.origin.x << ", " << ray.origin.y << ", "
      << ray.origin.z << ") direction (" << ray.direction.x << ", " << ray.direction.y << ", "
      << ray.direction.z << ") t_min " << ray.t_min << " t_max " << ray.t_max;
  return out.str();
}

std::string describe(const Hit& hit) {
  std::ostringstream out;
  out << std::hexfloat << "triangle " << hit.triangle << " t " << hit.t << " u " << hit.u << " v "
      << hit.v;
  return out.str();
}

// Camera rays over a width x height frame, rays from the centre in every direction (the six
// axis directions with +0.0 and -0.0 components among them), and rays that
// start on a surface: continuing through the hit point, and towards a light.
std::vector<Ray> rays_for(const Scene& scene, const Accel& reference, int width, int height) {
  std::vector<Ray> rays;
  const Aabb bounds = scene.bounds();
  const Camera camera(frame_bounds(bounds, 45.0f, float(width) / float(height)), width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.push_back(camera.primary_ray(x, y));

  const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
  for (float zero : {0.0f, -0.0f})
    for (int axis = 0; axis < 3; ++axis)
      for (float sign : {1.0f, -1.0f}) {
        glm::vec3 direction(zero);
        direction[axis] = sign;
        rays.push_back({centre, direction, 0.0f, kInfinity});
      }
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 24; ++j) {
      const float theta = 3.14159265f * (float(i) + 0.5f) / 12.0f;
      const float phi = 2.0f * 3.14159265f * float(j) / 24.0f;
      const glm::vec3 direction(std::sin(theta) * std::cos(phi), std::cos(theta),
                                std::sin(theta) * std::sin(phi));
      rays.push_back({centre, direction, 0.0f, kInfinity});
    }

  const glm::vec3 light =
      default_light(automatic_view(scene), frame_bounds(bounds, 45.0f, 1.0f)).position;
  const size_t camera_rays = size_t(width * height);
  for (size_t i = 0; i < camera_rays; ++i) {
    TraversalCounters counters;
    const Ray& ray = rays[i];
    const Hit hit = reference.closest_hit(ray, counters);
    if (!hit.found()) continue;
    const glm::vec3 point = ray.origin + hit.t * ray.direction;
    rays.push_back({point, ray.direction, 0.0f, kInfinity});  // re-intersection at t ~ 0
    rays.push_back({point, light - point, 0.0f, 1.0f});       // a shadow ray without offset
  }
  return rays;
}

struct NamedStructure {
  std::string name;
  std::unique_ptr<Accel> structure;
};

std::vector<NamedStructure> structures_under_test(const Scene& scene) {
  std::vector<NamedStructure> structures;
  structures.push_back({"nested", std::make_unique<NestedShapes>(scene)});
  for (int leaf : {1, 8})
    for (int depth : {0, 1, 4, 8, -1}) {
      OctreeSettings settings;
      settings.bvh_depth = depth;
      settings.max_leaf_triangles = leaf;
      structures.push_back(
          {"octree depth " + std::to_string(depth) + " leaf " + std::to_string(leaf),
           std::make_unique<OctreeBvh>(scene, settings)});
    }
  for (int leaf : {1, 8})
    for (int depth : {0, 1, 4, -1})
      for (BuildMode build : kBuildModes) {
        BinnedSahBuilder::Config config;
        config.bvh_depth = depth;
        config.max_leaf_triangles = leaf;
        config.build = build;
        structures.push_back({"sah depth " + std::to_string(depth) + " leaf " +
                                  std::to_string(leaf) + " " + build_mode_name(build),
                              std::make_unique<SahBvh>(scene, config)});
        structures.push_back({"wide4 depth " + std::to_string(depth) + " leaf " +
                                  std::to_string(leaf) + " " + build_mode_name(build),
                              std::make_unique<WideBvh<4>>(scene, config)});
        structures.push_back({"wide8 depth " + std::to_string(depth) + " leaf " +
                                  std::to_string(leaf) + " " + build_mode_name(build),
                              std::make_unique<WideBvh<8>>(scene, config)});
      }
  return structures;
}

const char* const kBundledScenes[] = {"default.obj", "tests/cube.obj", "tests/sphere.obj",
                                      "tests/one_triangle.obj"};

// Counts the rays where a structure's closest hit differs from the flat list's
// in any bit; prints the first few with what to replay.
void expect_closest_hits_identical(const std::string& path, int width = 40, int height = 30) {
  SCOPED_TRACE(path);
  const std::shared_ptr<const Scene> scene = tests::load_scene(path);
  const FlatTriangles flat(*scene);
  const std::vector<Ray> rays = rays_for(*scene, flat, width, height);
  for (const NamedStructure& s : structures_under_test(*scene)) {
    int mismatches = 0;
    for (const Ray& ray : rays) {
      TraversalCounters counters;
      const Hit expected = flat.closest_hit(ray, counters);
      const Hit got = s.structure->closest_hit(ray, counters);
      if (same_bits(got, expected)) continue;
      if (++mismatches <= 5)
        ADD_FAILURE() << s.name << ": " << describe(got) << ", flat: " << describe(expected) << "; "
                      << describe(ray);
    }
    EXPECT_EQ(mismatches, 0) << s.name << " differs from flat on " << mismatches << " of "
                             << rays.size() << " rays";
    if (!s.structure->traces_packets()) continue;
    // The packet kernel, on packets of 8 consecutive rays (and a short last one).
    int packet_mismatches = 0;
    for (size_t first = 0; first < rays.size(); first += RayPacket::kSize) {
      RayPacket packet;
      packet.count = int(std::min<size_t>(RayPacket::kSize, rays.size() - first));
      std::copy(rays.begin() + long(first), rays.begin() + long(first) + packet.count, packet.rays);
      Hit hits[RayPacket::kSize];
      TraversalCounters counters;
      s.structure->closest_hit_packet(packet, hits, counters);
      for (int i = 0; i < packet.count; ++i) {
        const Hit expected = flat.closest_hit(packet.rays[i], counters);
        if (same_bits(hits[i], expected)) continue;
        if (++packet_mismatches <= 5)
          ADD_FAILURE() << s.name << " packet lane " << i << ": " << describe(hits[i])
                        << ", flat: " << describe(expected) << "; " << describe(packet.rays[i]);
      }
    }
    EXPECT_EQ(packet_mismatches, 0) << s.name << " packets differ from flat on "
                                    << packet_mismatches << " of " << rays.size() << " rays";
  }
}

// occluded(ray) must be exactly "the closest hit is nearer than t_max", for
// t_max before, at (exclusive), just after and far beyond the closest hit.
void expect_occlusion_agrees(const std::string& path, int width = 40, int height = 30) {
  SCOPED_TRACE(path);
  const std::shared_ptr<const Scene> scene = tests::load_scene(path);
  const FlatTriangles flat(*scene);
  std::vector<NamedStructure> structures = structures_under_test(*scene);
  structures.push_back({"flat", std::make_unique<FlatTriangles>(*scene)});
  std::vector<std::pair<Ray, bool>> answers;  // every ray tested, and whether it is occluded
  for (const Ray& base : rays_for(*scene, flat, width, height)) {
    TraversalCounters counters;
    const Hit hit =
        flat.closest_hit({base.origin, base.direction, base.t_min, kInfinity}, counters);
    std::vector<float> limits{base.t_max, kInfinity, 1.0f};
    if (hit.found())
      limits.insert(limits.end(), {0.5f * hit.t, hit.t, std::nextafter(hit.t, kInfinity)});
    for (float t_max : limits) {
      const Ray ray{base.origin, base.direction, base.t_min, t_max};
      const bool expected = hit.t < t_max;
      answers.emplace_back(ray, expected);
      for (const NamedStructure& s : structures)
        ASSERT_EQ(s.structure->occluded(ray, counters), expected)
            << s.name << "; closest " << describe(hit) << "; " << describe(ray);
    }
  }
  // occluded_packet, on packets of 8 consecutive rays (each with its own
  // t_max, and a short last packet), lane for lane the same answers.
  for (const NamedStructure& s : structures) {
    for (size_t first = 0; first < answers.size(); first += RayPacket::kSize) {
      RayPacket packet;
      for (; packet.count < RayPacket::kSize && first + size_t(packet.count) < answers.size();
           ++packet.count)
        packet.rays[packet.count] = answers[first + size_t(packet.count)].first;
      TraversalCounters counters;
      const uint32_t occluded = s.structure->occluded_packet(packet, counters);
      ASSERT_EQ(occluded >> packet.count, 0u) << s.name << ": bits past the packet's rays";
      for (int i = 0; i < packet.count; ++i)
        ASSERT_EQ(bool(occluded >> i & 1u), answers[first + size_t(i)].second)
            << s.name << " packet lane " << i << "; " << describe(packet.rays[i]);
    }
  }
}

TEST(StageParity, ClosestHitBitIdentical) {
  for (const char* relative : kBundledScenes)
    expect_closest_hits_identical(tests::scene_path(relative));
}

TEST(StageParity, OccludedAgrees) {
  for (const char* relative : kBundledScenes) expect_occlusion_agrees(tests::scene_path(relative));
}

TEST(StageParity, CornellBoxWaterHitsAgree) {
  if (!tests::shared_scene_exists("CornellBox-Water.obj"))
    GTEST_SKIP() << tests::shared_scene_path("CornellBox-Water.obj")
                 << " not found: the shared scenes are optional";
  // Fewer camera rays: 7088 triangles make the brute-force structures slow.
  expect_closest_hits_identical(tests::shared_scene_path("CornellBox-Water.obj"), 24, 18);
  expect_occlusion_agrees(tests::shared_scene_path("CornellBox-Water.obj"), 24, 18);
}

}  // namespace
}  // namespace tracer
