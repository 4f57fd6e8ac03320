#include "app/bench/stability_scenarios.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <utility>

#include "tracer/accel/binned_sah_builder.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/accel/sah_bvh.h"
#include "tracer/base/error.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/triangle_intersect.h"
#include "tracer/geometry/watertight_intersect.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/obj_loader.h"

namespace tracelab {

// The scenarios exercise the whole library; its names read better unqualified.
using namespace tracer;  // NOLINT(google-build-using-namespace)

namespace {

using Results = std::vector<StabilityResult>;

std::shared_ptr<const Scene> load(const std::string& path) {
  return std::make_shared<const Scene>(load_obj(path, [](const std::string&) {}));
}

std::string count_text(long count, long of, const char* what) {
  return std::to_string(count) + " of " + std::to_string(of) + " " + what;
}

RenderSettings small_frame(bool quick) {
  RenderSettings s;
  s.width = quick ? 40 : 96;
  s.height = quick ? 30 : 72;
  s.threads = 2;
  return s;
}

// Every exact preset's pair: the stages that promise sequential's image bit
// for bit. Embree, with its own triangle test, is measured in the bench.
std::vector<std::pair<std::string, std::string>> stage_pairs() {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const StagePreset& stage : stage_presets())
    if (find_accel(stage.accel)->exact) pairs.emplace_back(stage.accel, stage.scheduler);
  return pairs;
}

struct Frame {
  Image image;
  FloatImage linear;
};

Frame render_frame(std::shared_ptr<const Scene> scene, const RenderSettings& s) {
  Renderer renderer(std::move(scene));
  Frame f;
  renderer.render(s, f.image, nullptr, nullptr, &f.linear);
  return f;
}

long nan_pixels(const FloatImage& image) {
  long n = 0;
  for (const glm::vec3& p : image.rgb)
    n += (std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z)) ? 1 : 0;
  return n;
}

// Renders with every stage; counts the stages whose image differs from the
// first (sequential) one, and the NaN pixels any of them produced.
StabilityResult all_stages_agree(const std::string& scenario, const std::string& subject,
                                 std::shared_ptr<const Scene> scene, RenderSettings s) {
  long differing_stages = 0, nans = 0, stages = 0;
  Image reference;
  std::string first_failure;
  for (const auto& [accel, scheduler] : stage_pairs()) {
    s.accel = accel;
    s.scheduler = scheduler;
    const Frame f = render_frame(scene, s);
    nans += nan_pixels(f.linear);
    if (stages++ == 0) {
      reference = f.image;
    } else if (count_differing_pixels(f.image, reference) != 0) {
      ++differing_stages;
      if (first_failure.empty()) first_failure = ", first " + accel + "+" + scheduler;
    }
  }
  return {scenario,
          subject,
          "every stage",
          count_text(differing_stages, stages - 1, "stages differ from sequential") +
              first_failure + "; " + std::to_string(nans) + " NaN pixels",
          double(differing_stages + nans),
          "same image, no NaN",
          differing_stages == 0 && nans == 0};
}

