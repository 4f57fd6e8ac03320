#include "tracer/render/stage_table.h"

#if defined(TRACELAB_HAS_EMBREE)
#include "tracer/accel/embree_scene.h"
#endif
#include "tracer/accel/flat_triangles.h"
#include "tracer/accel/nested_shapes.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/accel/sah_bvh.h"
#include "tracer/schedule/queue_scheduler.h"
#include "tracer/schedule/row_thread_scheduler.h"
#include "tracer/schedule/sequential_scheduler.h"
#include "tracer/schedule/tile_scheduler.h"
#if defined(TRACELAB_HAS_TBB)
#include "tracer/schedule/tbb_scheduler.h"
#endif
#include "tracer/accel/wide_bvh.h"

namespace tracer {
namespace {

std::unique_ptr<Accel> build_octree(const Scene& scene, const RenderSettings& s) {
  OctreeSettings octree;
  octree.bvh_depth = s.bvh_depth;
  octree.max_leaf_triangles = s.leaf_size;
  octree.build = s.build;
  return std::make_unique<OctreeBvh>(scene, octree, s.intersector);
}

BinnedSahBuilder::Config sah_config(const RenderSettings& s) {
  BinnedSahBuilder::Config sah;
  sah.bvh_depth = s.bvh_depth;
  sah.max_leaf_triangles = s.leaf_size;
  sah.build = s.build;
  return sah;
}

std::unique_ptr<Accel> build_sah(const Scene& scene, const RenderSettings& s) {
  return std::make_unique<SahBvh>(scene, sah_config(s), s.intersector);
}

std::unique_ptr<Accel> build_wide(const Scene& scene, const RenderSettings& s) {
  return std::make_unique<WideBvh<kWideBvhWidth>>(scene, sah_config(s), s.intersector);
}

constexpr AccelKind kAccels[] = {
    {"nested", "the report's list of shapes, each a list of triangles; every ray tests all", false,
     [](const Scene& scene, const RenderSettings& s) -> std::unique_ptr<Accel> {
       return std::make_unique<NestedShapes>(scene, s.intersector);
     }},
    {"flat", "one flat triangle array (structure of arrays); every ray tests all", false,
     [](const Scene& scene, const RenderSettings& s) -> std::unique_ptr<Accel> {
       return std::make_unique<FlatTriangles>(scene, s.intersector);
     }},
    {"octree", "the report's BVH: octree of boxes, exact triangle-box overlap", true, build_octree},
    {"sah", "binary BVH, binned SAH (Wald 2007), nearer child first", true, build_sah},
    {"wide", "8-wide BVH collapsed from the SAH tree, AVX child tests, packet kernels", true,
     build_wide},
#if defined(TRACELAB_HAS_EMBREE)
    {"embree", "Intel Embree 3 (rtcIntersect1/8, rtcOccluded1/8): the reference, not bit-exact",
     false,
     [](const Scene& scene, const RenderSettings& s) -> std::unique_ptr<Accel> {
       return std::make_unique<EmbreeScene>(scene, s.intersector);
     },
     false, false},
#endif
};

constexpr SchedulerKind kSchedulers[] = {
    {"sequential", "the calling thread, row by row", false,
     [](int) -> std::unique_ptr<Scheduler> { return std::make_unique<SequentialScheduler>(); }},
    {"row-threads", "one std::thread per image row, as the report", false,
     [](int) -> std::unique_ptr<Scheduler> { return std::make_unique<RowThreadScheduler>(); }},
    {"queue", "N persistent workers pulling row ranges from a locked queue", true,
     [](int threads) -> std::unique_ptr<Scheduler> {
       return std::make_unique<QueueScheduler>(threads);
     }},
    {"tiles", "N threads (the caller too) claiming square tiles from an atomic counter", true,
     [](int threads) -> std::unique_ptr<Scheduler> {
       return std::make_unique<TileScheduler>(threads);
     }},
#if defined(TRACELAB_HAS_TBB)
    {"tbb", "oneTBB parallel_for over the same tiles, in a task_arena of N threads", true,
     [](int threads) -> std::unique_ptr<Scheduler> {
       return std::make_unique<TbbScheduler>(threads);
     }},
#endif
};

constexpr StagePreset kStages[] = {
    {"sequential", "nested", "sequential", "1. sequential, scene as a list of shapes", 99933},
    {"row-threads", "nested", "row-threads", "2. one std::thread per image row", 46130},
    {"queue", "nested", "queue", "3. N workers pulling row ranges from a locked queue", 45207},
    {"flat", "flat", "queue", "4. scene flattened into one triangle list", 43063},
    {"octree", "octree", "queue", "5. BVH: octree of AABBs", 343},
    {"sah", "sah", "queue", "binary BVH built with binned SAH", 0},
    {"sah-tiles", "sah", "tiles", "SAH BVH, lock-free tiles, the calling thread works too", 0},
    {"wide", "wide", "tiles", "8-wide BVH collapsed from the SAH tree, lock-free tiles", 0},
#if defined(TRACELAB_HAS_EMBREE)
    {"embree", "embree", "tiles", "Intel Embree 3 on the same tiles and shading (not bit-exact)",
     0},
#endif
};

}  // namespace

std::span<const AccelKind> accel_kinds() { return kAccels; }
std::span<const SchedulerKind> scheduler_kinds() { return kSchedulers; }
std::span<const StagePreset> stage_presets() { return kStages; }

const AccelKind* find_accel(const std::string& name) { return find_by_name(accel_kinds(), name); }
const SchedulerKind* find_scheduler(const std::string& name) {
  return find_by_name(scheduler_kinds(), name);
}
const StagePreset* find_stage(const std::string& name) {
  return find_by_name(stage_presets(), name);
}

const StagePreset* stage_of(const RenderSettings& settings) {
  for (const StagePreset& stage : stage_presets())
    if (settings.accel == stage.accel && settings.scheduler == stage.scheduler) return &stage;
  return nullptr;
}

std::string stage_label(const RenderSettings& settings) {
  const StagePreset* stage = stage_of(settings);
  return stage ? stage->name : settings.accel + "+" + settings.scheduler;
}

std::string accel_names() { return joined_names(accel_kinds()); }
std::string scheduler_names() { return joined_names(scheduler_kinds()); }
std::string stage_names() { return joined_names(stage_presets()); }

}  // namespace tracer
