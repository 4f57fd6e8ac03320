// BM_ClosestHit/<structure>/<scene> and BM_Occluded/<structure>/<scene>: every
// row of tracer::accel_kinds() on a fixed set of primary camera rays.
// BM_Frame/<structure>+<scheduler>/<scene>/threads:N: whole Whitted frames
// through tracer::Renderer, for the pooled schedulers side by side on the
// octree, the SAH BVH, the wide BVH and Embree (when built); each image must first equal the one
// the same structure gives with the sequential scheduler. Items are rays. Before any time is taken,
// each structure's answers on those rays must equal the flat structure's bit for bit (tinybvh's
// rule, STYLE.md point 5); otherwise the benchmark reports an error instead of a time.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/benchmark_scenes.h"
#include "tracer/accel/accel.h"
#include "tracer/accel/flat_triangles.h"
#include "tracer/geometry/camera.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab::bench {
namespace {

struct TraversalScene {
  SceneFile file;
  std::optional<tracer::CameraSettings> camera;  // unset: frame the bounds, as the CLI does
};

std::vector<TraversalScene> traversal_scenes() {
  tracer::CameraSettings report_view;  // the report's view of the water box
  report_view.eye = {0.0f, 0.8f, 2.9f};
  report_view.target = {0.0f, 0.8f, 0.0f};
  report_view.up = {0.0f, 1.0f, 0.0f};
  report_view.vertical_fov_degrees = 45.0f;
  return {{bundled_scene("default"), std::nullopt},
          {shared_scene("CornellBox-Water"), report_view}};
}

// Brute-force structures (nested, flat) test every triangle for every
// ray, so they get a coarser grid. Both grids are 4:3 and see the same view.
struct RayGrid {
  int width = 0;
  int height = 0;
};
constexpr RayGrid kBruteForceGrid{64, 48};
constexpr RayGrid kTreeGrid{256, 192};

struct CameraRays {
  RayGrid grid;
  tracer::CameraSettings camera;
  std::vector<tracer::Ray> rays;  // row by row, y = 0 the top row
};

CameraRays make_camera_rays(const TraversalScene& scene, const tracer::Scene& loaded,
                            RayGrid grid) {
  const tracer::RenderSettings defaults;
  CameraRays out{grid,
                 scene.camera ? *scene.camera
                              : tracer::frame_bounds(loaded.bounds(), defaults.vertical_fov_degrees,
                                                     float(grid.width) / float(grid.height)),
                 {}};
  const tracer::Camera camera(out.camera, grid.width, grid.height);
  out.rays.reserve(size_t(grid.width) * size_t(grid.height));
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) out.rays.push_back(camera.primary_ray(x, y));
  return out;
}

// The flat structure's answers on one ray set: brute force over the same
// triangle layout the trees use, so "equal" can mean bit for bit.
struct Reference {
  std::vector<tracer::Hit> closest;
  std::vector<bool> occluded;
};

const Reference& flat_reference(const SceneFile& file, const tracer::Scene& scene,
                                const CameraRays& rays) {
  static std::map<std::string, Reference> cache;  // shared by every structure of a scene
  const std::string key =
      file.path + "@" + std::to_string(rays.grid.width) + "x" + std::to_string(rays.grid.height);
  const auto [entry, first_use] = cache.try_emplace(key);
  if (first_use) {
    const tracer::FlatTriangles flat(scene);
    tracer::TraversalCounters unused;
    for (const tracer::Ray& ray : rays.rays) {
      entry->second.closest.push_back(flat.closest_hit(ray, unused));
      entry->second.occluded.push_back(flat.occluded(ray, unused));
    }
  }
  return entry->second;
}

std::string describe(const tracer::Hit& hit) {
  char text[96];
  if (!hit.found()) return "no hit";
  std::snprintf(text, sizeof text, "triangle %u t=%a u=%a v=%a", hit.triangle, double(hit.t),
                double(hit.u), double(hit.v));
  return text;
}

// Enough to replay the ray: the grid, the pixel and the camera.
std::string describe_ray(const CameraRays& rays, size_t index) {
  const tracer::CameraSettings& c = rays.camera;
  char text[256];
  std::snprintf(text, sizeof text,
                "pixel (%zu, %zu) of %dx%d, eye (%g, %g, %g) target (%g, %g, %g) up (%g, %g, %g) "
                "fov %g",
                index % size_t(rays.grid.width), index / size_t(rays.grid.width), rays.grid.width,
                rays.grid.height, double(c.eye.x), double(c.eye.y), double(c.eye.z),
                double(c.target.x), double(c.target.y), double(c.target.z), double(c.up.x),
                double(c.up.y), double(c.up.z), double(c.vertical_fov_degrees));
  return text;
}

