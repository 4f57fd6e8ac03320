// BM_TriangleIntersect: tracer::intersect_triangle, the one ray-triangle test
// every structure calls, on one triangle and a fixed mix of hitting and
// missing rays. Items are rays tested.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "bench/random_samples.h"
#include "tracer/geometry/ray.h"
#include "tracer/geometry/triangle_intersect.h"

namespace tracelab::bench {
namespace {

// 32 KiB of rays: they stay in the L1 cache, so this times arithmetic, not memory.
constexpr int kRayCount = 1024;

struct TriangleCase {
  // The unit right triangle in the plane z = 0, as (v0, e1 = v1 - v0, e2 = v2 - v0).
  glm::vec3 v0{0.0f, 0.0f, 0.0f};
  glm::vec3 e1{1.0f, 0.0f, 0.0f};
  glm::vec3 e2{0.0f, 1.0f, 0.0f};
  std::vector<tracer::Ray> rays;
};

// Rays from both sides of the plane towards points of the square
// [-0.25, 1.25]^2 around the triangle: 0.5 / 1.5^2, about 22%, hit, and the
// misses fail at each of the barycentric tests (u < 0, u > 1, v < 0, u + v > 1).
// The rays come in random order so the branch predictor cannot learn which hit.
TriangleCase make_triangle_case() {
  TriangleCase c;
  RandomSamples random(20240501);
  c.rays.resize(kRayCount);
  for (tracer::Ray& ray : c.rays) {
    ray.origin = random.uniform(glm::vec3(-0.5f, -0.5f, 0.5f), glm::vec3(1.5f, 1.5f, 2.0f));
    if (random.coin()) ray.origin.z = -ray.origin.z;  // the test is two-sided
    const glm::vec3 target =
        random.uniform(glm::vec3(-0.25f, -0.25f, 0.0f), glm::vec3(1.25f, 1.25f, 0.0f));
    ray.direction = target - ray.origin;  // need not be normalised
  }
  return c;
}

void triangle_intersect(benchmark::State& state) {
  const TriangleCase c = make_triangle_case();
  int64_t hits_per_pass = 0;
  for (const tracer::Ray& ray : c.rays) {
    tracer::TriangleHit hit;
    hits_per_pass += tracer::intersect_triangle(ray, c.v0, c.e1, c.e2, hit);
  }
  for (auto _ : state) {
    int hits = 0;
    float t_sum = 0.0f;  // uses every t, so no part of the test can be dropped
    for (const tracer::Ray& ray : c.rays) {
      tracer::TriangleHit hit;
      if (tracer::intersect_triangle(ray, c.v0, c.e1, c.e2, hit)) {
        ++hits;
        t_sum += hit.t;
      }
    }
    benchmark::DoNotOptimize(hits);
    benchmark::DoNotOptimize(t_sum);
  }
  state.SetItemsProcessed(state.iterations() * kRayCount);
  state.counters["hit%"] = 100.0 * double(hits_per_pass) / kRayCount;
}

[[maybe_unused]] const auto* const registered =
    benchmark::RegisterBenchmark("BM_TriangleIntersect", triangle_intersect);

}  // namespace
}  // namespace tracelab::bench
