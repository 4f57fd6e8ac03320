#include "app/bench/ray_kinds_bench.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/bench/bench_clock.h"
#include "app/bench/recorded_rays.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"
#include "tracer/schedule/executor.h"

namespace tracelab {
namespace {

// The frame's rays of each kind, recorded on sah (no packet kernel: every
// call one ray), whose answers every exact structure must give.
RecordedRays record_sah_frame(std::shared_ptr<const tracer::Scene> scene,
                              const tracer::RenderSettings& settings) {
  tracer::Renderer renderer(scene);
  tracer::RenderSettings s = settings;
  s.accel = "sah";
  return record_frame(renderer, s);
}

// The answers to one kind's rays: hits for closest-hit kinds, 0/1 for shadow.
struct Answers {
  std::vector<tracer::Hit> hits;
  std::vector<uint8_t> occluded;
};

// Traces rays on the executor in chunks of 1024; answers, when given, are
// filled. Returns the wall-clock ms.
double trace(const tracer::Accel& accel, const std::vector<tracer::Ray>& rays, RayUse kind,
             const tracer::Executor& executor, Answers* answers) {
  if (answers) {
    answers->hits.assign(kind == RayUse::shadow ? 0 : rays.size(), tracer::Hit{});
    answers->occluded.assign(kind == RayUse::shadow ? rays.size() : 0, 0);
  }
  const double start = now_ms();
  executor.for_each_range(0, rays.size(), 1024, [&](size_t first, size_t last) {
    tracer::TraversalCounters counters;
    for (size_t i = first; i < last; ++i) {
      if (kind == RayUse::shadow) {
        const bool blocked = accel.occluded(rays[i], counters);
        if (answers) answers->occluded[i] = blocked ? 1 : 0;
      } else {
        const tracer::Hit hit = accel.closest_hit(rays[i], counters);
        if (answers) answers->hits[i] = hit;
      }
    }
  });
  return now_ms() - start;
}

// Rays whose answer differs from the reference's: for hits, the triangle, or
// the bits of t, u and v (an exact structure must match all of them).
long differing(const Answers& got, const Answers& want, bool bits) {
  long n = 0;
  for (size_t i = 0; i < got.hits.size(); ++i) {
    const tracer::Hit &a = got.hits[i], &b = want.hits[i];
    const bool same = bits ? tracer::same_bits(a, b) : a.triangle == b.triangle;
    n += same ? 0 : 1;
  }
  for (size_t i = 0; i < got.occluded.size(); ++i) n += got.occluded[i] != want.occluded[i];
  return n;
}

}  // namespace

bool run_ray_kinds_table(std::shared_ptr<const tracer::Scene> scene,
                         const tracer::RenderSettings& settings,
                         const RayKindsBenchOptions& options, std::ostream& csv) {
  std::fprintf(stderr, "bench rays: recording the Whitted frame's rays\n");
  const RecordedRays recorded = record_sah_frame(scene, settings);
  const std::vector<tracer::Ray>* by_kind[] = {&recorded.of(RayUse::primary).rays,
                                               &recorded.of(RayUse::shadow).rays,
                                               &recorded.of(RayUse::secondary).rays};
  const int threads = settings.resolved_threads();
  const tracer::ParallelExecutor executor(threads);

  std::vector<const tracer::AccelKind*> kinds;
  for (const char* name : {"octree", "sah", "wide", "embree"})
    if (const tracer::AccelKind* kind = tracer::find_accel(name)) kinds.push_back(kind);

  // sah's answers: what every exact structure must give.
  Answers reference[3];
  {
    const auto sah = tracer::find_accel("sah")->build(*scene, settings);
    for (int k = 0; k < 3; ++k) trace(*sah, *by_kind[k], RayUse(k), executor, &reference[k]);
  }

  std::printf(
      "\n### Rays by kind (%dx%d Whitted frame: %zu primary, %zu shadow, %zu secondary rays; "
      "k-best of %d, %d threads, chunks of 1024 rays)\n\n",
      settings.width, settings.height, by_kind[0]->size(), by_kind[1]->size(), by_kind[2]->size(),
      options.k, threads);
  std::printf(
      "| structure | primary ms | Mrays/s | shadow ms | Mrays/s | secondary ms | Mrays/s | "
      "all ms | vs embree | answers vs sah |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  bool all_match = true;
  struct Timed {
    const tracer::AccelKind* kind;
    double ms[3];
    long differing;
  };
  std::vector<Timed> rows;
  for (const tracer::AccelKind* kind : kinds) {
    std::fprintf(stderr, "bench rays: %s\n", kind->name);
    const auto accel = kind->build(*scene, settings);
    Timed row{kind, {0, 0, 0}, 0};
    for (int k = 0; k < 3; ++k) {
      Answers answers;
      trace(*accel, *by_kind[k], RayUse(k), executor, &answers);  // warm-up and check
      row.differing += differing(answers, reference[k], kind->exact);
    }
    if (kind->exact && row.differing != 0) all_match = false;
    // Round-robin over the kinds, k-best of each.
    std::vector<double> samples[3];
    const double start = now_ms();
    for (int run = 0; run < options.k; ++run) {
      for (int k = 0; k < 3; ++k)
        samples[k].push_back(trace(*accel, *by_kind[k], RayUse(k), executor, nullptr));
      if (now_ms() - start > options.budget_seconds * 1e3) break;
    }
    for (int k = 0; k < 3; ++k) row.ms[k] = *std::min_element(samples[k].begin(), samples[k].end());
    rows.push_back(row);
  }
  double embree_all = 0.0;
  for (const Timed& row : rows)
    if (std::string(row.kind->name) == "embree") embree_all = row.ms[0] + row.ms[1] + row.ms[2];
  for (const Timed& row : rows) {
    const double all = row.ms[0] + row.ms[1] + row.ms[2];
    char mrays[3][32];
    for (int k = 0; k < 3; ++k)
      std::snprintf(mrays[k], sizeof mrays[k], "%.1f",
                    row.ms[k] > 0 ? double(by_kind[k]->size()) / (row.ms[k] * 1e3) : 0.0);
    char vs[32] = "-";
    if (embree_all > 0) std::snprintf(vs, sizeof vs, "%.2fx", all / embree_all);
    const size_t total = by_kind[0]->size() + by_kind[1]->size() + by_kind[2]->size();
    char agreement[96];
    if (row.kind->exact)
      std::snprintf(agreement, sizeof agreement, "%s", row.differing == 0 ? "same bits" : "DIFFER");
    else
      std::snprintf(agreement, sizeof agreement, "%.4f%% same triangle or answer",
                    100.0 * (1.0 - double(row.differing) / double(std::max<size_t>(total, 1))));
    std::printf("| %s | %.1f | %s | %.1f | %s | %.1f | %s | %.1f | %s | %s |\n", row.kind->name,
                row.ms[0], mrays[0], row.ms[1], mrays[1], row.ms[2], mrays[2], all, vs, agreement);
    for (int k = 0; k < 3; ++k)
      csv << "rays," << row.kind->name << "," << kRayUseNames[k] << "," << threads << ","
          << by_kind[k]->size() << "," << row.ms[k] << "," << mrays[k] << "," << row.differing
          << "\n";
  }
  std::printf(
      "\nEach kind alone: primary and secondary rays ask for the closest hit, shadow rays only "
      "whether anything is in the way (any hit). vs embree: the three kinds' total against "
      "Embree's in the same run.\n");
  return all_match;
}

}  // namespace tracelab