// One structure on one scene, shared by its ClosestHit and Occluded
// benchmarks and prepared on the first run of either: google benchmark calls
// a benchmark function several times while it picks an iteration count.
class TraversalCase {
 public:
  TraversalCase(const tracer::AccelKind& kind, TraversalScene scene)
      : kind_(kind), scene_(std::move(scene)) {}

  const char* structure() const { return kind_.name; }
  const std::string& scene_name() const { return scene_.file.name; }

  // False (with error()) when the benchmarks must skip.
  bool prepare() {
    if (!prepared_) {
      prepared_ = true;
      error_ = build_and_check();
    }
    return error_.empty();
  }
  const std::string& error() const { return error_; }
  const tracer::Accel& accelerator() const { return *accel_; }
  const std::vector<tracer::Ray>& rays() const { return rays_.rays; }
  // What one pass over the rays tested, from the check, for the counters.
  const tracer::TraversalCounters& closest_work() const { return closest_work_; }
  const tracer::TraversalCounters& occluded_work() const { return occluded_work_; }
  size_t rays_hitting() const { return rays_hitting_; }

 private:
  std::string build_and_check() {
    std::string error;
    const auto scene = load_scene(scene_.file, error);
    if (!scene) return error;
    const tracer::RenderSettings settings;  // the CLI's defaults: auto depth, leaf size 8
    accel_ = kind_.build(*scene, settings);
    const bool brute_force = !kind_.uses_tree_settings && kind_.exact;  // nested, flat
    rays_ = make_camera_rays(scene_, *scene, brute_force ? kBruteForceGrid : kTreeGrid);
    const Reference& reference = flat_reference(scene_.file, *scene, rays_);

    size_t closest_mismatches = 0, occluded_mismatches = 0, first_closest = 0, first_occluded = 0;
    tracer::Hit first_wrong_hit;
    for (size_t i = 0; i < rays_.rays.size(); ++i) {
      const tracer::Hit hit = accel_->closest_hit(rays_.rays[i], closest_work_);
      if (!tracer::same_bits(hit, reference.closest[i]) && closest_mismatches++ == 0) {
        first_closest = i;
        first_wrong_hit = hit;
      }
      rays_hitting_ += hit.found();
      const bool occluded = accel_->occluded(rays_.rays[i], occluded_work_);
      if (occluded != reference.occluded[i] && occluded_mismatches++ == 0) first_occluded = i;
    }
    const std::string what = std::string(kind_.name) + " on " + scene_.file.name + ": ";
    if (!kind_.exact) {
      // Embree: its own triangle test, so the same triangle (not the same
      // bits) on at least 99.99% of the rays, as tests/embree_scene_test.cpp.
      size_t other_triangle = 0;
      tracer::TraversalCounters unused;
      for (size_t i = 0; i < rays_.rays.size(); ++i)
        other_triangle +=
            accel_->closest_hit(rays_.rays[i], unused).triangle != reference.closest[i].triangle;
      if (double(other_triangle) > 1e-4 * double(rays_.rays.size()))
        return what + std::to_string(other_triangle) + " of " + std::to_string(rays_.rays.size()) +
               " rays hit another triangle than flat";
      return {};
    }
    if (closest_mismatches > 0) {
      return what + std::to_string(closest_mismatches) + " of " +
             std::to_string(rays_.rays.size()) + " closest hits differ from flat; first at " +
             describe_ray(rays_, first_closest) + ": " + describe(first_wrong_hit) + ", flat " +
             describe(reference.closest[first_closest]);
    }
    if (occluded_mismatches > 0) {
      return what + std::to_string(occluded_mismatches) + " of " +
             std::to_string(rays_.rays.size()) + " occlusion answers differ from flat; first at " +
             describe_ray(rays_, first_occluded) + ": flat says " +
             (reference.occluded[first_occluded] ? "occluded" : "clear");
    }
    return {};
  }

  const tracer::AccelKind& kind_;
  TraversalScene scene_;
  bool prepared_ = false;
  std::string error_;
  std::unique_ptr<tracer::Accel> accel_;
  CameraRays rays_;
  tracer::TraversalCounters closest_work_;
  tracer::TraversalCounters occluded_work_;
  size_t rays_hitting_ = 0;
};

