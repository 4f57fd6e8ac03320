#include "app/bench/growth_bench.h"

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "app/bench/bench_clock.h"
#include "app/bench/same_tree.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/ray_packet.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/generated_sphere.h"
#include "tracer/schedule/executor.h"

namespace tracelab {
namespace {

// The targets (2-core AVX2 machine; Embree's own figures there:
// 1.3 ms and 228 ms).
constexpr double kSmallBuildTargetMs = 1.3;    // CornellBox-Water
constexpr double kLargeBuildTargetMs = 200.0;  // 1,000,000 triangles, 2 threads
constexpr double kBytesPerTriangleTarget = 64.0;
constexpr double kGrowthTarget = 1.3;  // primary rays, 1M triangles over 7,088

double best(const std::vector<double>& samples) {
  return samples.empty() ? 0.0 : *std::min_element(samples.begin(), samples.end());
}
double median(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

// The frame's primary rays in 4x2 pixel blocks, as the renderer gathers them;
// block (column, row) is packets[row * columns + column].
struct PrimaryPackets {
  int columns = 0;
  int rows = 0;
  std::vector<tracer::RayPacket> packets;
  size_t rays = 0;
};

PrimaryPackets make_primary_packets(const tracer::CameraSettings& settings, int width, int height) {
  const tracer::Camera camera(settings, width, height);
  PrimaryPackets out;
  out.columns = (width + 3) / 4;
  out.rows = (height + 1) / 2;
  out.packets.resize(size_t(out.columns) * size_t(out.rows));
  for (int row = 0; row < out.rows; ++row)
    for (int column = 0; column < out.columns; ++column) {
      tracer::RayPacket& packet = out.packets[size_t(row) * size_t(out.columns) + size_t(column)];
      for (int y = 2 * row; y < std::min(2 * row + 2, height); ++y)
        for (int x = 4 * column; x < std::min(4 * column + 4, width); ++x)
          packet.rays[packet.count++] = camera.primary_ray(x, y);
      out.rays += size_t(packet.count);
    }
  return out;
}

// Packets [first, last) through the structure: packets where the structure
// has a packet kernel and `packets` allows, else ray by ray. hits, when given,
// receives packet i's hits at [8 i, 8 i + 8).
void trace_packets(const tracer::Accel& accel, const std::vector<tracer::RayPacket>& packets,
                   size_t first, size_t last, bool in_packets, std::vector<tracer::Hit>* hits,
                   tracer::TraversalCounters& counters) {
  tracer::Hit local[tracer::RayPacket::kSize];
  for (size_t index = first; index < last; ++index) {
    const tracer::RayPacket& packet = packets[index];
    tracer::Hit* out = hits ? hits->data() + index * tracer::RayPacket::kSize : local;
    if (in_packets) {
      accel.closest_hit_packet(packet, out, counters);
    } else {
      for (int i = 0; i < packet.count; ++i) out[i] = accel.closest_hit(packet.rays[i], counters);
    }
  }
}

// The frame's packets on the scheduler's threads, in its tiles of packets as
// the renderer's frames; totals, when given, receives the boxes and
// triangles tested. Returns the wall-clock ms.
double trace_primary(const tracer::Accel& accel, const PrimaryPackets& rays,
                     tracer::Scheduler& scheduler, bool packets, std::vector<tracer::Hit>* hits,
                     tracer::TraversalCounters* totals = nullptr) {
  std::mutex totals_lock;
  if (hits) hits->assign(rays.packets.size() * tracer::RayPacket::kSize, tracer::Hit{});
  const bool in_packets = packets && accel.traces_packets();
  const double start = now_ms();
  scheduler.run(rays.columns, rays.rows, [&](const tracer::PixelRect& rect) {
    tracer::TraversalCounters counters;
    for (int row = rect.y0; row < rect.y1; ++row) {
      const size_t row_start = size_t(row) * size_t(rays.columns);
      trace_packets(accel, rays.packets, row_start + size_t(rect.x0), row_start + size_t(rect.x1),
                    in_packets, hits, counters);
    }
    if (totals) {
      const std::lock_guard<std::mutex> hold(totals_lock);
      totals->boxes_tested += counters.boxes_tested;
      totals->triangles_tested += counters.triangles_tested;
    }
  });
  return now_ms() - start;
}

// A list of packets on the executor, 32 to a chunk (what the tile scheduler's
// widest tiles gave them as one row of packets). Returns the wall-clock ms.
double trace_packet_list(const tracer::Accel& accel, const std::vector<tracer::RayPacket>& list,
                         const tracer::Executor& executor, bool packets) {
  const bool in_packets = packets && accel.traces_packets();
  const double start = now_ms();
  executor.for_each_range(0, list.size(), 32, [&](size_t first, size_t last) {
    tracer::TraversalCounters counters;
    trace_packets(accel, list, first, last, in_packets, nullptr, counters);
  });
  return now_ms() - start;
}

// One structure on one scene.
struct Row {
  const tracer::AccelKind* kind = nullptr;
  int scene = 0;  // 0: the bench's scene, 1: with the sphere
  std::vector<double> sequential_build_ms;
  std::vector<double> parallel_build_ms;  // Embree: its own build
  std::vector<double> primary_ms;
  std::vector<double> group_ms[2];  // the packets that miss the sphere, and those that reach it
  double build_spent_ms = 0.0;
  double primary_spent_ms = 0.0;
  std::unique_ptr<tracer::Accel> accel;  // the last parallel build
  tracer::AccelStats stats;
  bool same_tree = true;
  bool packets = false;
  long differing_hits = 0;           // against sah on the same scene
  tracer::TraversalCounters tested;  // on the check's run (Embree counts none)
};

std::string with_target(double value, const char* format, double target, bool applies) {
  char text[96];
  std::snprintf(text, sizeof text, format, value);
  if (!applies) return text;
  char verdict[64];
  std::snprintf(verdict, sizeof verdict, " (target <= %g: %s)", target,
                value <= target ? "met" : "MISSED");
  return text + std::string(verdict);
}

}  // namespace

bool run_growth_table(std::shared_ptr<const tracer::Scene> scene,
                      const tracer::RenderSettings& settings, const GrowthBenchOptions& options,
                      std::ostream& csv) {
  // The sphere sits at the centre of the scene's box, a quarter of its
  // smallest extent in radius: inside the box, so the framed camera is the same.
  const tracer::Aabb box = scene->bounds();
  tracer::SphereSettings sphere;
  sphere.triangles = options.sphere_triangles;
  if (!box.empty()) {
    const glm::vec3 extent = box.extent();
    sphere.center = box.center();
    sphere.radius = 0.25f * std::max(std::min({extent.x, extent.y, extent.z}),
                                     1e-3f * std::max({extent.x, extent.y, extent.z}));
  }
  std::fprintf(stderr, "bench: growth: generating the sphere...\n");
  const std::shared_ptr<const tracer::Scene> scenes[2] = {
      scene, std::make_shared<const tracer::Scene>(tracer::with_generated_sphere(*scene, sphere))};
  const char* scene_labels[2] = {"alone", "+ sphere"};

  // One camera and one ray set for both scenes: the small scene's (the
  // ladder's camera; the sphere is inside its box).
  const tracer::Renderer framing(scene);
  const PrimaryPackets rays =
      make_primary_packets(framing.camera_for(settings), settings.width, settings.height);
  const int threads = settings.resolved_threads();
  const std::unique_ptr<tracer::Scheduler> scheduler =
      tracer::find_scheduler("tiles")->make(threads);

  std::vector<Row> rows;
  for (const char* name : {"sah", "wide", "embree"}) {
    const tracer::AccelKind* kind = tracer::find_accel(name);
    if (!kind) continue;  // embree: not built in
    for (int s = 0; s < 2; ++s) {
      Row row;
      row.kind = kind;
      row.scene = s;
      rows.push_back(std::move(row));
    }
  }

  // Builds, round-robin: sequential then parallel for each row, k rounds.
  const auto build = [&](Row& row, tracer::BuildMode mode) {
    tracer::RenderSettings s = settings;
    s.build = mode;
    const double t0 = now_ms();
    std::unique_ptr<tracer::Accel> accel = row.kind->build(*scenes[row.scene], s);
    const double ms = now_ms() - t0;
    row.build_spent_ms += ms;
    return std::make_pair(ms, std::move(accel));
  };
  for (int run = 0; run < options.k; ++run)
    for (Row& row : rows) {
      if (run > 0 && row.build_spent_ms > options.budget_seconds * 1e3) continue;
      std::fprintf(stderr, "\rbench: growth build round %d/%d, %-6s %-8s", run + 1, options.k,
                   row.kind->name, scene_labels[row.scene]);
      std::fflush(stderr);
      std::unique_ptr<tracer::Accel> sequential;
      if (row.kind->uses_tree_settings) {
        auto [ms, accel] = build(row, tracer::BuildMode::sequential);
        row.sequential_build_ms.push_back(ms);
        sequential = std::move(accel);
      }
      row.accel.reset();  // the previous round's tree: free it before building the next
      auto [ms, accel] = build(row, tracer::BuildMode::parallel);
      row.parallel_build_ms.push_back(ms);
      row.accel = std::move(accel);
      if (sequential)
        row.same_tree = row.same_tree && same_tree(*row.accel, *sequential).value_or(true);
    }
  std::fprintf(stderr, "\n");

  // The check before any ray time: every exact structure's hits are sah's,
  // bit for bit; Embree's differences are counted.
  bool all_match = true;
  std::vector<tracer::Hit> sphere_frame_hits;  // sah's, with the sphere
  for (int s = 0; s < 2; ++s) {
    std::vector<tracer::Hit> reference;
    for (Row& row : rows) {
      if (row.scene != s) continue;
      row.stats = row.accel->stats();
      row.packets = settings.packets && row.accel->traces_packets();
      std::vector<tracer::Hit> hits;
      std::fprintf(stderr, "bench: growth: %s %s hits check\n", row.kind->name, scene_labels[s]);
      trace_primary(*row.accel, rays, *scheduler, settings.packets, &hits, &row.tested);
      if (reference.empty()) {
        reference = std::move(hits);  // sah: the first row of each scene
        continue;
      }
      for (size_t i = 0; i < hits.size(); ++i)
        row.differing_hits += row.kind->exact ? !tracer::same_bits(hits[i], reference[i])
                                              : hits[i].triangle != reference[i].triangle;
      if (row.kind->exact) all_match = all_match && row.differing_hits == 0;
    }
    if (s == 1) sphere_frame_hits = std::move(reference);
  }
  for (const Row& row : rows) all_match = all_match && row.same_tree;

  for (int run = 0; run < options.k; ++run)
    for (Row& row : rows) {
      if (run > 0 && row.primary_spent_ms > options.budget_seconds * 1e3) continue;
      std::fprintf(stderr, "\rbench: growth rays round %d/%d", run + 1, options.k);
      std::fflush(stderr);
      const double ms = trace_primary(*row.accel, rays, *scheduler, settings.packets, nullptr);
      row.primary_ms.push_back(ms);
      row.primary_spent_ms += ms;
    }
  std::fprintf(stderr, "\n");

  // Where the growth goes: the packets split by whether any of their rays
  // ends on the sphere in the + sphere frame, each group timed on both
  // scenes (a list of packets each, on the executor, k-best round-robin).
  std::vector<tracer::RayPacket> groups[2];  // 0: no ray reaches the sphere, 1: some ray does
  for (size_t i = 0; i < rays.packets.size(); ++i) {
    bool reaches = false;
    for (int lane = 0; lane < rays.packets[i].count; ++lane) {
      const tracer::Hit& hit = sphere_frame_hits[i * tracer::RayPacket::kSize + size_t(lane)];
      reaches = reaches || (hit.found() && hit.triangle >= scenes[0]->triangle_count());
    }
    groups[reaches ? 1 : 0].push_back(rays.packets[i]);
  }
  const tracer::ParallelExecutor executor(threads);
  for (int run = 0; run < options.k; ++run)
    for (Row& row : rows)
      for (int g = 0; g < 2; ++g) {
        if (groups[g].empty()) continue;
        std::fprintf(stderr, "\rbench: growth packet groups round %d/%d", run + 1, options.k);
        std::fflush(stderr);
        row.group_ms[g].push_back(
            trace_packet_list(*row.accel, groups[g], executor, settings.packets));
      }
  std::fprintf(stderr, "\n");

  const auto find_row = [&](const char* name, int s) -> const Row* {
    for (const Row& row : rows)
      if (std::string(row.kind->name) == name && row.scene == s) return &row;
    return nullptr;
  };
  std::printf(
      "## Growth: %s alone (%zu triangles) and with a generated sphere inside its box "
      "(%zu triangles) (k-best of %d, %dx%d primary rays, %d thread%s, timed round-robin)\n\n",
      scene->source.c_str(), scenes[0]->triangle_count(), scenes[1]->triangle_count(), options.k,
      settings.width, settings.height, threads, threads == 1 ? "" : "s");
  std::printf(
      "| structure | scene | triangles | sequential build ms | parallel build ms (%d thread%s) | "
      "bytes/triangle | primary rays | primary ms | Mrays/s | vs embree | boxes/ray | "
      "triangles/ray | hits vs sah | growth: primary ms + sphere / alone |\n",
      threads, threads == 1 ? "" : "s");
  std::printf("|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---|---:|\n");
  for (const Row& row : rows) {
    const double triangles = double(std::max<size_t>(scenes[row.scene]->triangle_count(), 1));
    const double per_triangle = double(row.stats.bytes) / triangles;
    const bool ours =
        row.kind->exact;  // the targets are for our structures; Embree is the yardstick
    const double build_target = row.scene == 0 ? kSmallBuildTargetMs : kLargeBuildTargetMs;
    const double sequential_ms = best(row.sequential_build_ms);
    const double parallel_ms = best(row.parallel_build_ms);
    const double primary_ms = best(row.primary_ms);
    const Row* embree = find_row("embree", row.scene);
    const Row* small = find_row(row.kind->name, 0);
    std::string sequential_text =
        row.sequential_build_ms.empty()
            ? std::string("-")
            : with_target(sequential_ms, "%.2f", build_target, ours && row.scene == 0);
    std::string parallel_text = with_target(parallel_ms, "%.2f", build_target, ours);
    if (!row.kind->uses_tree_settings) parallel_text += " (its own)";
    char embree_text[32] = "-";
    if (embree)
      std::snprintf(embree_text, sizeof embree_text, "%.2f", primary_ms / best(embree->primary_ms));
    char hits_text[64] = "sah's";
    if (std::string(row.kind->name) != "sah") {
      if (row.differing_hits == 0) {
        std::snprintf(hits_text, sizeof hits_text, "identical");
      } else {
        std::snprintf(hits_text, sizeof hits_text, "%ld %s", row.differing_hits,
                      row.kind->exact ? "DIFFER" : "differ (not exact)");
      }
    }
    if (!row.same_tree) std::snprintf(hits_text, sizeof hits_text, "parallel tree DIFFERS");
    const double growth = row.scene == 1 ? primary_ms / best(small->primary_ms) : 0.0;
    const std::string growth_text =
        row.scene == 1 ? with_target(growth, "%.2fx", kGrowthTarget, ours) : std::string("-");
    const double mrays = double(rays.rays) / (primary_ms * 1e3);
    char boxes_text[32] = "-", triangles_text[32] = "-";
    if (row.tested.boxes_tested > 0) {
      std::snprintf(boxes_text, sizeof boxes_text, "%.1f",
                    double(row.tested.boxes_tested) / double(rays.rays));
      std::snprintf(triangles_text, sizeof triangles_text, "%.1f",
                    double(row.tested.triangles_tested) / double(rays.rays));
    }
    std::printf("| %s | %s | %zu | %s | %s | %s | %s | %.2f | %.1f | %s | %s | %s | %s | %s |\n",
                row.kind->name, scene_labels[row.scene], scenes[row.scene]->triangle_count(),
                sequential_text.c_str(), parallel_text.c_str(),
                with_target(per_triangle, "%.1f", kBytesPerTriangleTarget, ours).c_str(),
                row.packets ? "4x2 packets" : "one by one", primary_ms, mrays, embree_text,
                boxes_text, triangles_text, hits_text, growth_text.c_str());
    for (int mode = 0; mode < 2; ++mode) {
      const std::vector<double>& samples =
          mode == 0 ? row.sequential_build_ms : row.parallel_build_ms;
      if (samples.empty()) continue;
      csv << "growth-build," << scene_labels[row.scene] << "," << row.kind->name << ","
          << (mode == 0 ? "sequential" : "parallel") << "," << threads << ",,," << samples.size()
          << "," << best(samples) << "," << median(samples) << ",,,," << (row.same_tree ? 0 : 1)
          << ",,," << per_triangle << ",\n";
    }
    csv << "growth-primary," << scene_labels[row.scene] << "," << row.kind->name << ",tiles,"
        << threads << "," << settings.width << "," << settings.height << ","
        << row.primary_ms.size() << "," << primary_ms << "," << median(row.primary_ms) << ","
        << growth << "," << mrays << "," << rays.rays << "," << row.differing_hits << ",,,"
        << per_triangle << "," << (embree ? primary_ms / best(embree->primary_ms) : 0.0) << "\n";
  }
  std::printf(
      "\nTargets (issue 5, on a 2-core AVX2 machine): SAH build at most %.1f ms for "
      "CornellBox-Water and %.0f ms for 1,000,000 triangles on 2 threads (Embree's own: 1.3 ms / "
      "228 ms); BVH nodes plus triangle data at most %.0f bytes a triangle; primary rays at 1M "
      "triangles at most %.1fx the time at 7,088. Build times include the leaf-ordered triangle "
      "arrays; the growth column is this row's primary ms over the same structure's alone.\n\n",
      kSmallBuildTargetMs, kLargeBuildTargetMs, kBytesPerTriangleTarget, kGrowthTarget);

  std::printf(
      "### Where the growth goes: the packets split by whether a ray of theirs ends on the "
      "sphere (k-best of %d, %d thread%s)\n\n",
      options.k, threads, threads == 1 ? "" : "s");
  std::printf("| structure | packets | count | primary ms alone | primary ms + sphere | ratio |\n");
  std::printf("|---|---|---:|---:|---:|---:|\n");
  const char* group_labels[2] = {"miss the sphere", "reach the sphere"};
  for (const Row& alone : rows) {
    if (alone.scene != 0) continue;
    const Row* with_sphere = find_row(alone.kind->name, 1);
    for (int g = 0; g < 2; ++g) {
      if (groups[g].empty()) continue;
      const double alone_ms = best(alone.group_ms[g]);
      const double sphere_ms = best(with_sphere->group_ms[g]);
      std::printf("| %s | %s | %zu | %.2f | %.2f | %.2fx |\n", alone.kind->name, group_labels[g],
                  groups[g].size(), alone_ms, sphere_ms, sphere_ms / alone_ms);
    }
  }
  std::printf("\n");
  return all_match;
}

}  // namespace tracelab