// --- watertight --------------------------------------------------------------
// Rays aimed at every edge two triangles share, from outside the surface:
// each must hit one of the two. A ray that hits neither went through a crack.
Results watertight(const StabilityOptions& o) {
  Results results;
  std::vector<std::string> meshes = {o.bundled_scenes + "/tests/cube.obj",
                                     o.bundled_scenes + "/tests/sphere.obj"};
  if (!o.quick)
    for (const char* name : {"spot.obj", "stanford-bunny.obj"})
      if (std::filesystem::is_regular_file(o.shared_scenes + "/" + name))
        meshes.push_back(o.shared_scenes + "/" + name);
  for (const std::string& path : meshes) {
    const auto scene = load(path);
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edges;
    for (uint32_t id = 0; id < scene->triangle_count(); ++id)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = scene->triangles[id].vertex[k],
                       b = scene->triangles[id].vertex[(k + 1) % 3];
        edges[{std::min(a, b), std::max(a, b)}].push_back(id);
      }
    long rays = 0, mt_leaks = 0, wt_leaks = 0;
    std::vector<Ray> edge_rays;
    for (const auto& [edge, triangles] : edges) {
      if (triangles.size() != 2) continue;  // a border or a non-manifold edge: no crack to find
      const glm::vec3 p = scene->positions[edge.first], q = scene->positions[edge.second];
      glm::vec3 n[2];
      bool sliver = false;
      for (int i = 0; i < 2; ++i) {
        const uint32_t t = triangles[size_t(i)];
        const glm::vec3 v0 = scene->vertex(t, 0), e1 = scene->vertex(t, 1) - v0,
                        e2 = scene->vertex(t, 2) - v0;
        const glm::vec3 cross = glm::cross(e1, e2);
        const float longest =
            std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e2 - e1, e2 - e1)});
        // A (near) zero-area neighbour is a hole in the mesh, not a crack between triangles.
        sliver |= !(glm::length(cross) > 1e-6f * longest);
        n[i] = glm::normalize(cross);
      }
      if (sliver) continue;
      glm::vec3 normal = n[0] + (glm::dot(n[0], n[1]) < 0.0f ? -n[1] : n[1]);
      if (!(glm::length(normal) > 1e-3f)) continue;  // a knife edge: no outside to aim from
      normal = glm::normalize(normal);
      const float length = glm::length(q - p);
      const glm::vec3 along = (q - p) / length;
      for (float f : {0.25f, 0.5f, 0.75f})
        for (const glm::vec3& from : {normal, glm::normalize(normal + 0.5f * along)}) {
          // Grazing either face: no outside to aim from.
          if (std::fabs(glm::dot(from, n[0])) < 0.05f || std::fabs(glm::dot(from, n[1])) < 0.05f)
            continue;
          // Seen along the ray, the two triangles must lie on either side of
          // the edge; where the surface folds over itself both lie on one
          // side, and a ray just past the edge rightly misses both.
          float side[2];
          for (int i = 0; i < 2; ++i) {
            const TriangleIndices& tri = scene->triangles[triangles[size_t(i)]];
            uint32_t opposite = tri.vertex[0];
            for (uint32_t v : tri.vertex)
              if (v != edge.first && v != edge.second) opposite = v;
            side[i] = glm::dot(glm::cross(q - p, scene->positions[opposite] - p), from);
          }
          if (!(side[0] * side[1] < 0.0f)) continue;
          const glm::vec3 target = p + f * (q - p);
          Ray ray{target + from * length, -from * length};
          const ShearedRay sheared(ray);
          bool mt = false, wt = false;
          for (uint32_t t : triangles) {
            const glm::vec3 v0 = scene->vertex(t, 0), v1 = scene->vertex(t, 1),
                            v2 = scene->vertex(t, 2);
            TriangleHit hit;
            mt |= intersect_triangle(ray, v0, v1 - v0, v2 - v0, hit);
            wt |= intersect_triangle_watertight(sheared, v0, v1, v2, hit);
          }
          ++rays;
          edge_rays.push_back(ray);
          mt_leaks += mt ? 0 : 1;
          wt_leaks += wt ? 0 : 1;
        }
    }
    const std::string mesh = std::filesystem::path(path).filename().string();
    results.push_back({"watertight", mesh, "Moller-Trumbore",
                       count_text(mt_leaks, rays, "edge rays passed through"), double(mt_leaks),
                       "reported", true});
    results.push_back({"watertight", mesh, "watertight (Woop et al.)",
                       count_text(wt_leaks, rays, "edge rays passed through"), double(wt_leaks),
                       "0 leaks", wt_leaks == 0});
    // The same rays through every exact structure built with the watertight
    // test: the first hit must be the edge (t = 1) or nearer; a ray that
    // slipped through meets the far side of the closed mesh, or nothing.
    RenderSettings watertight_settings;
    watertight_settings.intersector = Intersector::watertight;
    for (const AccelKind& kind : accel_kinds()) {
      if (!kind.exact) continue;
      // The brute-force lists test every triangle per ray: the small meshes only.
      if (!kind.uses_tree_settings && scene->triangle_count() > 5000) continue;
      const auto structure = kind.build(*scene, watertight_settings);
      long leaks = 0;
      for (const Ray& ray : edge_rays) {
        TraversalCounters c;
        const Hit hit = structure->closest_hit(ray, c);
        leaks += hit.found() && hit.t <= 1.0001f ? 0 : 1;
      }
      results.push_back({"watertight", mesh, std::string("--intersector watertight, ") + kind.name,
                         count_text(leaks, rays, "edge rays passed through"), double(leaks),
                         "0 leaks", leaks == 0});
    }
  }
  return results;
}