void report_work(benchmark::State& state, const TraversalCase& c,
                 const tracer::TraversalCounters& work) {
  const double rays = double(c.rays().size());
  state.SetItemsProcessed(state.iterations() * int64_t(c.rays().size()));
  state.counters["rays"] = rays;
  state.counters["hit%"] = 100.0 * double(c.rays_hitting()) / rays;
  state.counters["boxes/ray"] = double(work.boxes_tested) / rays;
  state.counters["tris/ray"] = double(work.triangles_tested) / rays;
}

void closest_hit(benchmark::State& state, TraversalCase& c) {
  if (!c.prepare()) {
    state.SkipWithError(c.error().c_str());
    return;
  }
  tracer::TraversalCounters counters;
  for (auto _ : state) {
    for (const tracer::Ray& ray : c.rays()) {
      tracer::Hit hit = c.accelerator().closest_hit(ray, counters);
      benchmark::DoNotOptimize(hit);
    }
  }
  report_work(state, c, c.closest_work());
}

// Primary rays keep t_max = infinity, so this is the any-hit query: it stops
// at the first triangle hit, in whatever order the structure visits them.
void occluded(benchmark::State& state, TraversalCase& c) {
  if (!c.prepare()) {
    state.SkipWithError(c.error().c_str());
    return;
  }
  tracer::TraversalCounters counters;
  for (auto _ : state) {
    for (const tracer::Ray& ray : c.rays()) {
      bool blocked = c.accelerator().occluded(ray, counters);
      benchmark::DoNotOptimize(blocked);
    }
  }
  report_work(state, c, c.occluded_work());
}

bool register_traversal_benchmarks() {
  std::vector<std::shared_ptr<TraversalCase>> cases;
  for (const TraversalScene& scene : traversal_scenes())
    for (const tracer::AccelKind& kind : tracer::accel_kinds())
      cases.push_back(std::make_shared<TraversalCase>(kind, scene));
  for (const auto& c : cases) {
    const std::string name = std::string(c->structure()) + "/" + c->scene_name();
    benchmark::RegisterBenchmark(("BM_ClosestHit/" + name).c_str(),
                                 [c](benchmark::State& state) { closest_hit(state, *c); });
  }
  for (const auto& c : cases) {
    const std::string name = std::string(c->structure()) + "/" + c->scene_name();
    benchmark::RegisterBenchmark(("BM_Occluded/" + name).c_str(),
                                 [c](benchmark::State& state) { occluded(state, *c); });
  }
  return true;
}

// One (structure, scheduler, threads) on one scene: 256x192 frames with the
// CLI's defaults (max depth 5, default light unless the scene view sets one).
class FrameCase {
 public:
  FrameCase(std::string accel, std::string scheduler, int threads, TraversalScene scene)
      : scene_(std::move(scene)) {
    settings_.width = 256;
    settings_.height = 192;
    settings_.accel = std::move(accel);
    settings_.scheduler = std::move(scheduler);
    settings_.threads = threads;
    if (scene_.camera) {
      settings_.camera = scene_.camera;
      settings_.lights = {tracer::PointLight{{0.0f, 1.5f, 0.0f}, 1.0f}};  // the report's light
    }
  }

  void run(benchmark::State& state) {
    if (!prepared_) {
      prepared_ = true;
      error_ = prepare();
    }
    if (!error_.empty()) {
      state.SkipWithError(error_.c_str());
      return;
    }
    tracer::FrameStats frame;
    for (auto _ : state) frame = renderer_->render(settings_, image_);
    state.SetItemsProcessed(state.iterations() * int64_t(frame.rays.total()));
    state.counters["rays"] = double(frame.rays.total());
  }

 private:
  std::string prepare() {
    std::string error;
    const auto scene = load_scene(scene_.file, error);
    if (!scene) return error;
    renderer_ = std::make_unique<tracer::Renderer>(scene);
    tracer::RenderSettings reference_settings = settings_;
    reference_settings.scheduler = "sequential";
    tracer::Image reference;
    renderer_->render(reference_settings, reference);
    renderer_->render(settings_, image_);
    const long differing = tracer::count_differing_pixels(image_, reference);
    if (differing == 0) return {};
    return settings_.accel + " + " + settings_.scheduler + " on " + scene_.file.name + ": " +
           std::to_string(differing) + " pixels differ from the sequential scheduler's image";
  }

  TraversalScene scene_;
  tracer::RenderSettings settings_;
  bool prepared_ = false;
  std::string error_;
  std::unique_ptr<tracer::Renderer> renderer_;
  tracer::Image image_;
};

