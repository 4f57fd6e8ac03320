// BM_BoxIntersect: tracer::intersect_box, the scalar slab test (the octree
// tests its root with it; intersect_box_lanes in box_lanes.h is the same
// test, 4 or 8 lanes wide). The per-ray RayBoxQuery is made once per ray before
// timing, as the traversal does. Items are ray-box tests.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "bench/random_samples.h"
#include "tracer/geometry/aabb.h"
#include "tracer/geometry/ray.h"

namespace tracelab::bench {
namespace {

// 32 KiB of queries: they stay in the L1 cache, so this times arithmetic, not memory.
constexpr int kRayCount = 1024;

struct BoxCase {
  tracer::Aabb box{glm::vec3(-1.0f), glm::vec3(1.0f)};
  std::vector<tracer::RayBoxQuery> queries;
};

// Rays from points of [-3, 3]^3 (a few inside the box) towards points of
// [-1.5, 1.5]^3: a mix of hits and misses on every axis, in random order.
BoxCase make_box_case() {
  BoxCase c;
  RandomSamples random(20240502);
  c.queries.reserve(kRayCount);
  for (int i = 0; i < kRayCount; ++i) {
    tracer::Ray ray;
    ray.origin = random.uniform(glm::vec3(-3.0f), glm::vec3(3.0f));
    ray.direction = random.uniform(glm::vec3(-1.5f), glm::vec3(1.5f)) - ray.origin;
    c.queries.emplace_back(ray);
  }
  return c;
}

void box_intersect(benchmark::State& state) {
  const BoxCase c = make_box_case();
  int64_t hits_per_pass = 0;
  for (const tracer::RayBoxQuery& query : c.queries) {
    float t_entry;
    hits_per_pass += tracer::intersect_box(c.box, query, 0.0f, tracer::kInfinity, t_entry);
  }
  for (auto _ : state) {
    int hits = 0;
    float t_sum = 0.0f;  // uses every entry distance, so no part of the test can be dropped
    for (const tracer::RayBoxQuery& query : c.queries) {
      float t_entry;
      if (tracer::intersect_box(c.box, query, 0.0f, tracer::kInfinity, t_entry)) {
        ++hits;
        t_sum += t_entry;
      }
    }
    benchmark::DoNotOptimize(hits);
    benchmark::DoNotOptimize(t_sum);
  }
  state.SetItemsProcessed(state.iterations() * kRayCount);
  state.counters["hit%"] = 100.0 * double(hits_per_pass) / kRayCount;
}

[[maybe_unused]] const auto* const registered =
    benchmark::RegisterBenchmark("BM_BoxIntersect", box_intersect);

}  // namespace
}  // namespace tracelab::bench