// --- scale ---------------------------------------------------------------------
// The default scene shrunk and grown: the image should not change.
Results scale(const StabilityOptions& o) {
  Results results;
  const auto original = load(o.bundled_scenes + "/default.obj");
  for (OffsetMethod method : {OffsetMethod::epsilon, OffsetMethod::robust}) {
    RenderSettings s = small_frame(o.quick);
    s.offset = method;
    const Image unscaled = render_frame(original, s).image;
    for (float factor : {1e-4f, 1e4f}) {
      auto scaled = std::make_shared<Scene>(*original);
      for (glm::vec3& p : scaled->positions) p *= factor;
      const Image image = render_frame(scaled, s).image;
      const long differing = count_differing_pixels(image, unscaled);
      const long pixels = long(s.width) * s.height;
      char subject[32];
      std::snprintf(subject, sizeof subject, "x %g", double(factor));
      const double share = double(differing) / double(pixels);
      // Scaling rounds every coordinate differently; a pixel or two on an
      // edge may move. Acne or leaks change whole surfaces.
      results.push_back({"scale", subject, std::string(offset_method_name(method)) + " offset",
                         count_text(differing, pixels, "pixels differ from unscaled"), share,
                         method == OffsetMethod::robust ? "< 1% of pixels" : "reported",
                         method != OffsetMethod::robust || share < 0.01});
    }
  }
  return results;
}

// --- axis-rays ------------------------------------------------------------------
// Rays along the axes, with +0.0 and -0.0 components, starting exactly on the
// scene's bounding box faces: every structure must find flat's hits.
Results axis_rays(const StabilityOptions& o) {
  const auto scene = load(o.bundled_scenes + "/default.obj");
  const FlatTriangles flat(*scene);
  const Aabb box = scene->bounds();
  std::vector<Ray> rays;
  const float zero = 0.0f, minus_zero = -0.0f;
  const glm::vec3 directions[] = {
      {1, zero, zero}, {-1, minus_zero, zero},       {zero, 1, minus_zero}, {minus_zero, -1, zero},
      {zero, zero, 1}, {minus_zero, minus_zero, -1}, {1, 1, minus_zero},    {minus_zero, 1, 1}};
  const int n = o.quick ? 6 : 16;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const float a = float(i) / float(n), b = float(j) / float(n);
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          glm::vec3 origin;
          origin[axis] = side ? box.hi[axis] : box.lo[axis];  // exactly on the face
          origin[(axis + 1) % 3] = box.lo[(axis + 1) % 3] + a * (box.hi - box.lo)[(axis + 1) % 3];
          origin[(axis + 2) % 3] = box.lo[(axis + 2) % 3] + b * (box.hi - box.lo)[(axis + 2) % 3];
          for (const glm::vec3& d : directions) rays.push_back({origin, d});
        }
    }
  Results results;
  for (const AccelKind& kind : accel_kinds()) {
    const auto structure = kind.build(*scene, RenderSettings{});
    long disagree = 0, nan = 0, hits = 0;
    for (const Ray& ray : rays) {
      TraversalCounters c;
      const Hit want = flat.closest_hit(ray, c);
      const Hit got = structure->closest_hit(ray, c);
      nan += std::isnan(got.t) ? 1 : 0;
      hits += got.found() ? 1 : 0;
      if (got.triangle != want.triangle || (want.found() && got.t != want.t)) ++disagree;
      Ray shadow = ray;
      shadow.t_max = want.found() ? want.t * 0.5f : 1e30f;
      if (structure->occluded(shadow, c) != flat.occluded(shadow, c)) ++disagree;
    }
    // A non-exact kernel may round a hit differently; it must still not
    // produce NaN, and its differences are reported.
    results.push_back({"axis-rays", "default.obj", kind.name,
                       count_text(disagree, long(rays.size()) * 2, "answers differ from flat") +
                           ", " + std::to_string(hits) + " hits, " + std::to_string(nan) + " NaN",
                       double(disagree + nan), kind.exact ? "0 differ, no NaN" : "no NaN",
                       (disagree == 0 || !kind.exact) && nan == 0});
  }
  return results;
}