bool register_frame_benchmarks() {
  for (const TraversalScene& scene : traversal_scenes())
    for (const char* accel : {"octree", "sah", "wide", "embree"})
      for (const tracer::SchedulerKind& scheduler : tracer::scheduler_kinds()) {
        if (!scheduler.uses_threads || !tracer::find_accel(accel)) continue;
        for (int threads : {1, 2}) {
          auto c = std::make_shared<FrameCase>(accel, scheduler.name, threads, scene);
          const std::string name = std::string("BM_Frame/") + accel + "+" + scheduler.name + "/" +
                                   scene.file.name + "/threads:" + std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(),
                                       [c](benchmark::State& state) { c->run(state); })
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();  // the work is on the scheduler's threads
        }
      }
  return true;
}

// BM_PrimaryRays/<structure>/<single|packets>/<scene>: 1024x768 camera rays
// in 4x2 blocks, as the renderer gathers them, through closest_hit() one by
// one or closest_hit_packet() 8 at a time. The packets' hits must first equal
// the single rays' bit for bit.
class PrimaryRaysCase {
 public:
  PrimaryRaysCase(const tracer::AccelKind& kind, TraversalScene scene)
      : kind_(kind), scene_(std::move(scene)) {}

  void run(benchmark::State& state, bool packets) {
    if (!prepared_) {
      prepared_ = true;
      error_ = prepare();
    }
    if (!error_.empty()) {
      state.SkipWithError(error_.c_str());
      return;
    }
    tracer::TraversalCounters counters;
    tracer::Hit hits[tracer::RayPacket::kSize];
    for (auto _ : state) {
      for (const tracer::RayPacket& packet : packets_) {
        if (packets) {
          accel_->closest_hit_packet(packet, hits, counters);
        } else {
          for (int i = 0; i < packet.count; ++i)
            hits[i] = accel_->closest_hit(packet.rays[i], counters);
        }
        benchmark::DoNotOptimize(hits);
      }
    }
    state.SetItemsProcessed(state.iterations() * int64_t(packets_.size()) *
                            int64_t(tracer::RayPacket::kSize));
  }

 private:
  std::string prepare() {
    std::string error;
    const auto scene = load_scene(scene_.file, error);
    if (!scene) return error;
    accel_ = kind_.build(*scene, tracer::RenderSettings{});
    const RayGrid grid{1024, 768};
    const CameraRays rays = make_camera_rays(scene_, *scene, grid);
    for (int y = 0; y < grid.height; y += 2)
      for (int x = 0; x < grid.width; x += 4) {
        tracer::RayPacket packet;
        for (int row = 0; row < 2; ++row)
          for (int column = 0; column < 4; ++column)
            packet.rays[packet.count++] =
                rays.rays[size_t(y + row) * size_t(grid.width) + size_t(x + column)];
        packets_.push_back(packet);
      }
    tracer::TraversalCounters unused;
    for (const tracer::RayPacket& packet : packets_) {
      tracer::Hit hits[tracer::RayPacket::kSize];
      accel_->closest_hit_packet(packet, hits, unused);
      for (int i = 0; i < packet.count; ++i) {
        const tracer::Hit single = accel_->closest_hit(packet.rays[i], unused);
        // Exact structures: bit for bit. Embree: the same triangle.
        if (kind_.exact ? !tracer::same_bits(hits[i], single) : hits[i].triangle != single.triangle)
          return std::string(kind_.name) + ": a packet's hit differs from the single ray's";
      }
    }
    return {};
  }

  const tracer::AccelKind& kind_;
  TraversalScene scene_;
  bool prepared_ = false;
  std::string error_;
  std::unique_ptr<tracer::Accel> accel_;
  std::vector<tracer::RayPacket> packets_;
};

bool register_primary_ray_benchmarks() {
  for (const TraversalScene& scene : traversal_scenes())
    for (const tracer::AccelKind& kind : tracer::accel_kinds()) {
      if (!kind.uses_tree_settings && kind.exact) continue;  // brute force: minutes per iteration
      auto c = std::make_shared<PrimaryRaysCase>(kind, scene);
      for (const bool packets : {false, true}) {
        const std::string name = std::string("BM_PrimaryRays/") + kind.name + "/" +
                                 (packets ? "packets" : "single") + "/" + scene.file.name;
        benchmark::RegisterBenchmark(name.c_str(), [c, packets](benchmark::State& state) {
          c->run(state, packets);
        })->Unit(benchmark::kMillisecond);
      }
    }
  return true;
}

[[maybe_unused]] const bool registered = register_traversal_benchmarks();
[[maybe_unused]] const bool primary_registered = register_primary_ray_benchmarks();
[[maybe_unused]] const bool frames_registered = register_frame_benchmarks();

}  // namespace
}  // namespace tracelab::bench
