// BM_TriangleBoxOverlap: tracer::triangle_overlaps_box, the octree build's
// inner loop, as the build runs it: every triangle of a parent box against
// each of the parent's 8 octants. Items are triangle-box tests.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "bench/random_samples.h"
#include "tracer/geometry/aabb.h"
#include "tracer/geometry/triangle_box_overlap.h"

namespace tracelab::bench {
namespace {

constexpr int kTriangleCount = 1024;

struct Triangle {
  glm::vec3 a, b, c;
};

struct OverlapCase {
  std::array<tracer::Aabb, 8> octants;  // of the parent box [-1, 1]^3
  std::vector<Triangle> triangles;
};

// Small triangles (edges up to about 0.7, a mesh a few levels down the tree)
// with a corner anywhere in the parent box: most overlap one or two octants,
// and the rest are rejected by different separating axes.
OverlapCase make_overlap_case() {
  OverlapCase c;
  for (int i = 0; i < 8; ++i) {
    c.octants[i].lo = {i & 1 ? 0.0f : -1.0f, i & 2 ? 0.0f : -1.0f, i & 4 ? 0.0f : -1.0f};
    c.octants[i].hi = {i & 1 ? 1.0f : 0.0f, i & 2 ? 1.0f : 0.0f, i & 4 ? 1.0f : 0.0f};
  }
  RandomSamples random(20240503);
  c.triangles.resize(kTriangleCount);
  for (Triangle& t : c.triangles) {
    t.a = random.uniform(glm::vec3(-1.0f), glm::vec3(1.0f));
    t.b = t.a + random.uniform(glm::vec3(-0.4f), glm::vec3(0.4f));
    t.c = t.a + random.uniform(glm::vec3(-0.4f), glm::vec3(0.4f));
  }
  return c;
}

void triangle_box_overlap(benchmark::State& state) {
  const OverlapCase c = make_overlap_case();
  const auto count_overlaps = [&c] {
    int overlaps = 0;
    for (const Triangle& t : c.triangles)
      for (const tracer::Aabb& box : c.octants)
        overlaps += tracer::triangle_overlaps_box(t.a, t.b, t.c, box);
    return overlaps;
  };
  const int overlaps_per_pass = count_overlaps();
  for (auto _ : state) {
    int overlaps = count_overlaps();
    benchmark::DoNotOptimize(overlaps);
  }
  const int64_t tests_per_pass = int64_t(kTriangleCount) * int64_t(c.octants.size());
  state.SetItemsProcessed(state.iterations() * tests_per_pass);
  state.counters["overlap%"] = 100.0 * double(overlaps_per_pass) / double(tests_per_pass);
}

[[maybe_unused]] const auto* const registered =
    benchmark::RegisterBenchmark("BM_TriangleBoxOverlap", triangle_box_overlap);

}  // namespace
}  // namespace tracelab::bench