// --- degenerate -----------------------------------------------------------------
Results degenerate(const StabilityOptions& o) {
  auto scene = std::make_shared<Scene>(*load(o.bundled_scenes + "/default.obj"));
  const glm::vec3 c = scene->bounds().center();
  const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 d) {
    const uint32_t first = uint32_t(scene->positions.size());
    scene->positions.insert(scene->positions.end(), {a, b, d});
    scene->triangles.push_back(
        {{first, first + 1, first + 2}, {kNoNormal, kNoNormal, kNoNormal}, 0, 0});
    scene->shapes[0].triangles.push_back(uint32_t(scene->triangles.size() - 1));
  };
  for (int i = 0; i < 50; ++i) {
    const glm::vec3 p = c + glm::vec3(0.01f * float(i), 0.02f * float(i % 7), 0.0f);
    add(p, p, p);                                                       // a point
    add(p, p + glm::vec3(0.1f, 0, 0), p + glm::vec3(0.2f, 0, 0));       // collinear
    add(p, p + glm::vec3(0.3f, 0, 0), p + glm::vec3(0.15f, 1e-7f, 0));  // a sliver
  }
  Results results;
  results.push_back(all_stages_agree("degenerate", "default.obj + 150 degenerate triangles", scene,
                                     small_frame(o.quick)));
  return results;
}

// --- coplanar -------------------------------------------------------------------
// Two copies of a quad in one plane, red first: every stage must show red.
Results coplanar(const StabilityOptions& o) {
  const std::vector<glm::vec3> quad = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0},
                                       {-1, -1, 0}, {1, 1, 0},  {-1, 1, 0}};
  std::vector<glm::vec3> corners = quad;
  corners.insert(corners.end(), quad.begin(), quad.end());
  auto scene = std::make_shared<Scene>(make_triangle_scene(corners, "two coplanar quads"));
  Material red = default_material(), green = default_material();
  red.diffuse = {1, 0, 0};
  green.diffuse = {0, 1, 0};
  scene->materials = {red, green};
  for (size_t t = 2; t < 4; ++t) scene->triangles[t].material = 1;
  RenderSettings s = small_frame(o.quick);
  Results results;
  results.push_back(all_stages_agree("coplanar", "2 x 2 overlapping triangles", scene, s));
  long green_pixels = 0;
  for (int threads : {1, 3, 7}) {
    s.threads = threads;
    for (const auto& [accel, scheduler] : stage_pairs()) {
      s.accel = accel;
      s.scheduler = scheduler;
      const Image image = render_frame(scene, s).image;
      for (size_t i = 0; i < image.rgba.size(); i += 4)
        green_pixels += image.rgba[i + 1] > 0 ? 1 : 0;
    }
  }
  results.push_back({"coplanar", "2 x 2 overlapping triangles", "every stage, 1/3/7 threads",
                     std::to_string(green_pixels) + " pixels show the higher id",
                     double(green_pixels), "the lower id everywhere", green_pixels == 0});
  return results;
}

