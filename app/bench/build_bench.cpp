#include "app/bench/build_bench.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "app/bench/bench_clock.h"
#include "app/bench/same_tree.h"
#include "app/io/k_best.h"
#include "tracer/accel/build_mode.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

bool run_build_table(const tracer::Scene& scene, const tracer::RenderSettings& base,
                     const BuildBenchOptions& options, std::ostream& csv) {
  bool all_match = true;
  std::printf("## Table 3.2: builds (k-best of %d)\n\n", options.k);
  std::printf(
      "| accel | build | runs | best ms | median ms | depth limit | nodes | leaves | "
      "bytes/triangle | same tree as sequential |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const tracer::AccelKind& kind : tracer::accel_kinds()) {
    if (!kind.uses_tree_settings && kind.exact) continue;  // the brute-force lists build nothing
    tracer::RenderSettings settings = base;
    settings.build = tracer::BuildMode::sequential;
    const std::unique_ptr<tracer::Accel> sequential_tree = kind.build(scene, settings);
    for (const tracer::NamedValue<tracer::BuildMode>& build : tracer::build_modes()) {
      const tracer::BuildMode mode = build.value;
      if (!kind.uses_tree_settings && mode == tracer::BuildMode::parallel) continue;
      settings.build = mode;
      std::vector<double> samples;
      std::optional<bool> same;
      tracer::AccelStats stats;
      const double start = now_ms();
      for (int run = 0; run < options.k; ++run) {
        std::fprintf(stderr, "\rbench: %s %s build run %d/%d", kind.name,
                     tracer::build_mode_name(mode), run + 1, options.k);
        const double t0 = now_ms();
        const std::unique_ptr<tracer::Accel> tree = kind.build(scene, settings);
        samples.push_back(now_ms() - t0);
        const std::optional<bool> equal = same_tree(*tree, *sequential_tree);
        if (equal) same = same.value_or(true) && *equal;
        stats = tree->stats();
        if (now_ms() - start > options.budget_seconds * 1e3) break;
      }
      std::fprintf(stderr, "\n");
      all_match = all_match && same.value_or(true);
      const KBest t = k_best(samples);
      const double per_triangle =
          double(stats.bytes) / double(std::max<size_t>(scene.triangle_count(), 1));
      std::printf("| %s | %s | %d | %.2f | %.2f | %d | %zu | %zu | %.1f | %s |\n", kind.name,
                  kind.uses_tree_settings ? tracer::build_mode_name(mode) : "its own", t.runs,
                  t.best_ms, t.median_ms, stats.depth_limit, stats.nodes, stats.leaves,
                  per_triangle,
                  !same   ? "-"
                  : *same ? "yes"
                          : "NO");
      csv << "build," << tracer::build_mode_name(mode) << "," << kind.name << ",,,,," << t.runs
          << "," << t.best_ms << "," << t.median_ms << ",,,,," << (same.value_or(true) ? 0 : 1)
          << ",,," << per_triangle << ",\n";
    }
  }
  std::printf("\nThe report: 22 ms sequential for its octree; its parallel build lost a box.\n");
  std::printf(
      "Parallel builds run on the shared parallel executor, one thread per core (sah and wide: a "
      "subtree of at least 16K "
      "triangles each, and the binning of nodes of 128K or more in halves), whatever "
      "--threads says; this machine has %u cores.\n",
      std::thread::hardware_concurrency());
  std::printf(
      "Target (issue 5, 2-core AVX2 machine): SAH build at most 1.3 ms for CornellBox-Water "
      "and 200 ms for 1,000,000 triangles on 2 threads (Embree's own: 1.3 ms / 228 ms); "
      "--tables growth measures the million.\n\n");
  return all_match;
}

}  // namespace tracelab