// --- octree-pathological --------------------------------------------------------
Results octree_pathological(const StabilityOptions& o) {
  std::vector<std::pair<std::string, std::shared_ptr<const Scene>>> cases;
  {
    std::vector<glm::vec3> fan;
    const int n = o.quick ? 2000 : 10000;
    for (int i = 0; i < n; ++i) {
      const float a = 6.2831853f * float(i) / float(n), b = 6.2831853f * float(i + 1) / float(n);
      fan.insert(fan.end(),
                 {{0, 0, 0}, {std::cos(a), std::sin(a), 0.1f}, {std::cos(b), std::sin(b), 0.1f}});
    }
    cases.emplace_back(std::to_string(n) + " triangles sharing a vertex",
                       std::make_shared<Scene>(make_triangle_scene(fan, "fan")));
  }
  {
    std::vector<glm::vec3> mix = {{-1e4f, -1e4f, 0}, {1e4f, -1e4f, 0}, {0, 1e4f, 0}};
    for (int i = 0; i < 2000; ++i) {
      const glm::vec3 p(float(i % 50) * 0.1f, float(i / 50) * 0.1f, 1.0f);
      mix.insert(mix.end(), {p, p + glm::vec3(0.05f, 0, 0), p + glm::vec3(0, 0.05f, 0)});
    }
    cases.emplace_back("one huge triangle among 2000 tiny ones",
                       std::make_shared<Scene>(make_triangle_scene(mix, "huge and tiny")));
  }
  {
    auto stadium = std::make_shared<Scene>(*load(o.bundled_scenes + "/tests/sphere.obj"));
    const Scene cube = *load(o.bundled_scenes + "/tests/cube.obj");
    const uint32_t base = uint32_t(stadium->positions.size());
    for (const glm::vec3& p : cube.positions) stadium->positions.push_back(p * 1e4f);
    for (TriangleIndices t : cube.triangles) {
      for (uint32_t& v : t.vertex) v += base;
      for (uint32_t& n : t.normal) n = kNoNormal;
      t.material = 0;
      t.shape = 0;
      stadium->triangles.push_back(t);
      stadium->shapes[0].triangles.push_back(uint32_t(stadium->triangles.size() - 1));
    }
    cases.emplace_back("sphere in a box 10^4 times its size", stadium);
  }
  Results results;
  for (const auto& [name, scene] : cases) {
    const size_t n = scene->triangle_count();
    RenderSettings s = small_frame(true);
    s.accel = "flat";
    const Image brute = render_frame(scene, s).image;
    // Before the octree's size budget, 2,000 fan triangles built 1.4 M
    // nodes (305 KB a triangle) in 15 s at depth 16, and 10,000 passed 7 GB.
    const std::vector<int> depths =
        o.quick ? std::vector<int>{0, 4, 16, -1} : std::vector<int>{0, 4, 8, 16, -1};
    for (int depth : depths) {
      OctreeSettings octree;
      octree.bvh_depth = depth;
      const auto start = std::chrono::steady_clock::now();
      const OctreeBvh tree(*scene, octree);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      const AccelStats a = tree.stats();
      s.accel = "octree";
      s.bvh_depth = depth;
      const long differing = count_differing_pixels(render_frame(scene, s).image, brute);
      // The image, and a size bounded by the triangles whatever the depth.
      const bool bounded = a.nodes + a.triangle_references <= kOctreeBudgetPerTriangle * (n + 1);
      char measured[160];
      std::snprintf(measured, sizeof measured,
                    "%zu nodes, %.0f B/triangle, %.1f ms%s, %ld pixels differ from flat", a.nodes,
                    double(a.bytes) / double(n), ms, bounded ? "" : " (OVER BUDGET)", differing);
      results.push_back(
          {"octree-pathological", name,
           "octree depth " +
               (depth < 0 ? "auto (" + std::to_string(a.depth_limit) + ")" : std::to_string(depth)),
           measured, double(differing),
           "same image as flat; nodes + references <= " + std::to_string(kOctreeBudgetPerTriangle) +
               " a triangle",
           differing == 0 && bounded});
    }
  }
  return results;
}

// --- threads --------------------------------------------------------------------
Results threads(const StabilityOptions& o) {
  const auto scene = load(o.bundled_scenes + "/default.obj");
  Results results;
  RenderSettings s = small_frame(true);
  s.accel = "nested";
  s.scheduler = "sequential";
  const Image reference = render_frame(scene, s).image;
  for (const SchedulerKind& kind : scheduler_kinds()) {
    if (!kind.uses_threads) continue;
    for (int n : {1, 2, 3, 64, 256}) {
      s.accel = "flat";
      s.scheduler = kind.name;
      s.threads = n;
      const long differing = count_differing_pixels(render_frame(scene, s).image, reference);
      results.push_back({"threads", std::to_string(n) + " threads", kind.name,
                         std::to_string(differing) + " pixels differ", double(differing),
                         "same image", differing == 0});
    }
  }
  // More threads than rows, and the report's one thread per row at 4000 rows.
  RenderSettings tall = s;
  tall.width = 4;
  tall.height = o.quick ? 1000 : 4000;
  tall.accel = "nested";
  tall.scheduler = "sequential";
  const Image tall_reference = render_frame(scene, tall).image;
  for (const auto& [scheduler, n] :
       std::vector<std::pair<std::string, int>>{{"row-threads", 0}, {"queue", 1024}}) {
    tall.scheduler = scheduler;
    tall.threads = n;
    std::string what;
    bool pass = true;
    double value = 0.0;
    try {
      const long differing =
          count_differing_pixels(render_frame(scene, tall).image, tall_reference);
      what = std::to_string(differing) + " pixels differ";
      value = double(differing);
      pass = differing == 0;
    } catch (const RenderError& e) {
      what = std::string("clear error: ") + e.what();  // the system refused a thread: allowed
    }
    results.push_back(
        {"threads",
         std::to_string(tall.height) + " rows" + (n ? ", " + std::to_string(n) + " threads" : ""),
         scheduler, what, value, "same image or a clear error", pass});
  }
  return results;
}

// --- parallel-build ---------------------------------------------------------------
// How many of `repeats` parallel builds differ from the sequential tree.
template <typename Tree, typename Settings>
int differing_parallel_builds(const Scene& scene, Settings settings, int repeats) {
  const Tree sequential(scene, settings);
  settings.build = BuildMode::parallel;
  int different = 0;
  for (int i = 0; i < repeats; ++i)
    different += Tree(scene, settings).same_tree(sequential) ? 0 : 1;
  return different;
}

Results parallel_build(const StabilityOptions& o) {
  const auto scene = load(o.bundled_scenes + "/default.obj");
  const int repeats = o.quick ? 20 : 1000;
  Results results;
  for (const auto& [method, different] :
       {std::pair<const char*, int>{
            "octree, parallel build",
            differing_parallel_builds<OctreeBvh>(*scene, OctreeSettings{}, repeats)},
        std::pair<const char*, int>{
            "sah, parallel build",
            differing_parallel_builds<SahBvh>(*scene, BinnedSahBuilder::Config{}, repeats)}})
    results.push_back({"parallel-build", "default.obj", method,
                       count_text(different, repeats, "parallel builds differ from sequential"),
                       double(different), "0 differ", different == 0});
  return results;
}

// --- empty-and-tiny ---------------------------------------------------------------
Results empty_and_tiny(const StabilityOptions& o) {
  Results results;
  results.push_back(all_stages_agree(
      "empty-and-tiny", "empty scene",
      std::make_shared<const Scene>(make_triangle_scene({}, "empty scene")), small_frame(true)));
  results.push_back(all_stages_agree("empty-and-tiny", "one triangle",
                                     load(o.bundled_scenes + "/tests/one_triangle.obj"),
                                     small_frame(true)));
  const auto cube = load(o.bundled_scenes + "/tests/cube.obj");
  RenderSettings inside = small_frame(true);
  inside.camera = CameraSettings{
      cube->bounds().center(), cube->bounds().center() + glm::vec3(0, 0, -1), {0, 1, 0}, 90.0f};
  results.push_back(all_stages_agree("empty-and-tiny", "camera inside the cube", cube, inside));
  {  // every primary ray from inside a closed mesh hits it
    const FlatTriangles flat(*cube);
    const Camera camera(*inside.camera, inside.width, inside.height);
    long misses = 0;
    for (int y = 0; y < inside.height; ++y)
      for (int x = 0; x < inside.width; ++x) {
        TraversalCounters c;
        misses += flat.closest_hit(camera.primary_ray(x, y), c).found() ? 0 : 1;
      }
    results.push_back({"empty-and-tiny", "camera inside the cube", "primary rays",
                       std::to_string(misses) + " rays escaped", double(misses), "0 escape",
                       misses == 0});
  }
  RenderSettings away = small_frame(true);
  away.camera = CameraSettings{cube->bounds().center() + glm::vec3(0, 0, 5),
                               cube->bounds().center() + glm::vec3(0, 0, 10),
                               {0, 1, 0},
                               45.0f};
  const Image black = render_frame(cube, away).image;
  long lit = 0;
  for (size_t i = 0; i < black.rgba.size(); i += 4)
    lit += (black.rgba[i] | black.rgba[i + 1] | black.rgba[i + 2]) ? 1 : 0;
  results.push_back({"empty-and-tiny", "camera looking away", "octree",
                     std::to_string(lit) + " lit pixels", double(lit), "all black", lit == 0});
  return results;
}

const std::vector<std::pair<std::string, std::function<Results(const StabilityOptions&)>>>&
table() {
  static const std::vector<std::pair<std::string, std::function<Results(const StabilityOptions&)>>>
      scenarios = {{"watertight", watertight},
                   {"scale", scale},
                   {"axis-rays", axis_rays},
                   {"degenerate", degenerate},
                   {"coplanar", coplanar},
                   {"octree-pathological", octree_pathological},
                   {"threads", threads},
                   {"parallel-build", parallel_build},
                   {"empty-and-tiny", empty_and_tiny}};
  return scenarios;
}

}  // namespace

const std::vector<std::string>& stability_scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, run] : table()) n.push_back(name);
    return n;
  }();
  return names;
}

std::vector<StabilityResult> run_stability_scenario(const std::string& name,
                                                    const StabilityOptions& options) {
  for (const auto& [scenario, run] : table())
    if (scenario == name) return run(options);
  return {};
}

std::vector<StabilityResult> run_stability_scenarios(const StabilityOptions& options) {
  std::vector<StabilityResult> all;
  for (const auto& [scenario, run] : table()) {
    std::fprintf(stderr, "stability: %s...\n", scenario.c_str());
    Results r = run(options);
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

}  // namespace tracelab
