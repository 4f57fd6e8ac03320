#include "app/bench/frame_breakdown_bench.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "app/bench/bench_clock.h"
#include "tracer/base/thread_cpu_time.h"
#include "tracer/geometry/camera.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/render/renderer.h"
#include "tracer/schedule/scheduler.h"

namespace tracelab {
namespace {

// What a timed loop leaves behind so the compiler keeps the work it times.
// One store per rectangle row, never per ray.
volatile uint32_t g_sink = 0;

// One timed run: wall-clock ms, and the CPU ms of the threads that ran it
// (their thread clocks around each rectangle, summed), which other
// processes' load inflates far less.
struct PhaseTime {
  double wall_ms = 0.0;
  double cpu_ms = 0.0;
};
using PhaseSamples = std::vector<PhaseTime>;

double best(const PhaseSamples& samples, double PhaseTime::*clock) {
  double ms = samples.empty() ? 0.0 : samples[0].*clock;
  for (const PhaseTime& t : samples) ms = std::min(ms, t.*clock);
  return ms;
}
double median(const PhaseSamples& samples, double PhaseTime::*clock) {
  if (samples.empty()) return 0.0;
  std::vector<double> ms;
  for (const PhaseTime& t : samples) ms.push_back(t.*clock);
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// The rays of a row's calls of one kind: consecutive in the record.
struct RayRange {
  size_t first = 0, end = 0;
};
RayRange rays_of(const RecordedCalls& calls, const RecordedRow& row, RayUse use) {
  const size_t u = size_t(use);
  if (row.first_call[u] == row.end_call[u]) return {};
  const RayCall& last = calls.calls[row.end_call[u] - 1];
  return {calls.calls[row.first_call[u]].first, last.first + last.count};
}

tracer::RayPacket packet_of(const tracer::Ray* rays, int count) {
  tracer::RayPacket packet;
  std::copy(rays, rays + count, packet.rays);
  packet.count = count;
  return packet;
}

// Where the answers of a check run go: hits for closest-hit rays, 0/1 for
// shadow rays, indexed as the recorded rays.
struct Answers {
  std::vector<tracer::Hit> hits;
  std::vector<uint8_t> occluded;
};

// One stage's column: its renderer, a scheduler of the frame's kind and
// threads (its own pool, idle but while a phase runs), the record and what
// each phase needs.
struct StageRun {
  const tracer::StagePreset* stage = nullptr;
  tracer::RenderSettings settings;
  std::unique_ptr<tracer::Renderer> renderer;
  std::unique_ptr<tracer::Scheduler> scheduler;
  RecordedRays rays;
  tracer::FloatImage colours;  // the frame's linear radiance: what accumulation encodes
  std::optional<tracer::Camera> camera;
  bool primary_packets = false;  // every primary call of the recording was a packet
  tracer::Image image;           // accumulation's output
  tracer::FloatImage linear;     // accumulation's float store (keep_linear)
  std::array<PhaseSamples, kFramePhases> samples;
  std::array<PhaseSamples, 4> grouped_samples;  // secondary single, packets; shadow single, packets
  double spent_ms = 0.0;
};

// Runs job on every rectangle the scheduler gives the frame, timed.
PhaseTime run_rects(StageRun& run, const tracer::RectJob& job) {
  std::mutex cpu_mutex;
  double cpu_ms = 0.0;
  const double start = now_ms();
  run.scheduler->run(run.settings.width, run.settings.height, [&](const tracer::PixelRect& rect) {
    const double cpu_start = tracer::thread_cpu_ms();
    job(rect);
    const double cpu = tracer::thread_cpu_ms() - cpu_start;
    const std::lock_guard lock(cpu_mutex);
    cpu_ms += cpu;
  });
  return {now_ms() - start, cpu_ms};
}

// Runs job on every row of every rectangle the scheduler gives the frame.
PhaseTime for_each_rect_row(StageRun& run, const std::function<void(int x0, int x1, int y)>& job) {
  return run_rects(run, [&](const tracer::PixelRect& rect) {
    for (int y = rect.y0; y < rect.y1; ++y) job(rect.x0, rect.x1, y);
  });
}

// Each pixel's camera ray, as the frame makes them: in the 4x2 bands of
// trace_primary_band when its primary calls were packets, else pixel by
// pixel (spp rays a pixel for a sampled frame, without the jitter).
PhaseTime time_ray_generation(StageRun& run) {
  const tracer::Camera& camera = *run.camera;
  const int spp = run.settings.spp;
  return run_rects(run, [&](const tracer::PixelRect& rect) {
    uint32_t sink = 0;
    if (run.primary_packets) {
      for (int y = rect.y0; y < rect.y1; y += 2) {
        const int rows = std::min(2, rect.y1 - y);
        for (int x0 = rect.x0; x0 < rect.x1; x0 += 4) {
          const int columns = std::min(4, rect.x1 - x0);
          tracer::RayPacket packet;
          for (int row = 0; row < rows; ++row)
            for (int column = 0; column < columns; ++column)
              packet.rays[packet.count++] = camera.primary_ray(x0 + column, y + row);
          sink += uint32_t(packet.rays[packet.count - 1].direction.x > 0.0f);
        }
      }
    } else {
      for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x)
          for (int sample = 0; sample < spp; ++sample)
            sink += uint32_t(camera.primary_ray(x, y).direction.x > 0.0f);
    }
    g_sink = sink;
  });
}

// The recorded calls of one kind, each with the grouping the frame used,
// each rectangle row's calls on that row.
PhaseTime time_traversal(StageRun& run, RayUse use) {
  const tracer::Accel& accel = run.renderer->accelerator();
  const RecordedCalls& calls = run.rays.of(use);
  const bool shadow = use == RayUse::shadow;
  std::atomic<size_t> rows_replayed{0};
  const PhaseTime time = for_each_rect_row(run, [&](int x0, int, int y) {
    const RecordedRow* row = run.rays.row(x0, y);
    if (!row) return;
    rows_replayed.fetch_add(1, std::memory_order_relaxed);
    tracer::TraversalCounters counters;
    uint32_t sink = 0;
    for (size_t i = row->first_call[size_t(use)]; i < row->end_call[size_t(use)]; ++i) {
      const RayCall& call = calls.calls[i];
      const tracer::Ray* rays = &calls.rays[call.first];
      if (call.packet) {
        const tracer::RayPacket packet = packet_of(rays, call.count);
        if (shadow) {
          sink += accel.occluded_packet(packet, counters);
        } else {
          tracer::Hit hits[tracer::RayPacket::kSize];
          accel.closest_hit_packet(packet, hits, counters);
          sink += hits[0].triangle;
        }
      } else {
        sink += shadow ? uint32_t(accel.occluded(*rays, counters))
                       : accel.closest_hit(*rays, counters).triangle;
      }
    }
    g_sink = sink;
  });
  if (rows_replayed.load() != run.rays.rows.size())
    throw std::logic_error("bench frame: the scheduler's rectangles are not the recorded frame's");
  return time;
}

// The frame's per-pixel output: the float store where the frame keeps one,
// encode_channel of each channel into the RGBA image.
PhaseTime time_accumulation(StageRun& run, bool keep_linear) {
  tracer::Image& image = run.image;
  return run_rects(run, [&](const tracer::PixelRect& rect) {
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x) {
        const glm::vec3 colour = run.colours.at(x, y);
        if (keep_linear) run.linear.at(x, y) = colour;
        uint8_t* out = image.pixel(x, y);
        out[0] = tracer::encode_channel(colour.r);
        out[1] = tracer::encode_channel(colour.g);
        out[2] = tracer::encode_channel(colour.b);
        out[3] = 255;
      }
  });
}

PhaseTime time_frame(StageRun& run, bool keep_linear) {
  tracer::Image image;
  const tracer::FrameStats stats = run.renderer->render(run.settings, image, nullptr, nullptr,
                                                        keep_linear ? &run.linear : nullptr);
  return {stats.render_ms, stats.cpu_ms};
}

// The recorded rays of one kind in frame order, each rectangle row's rays on
// that row: one by one, or 8 consecutive ones a call. answers, when given,
// receive each ray's answer.
PhaseTime time_grouped(StageRun& run, RayUse use, bool packets, Answers* answers) {
  const tracer::Accel& accel = run.renderer->accelerator();
  const RecordedCalls& calls = run.rays.of(use);
  const bool shadow = use == RayUse::shadow;
  if (answers) {
    answers->hits.assign(shadow ? 0 : calls.rays.size(), tracer::Hit{});
    answers->occluded.assign(shadow ? calls.rays.size() : 0, 0);
  }
  return for_each_rect_row(run, [&](int x0, int, int y) {
    const RecordedRow* row = run.rays.row(x0, y);
    if (!row) return;
    const RayRange range = rays_of(calls, *row, use);
    tracer::TraversalCounters counters;
    uint32_t sink = 0;
    const size_t step = packets ? size_t(tracer::RayPacket::kSize) : 1;
    for (size_t first = range.first; first < range.end; first += step) {
      const int count = int(std::min(step, range.end - first));
      const tracer::Ray* rays = &calls.rays[first];
      if (shadow) {
        const uint32_t mask = packets ? accel.occluded_packet(packet_of(rays, count), counters)
                                      : uint32_t(accel.occluded(*rays, counters));
        sink += mask;
        if (answers)
          for (int lane = 0; lane < count; ++lane)
            answers->occluded[first + size_t(lane)] = uint8_t((mask >> lane) & 1u);
      } else {
        tracer::Hit hits[tracer::RayPacket::kSize];
        if (packets)
          accel.closest_hit_packet(packet_of(rays, count), hits, counters);
        else
          hits[0] = accel.closest_hit(*rays, counters);
        sink += hits[0].triangle;
        if (answers) std::copy(hits, hits + count, answers->hits.begin() + std::ptrdiff_t(first));
      }
    }
    g_sink = sink;
  });
}

long differing(const Answers& got, const Answers& want) {
  long n = 0;
  for (size_t i = 0; i < got.hits.size(); ++i)
    n += tracer::same_bits(got.hits[i], want.hits[i]) ? 0 : 1;
  for (size_t i = 0; i < got.occluded.size(); ++i) n += got.occluded[i] != want.occluded[i];
  return n;
}

// One round of every timed part of a stage, in a fixed order.
void time_round(StageRun& run, bool keep_linear) {
  const auto time = [&](FramePhase phase, PhaseTime t) { run.samples[size_t(phase)].push_back(t); };
  const double start = now_ms();
  time(FramePhase::ray_generation, time_ray_generation(run));
  time(FramePhase::primary_traversal, time_traversal(run, RayUse::primary));
  time(FramePhase::shadow_traversal, time_traversal(run, RayUse::shadow));
  time(FramePhase::secondary_traversal, time_traversal(run, RayUse::secondary));
  time(FramePhase::accumulation, time_accumulation(run, keep_linear));
  time(FramePhase::frame, time_frame(run, keep_linear));
  run.grouped_samples[0].push_back(time_grouped(run, RayUse::secondary, false, nullptr));
  run.grouped_samples[1].push_back(time_grouped(run, RayUse::secondary, true, nullptr));
  run.grouped_samples[2].push_back(time_grouped(run, RayUse::shadow, false, nullptr));
  run.grouped_samples[3].push_back(time_grouped(run, RayUse::shadow, true, nullptr));
  run.spent_ms += now_ms() - start;
}

std::vector<const tracer::StagePreset*> default_stages() {
  std::vector<const tracer::StagePreset*> stages;
  for (const char* name : {"wide", "embree"})
    if (const tracer::StagePreset* stage = tracer::find_stage(name))
      if (tracer::find_accel(stage->accel)) stages.push_back(stage);
  return stages;
}

FrameBreakdownColumn summarise(const StageRun& run) {
  FrameBreakdownColumn column;
  column.stage = run.stage;
  column.runs = int(run.samples[size_t(FramePhase::frame)].size());
  double others_best = 0.0, others_median = 0.0, others_cpu = 0.0;
  for (int p = 0; p < kFramePhases; ++p) {
    if (FramePhase(p) == FramePhase::shading) continue;
    column.best_ms[p] = best(run.samples[p], &PhaseTime::wall_ms);
    column.median_ms[p] = median(run.samples[p], &PhaseTime::wall_ms);
    column.best_cpu_ms[p] = best(run.samples[p], &PhaseTime::cpu_ms);
    if (FramePhase(p) != FramePhase::frame) {
      others_best += column.best_ms[p];
      others_median += column.median_ms[p];
      others_cpu += column.best_cpu_ms[p];
    }
  }
  const size_t frame = size_t(FramePhase::frame), shading = size_t(FramePhase::shading);
  column.best_ms[shading] = column.best_ms[frame] - others_best;
  column.median_ms[shading] = column.median_ms[frame] - others_median;
  column.best_cpu_ms[shading] = column.best_cpu_ms[frame] - others_cpu;
  for (int p = 0; p < kFramePhases; ++p) {
    column.share[p] =
        column.best_ms[frame] > 0 ? 100.0 * column.best_ms[p] / column.best_ms[frame] : 0.0;
    column.cpu_share[p] = column.best_cpu_ms[frame] > 0
                              ? 100.0 * column.best_cpu_ms[p] / column.best_cpu_ms[frame]
                              : 0.0;
  }
  for (int u = 0; u < kRayUses; ++u) {
    column.recorded_rays[u] = run.rays.uses[u].rays.size();
    column.grouping[u] = describe_grouping(run.rays.uses[u]);
  }
  column.frame_rays = run.rays.frame.rays;
  column.secondary.rays = run.rays.of(RayUse::secondary).rays.size();
  column.secondary.single_ms = best(run.grouped_samples[0], &PhaseTime::wall_ms);
  column.secondary.packet_ms = best(run.grouped_samples[1], &PhaseTime::wall_ms);
  column.shadow.rays = run.rays.of(RayUse::shadow).rays.size();
  column.shadow.single_ms = best(run.grouped_samples[2], &PhaseTime::wall_ms);
  column.shadow.packet_ms = best(run.grouped_samples[3], &PhaseTime::wall_ms);
  column.secondary.single_cpu_ms = best(run.grouped_samples[0], &PhaseTime::cpu_ms);
  column.secondary.packet_cpu_ms = best(run.grouped_samples[1], &PhaseTime::cpu_ms);
  column.shadow.single_cpu_ms = best(run.grouped_samples[2], &PhaseTime::cpu_ms);
  column.shadow.packet_cpu_ms = best(run.grouped_samples[3], &PhaseTime::cpu_ms);
  return column;
}

// Milliseconds with 3 significant digits or more: 174.2, 12.3, 0.812.
std::string ms_text(double ms) {
  char text[32];
  std::snprintf(text, sizeof text,
                std::fabs(ms) >= 10.0  ? "%.1f"
                : std::fabs(ms) >= 1.0 ? "%.2f"
                                       : "%.3f",
                ms);
  return text;
}

std::string ratio(double single_ms, double packet_ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2fx", packet_ms > 0 ? single_ms / packet_ms : 0.0);
  return text;
}

}  // namespace

std::string describe_grouping(const RecordedCalls& calls) {
  size_t singles = 0;
  std::map<int, size_t, std::greater<int>> packets;  // size -> calls, largest first
  for (const RayCall& call : calls.calls) {
    if (call.packet)
      ++packets[call.count];
    else
      ++singles;
  }
  std::string text;
  const auto add = [&text](const std::string& part) { text += (text.empty() ? "" : " + ") + part; };
  for (const auto& [size, n] : packets)
    add(std::to_string(n) + (n == 1 ? " packet of " : " packets of ") + std::to_string(size));
  if (singles > 0 || text.empty())
    add(std::to_string(singles) + (singles == 1 ? " single ray" : " single rays"));
  return text;
}

FrameBreakdown run_frame_breakdown_table(std::shared_ptr<const tracer::Scene> scene,
                                         const tracer::RenderSettings& settings,
                                         const FrameBreakdownOptions& options, std::ostream& csv) {
  const std::vector<const tracer::StagePreset*> stages =
      options.stages.empty() ? default_stages() : options.stages;
  FrameBreakdown result;
  std::vector<StageRun> runs;
  for (const tracer::StagePreset* stage : stages) {
    std::fprintf(stderr, "bench frame: recording %s's frame\n", stage->name);
    StageRun run;
    run.stage = stage;
    run.settings = settings;
    run.settings.accel = stage->accel;
    run.settings.scheduler = stage->scheduler;
    run.renderer = std::make_unique<tracer::Renderer>(scene);
    run.rays = record_frame(*run.renderer, run.settings, &run.colours);
    run.scheduler =
        tracer::find_scheduler(run.settings.scheduler)->make(run.settings.resolved_threads());
    run.camera.emplace(run.renderer->camera_for(run.settings), run.settings.width,
                       run.settings.height);
    const RecordedCalls& primary = run.rays.of(RayUse::primary);
    run.primary_packets =
        !primary.calls.empty() && std::all_of(primary.calls.begin(), primary.calls.end(),
                                              [](const RayCall& call) { return call.packet; });
    run.image = tracer::Image(run.settings.width, run.settings.height);
    run.linear = tracer::FloatImage(run.settings.width, run.settings.height);
    runs.push_back(std::move(run));
  }

  // Warm-up, and the packets' answers against the single rays'.
  std::vector<long> differing_secondary, differing_shadow;
  for (StageRun& run : runs) {
    const bool exact = tracer::find_accel(run.settings.accel)->exact;
    Answers single, grouped;
    time_grouped(run, RayUse::secondary, false, &single);
    time_grouped(run, RayUse::secondary, true, &grouped);
    differing_secondary.push_back(differing(grouped, single));
    time_grouped(run, RayUse::shadow, false, &single);
    time_grouped(run, RayUse::shadow, true, &grouped);
    differing_shadow.push_back(differing(grouped, single));
    if (exact && (differing_secondary.back() != 0 || differing_shadow.back() != 0))
      result.answers_match = false;
    time_ray_generation(run);
    for (RayUse use : {RayUse::primary, RayUse::shadow, RayUse::secondary})
      time_traversal(run, use);
    time_accumulation(run, options.keep_linear);
    time_frame(run, options.keep_linear);
  }
  for (int round = 0; round < options.k; ++round)
    for (StageRun& run : runs) {
      if (round > 0 && run.spent_ms > options.budget_seconds * 1e3) continue;
      std::fprintf(stderr, "\rbench frame: round %d/%d, %-12s", round + 1, options.k,
                   run.stage->name);
      std::fflush(stderr);
      time_round(run, options.keep_linear);
    }
  std::fprintf(stderr, "\n");
  for (size_t i = 0; i < runs.size(); ++i) {
    result.columns.push_back(summarise(runs[i]));
    result.columns.back().secondary.differing = differing_secondary[i];
    result.columns.back().shadow.differing = differing_shadow[i];
  }

  const int threads = settings.resolved_threads();
  std::printf(
      "\n### Where the frame's time goes (%dx%d Whitted frame, k-best of %d, %d thread%s; "
      "each phase alone on the frame's scheduler)\n\n",
      settings.width, settings.height, options.k, threads, threads == 1 ? "" : "s");
  std::printf("| phase |");
  for (const FrameBreakdownColumn& c : result.columns)
    std::printf(" %s ms | share | CPU ms | CPU share |", c.stage->name);
  std::printf("\n|---|");
  for (size_t i = 0; i < result.columns.size(); ++i) std::printf("---:|---:|---:|---:|");
  std::printf("\n");
  for (int p = 0; p < kFramePhases; ++p) {
    std::printf("| %s |", kFramePhaseLabels[p]);
    for (const FrameBreakdownColumn& c : result.columns)
      std::printf(" %s | %.1f%% | %s | %.1f%% |", ms_text(c.best_ms[p]).c_str(), c.share[p],
                  ms_text(c.best_cpu_ms[p]).c_str(), c.cpu_share[p]);
    std::printf("\n");
  }
  std::printf(
      "\nEach phase alone, k-best, round-robin with the others and the other stages: wall "
      "ms, and CPU ms (the threads' CPU clocks around each rectangle, summed: less inflated "
      "by other processes' load; the frame's is FrameStats::cpu_ms). Ray "
      "generation: each pixel's camera ray, made as the frame makes them. Traversal: the frame's "
      "recorded calls of that kind replayed with the frame's grouping, each rectangle row's calls "
      "on that row. Accumulation and encoding: encode_channel of each channel into the RGBA "
      "image%s; shading is the remainder: the frame minus the other phases, so it also carries "
      "what running them together costs or saves (caches warm differently when a phase runs "
      "alone); a remainder near zero or below says the phases alone cost more than inside "
      "the frame, whose own split a sampling profiler gives (docs/design/bench.md).\n\n",
      options.keep_linear ? " and the float image store" : " (the frame keeps no float image)");
  std::printf("Grouping (read off the recording):\n");
  for (const FrameBreakdownColumn& c : result.columns) {
    std::printf("- %s (%s, %s):", c.stage->name, c.stage->accel, c.stage->scheduler);
    for (int u = 0; u < kRayUses; ++u)
      std::printf("%s %s %s", u == 0 ? "" : ";", kRayUseNames[u], c.grouping[u].c_str());
    const bool same = c.recorded_rays[0] == c.frame_rays.primary &&
                      c.recorded_rays[1] == c.frame_rays.shadow &&
                      c.recorded_rays[2] == c.frame_rays.secondary;
    std::printf(" (%zu + %zu + %zu rays recorded, %s)\n", c.recorded_rays[0], c.recorded_rays[1],
                c.recorded_rays[2], same ? "the frame's counts" : "NOT the frame's counts");
  }

  std::printf("\n### Secondary and shadow rays: 8 at a time in frame order against one by one\n\n");
  std::printf(
      "| stage | secondary rays | one by one CPU ms | packets of 8 CPU ms | speedup (CPU; wall) "
      "| shadow rays | one by one CPU ms | packets of 8 CPU ms | speedup (CPU; wall) | packet "
      "answers |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  const auto speedups = [](const GroupedRays& g) {
    return ratio(g.single_cpu_ms, g.packet_cpu_ms) + "; " + ratio(g.single_ms, g.packet_ms);
  };
  for (const FrameBreakdownColumn& c : result.columns) {
    const bool exact = tracer::find_accel(c.stage->accel)->exact;
    const long n = c.secondary.differing + c.shadow.differing;
    char answers[96];
    if (n == 0)
      std::snprintf(answers, sizeof answers, "same bits");
    else
      std::snprintf(answers, sizeof answers, "%s: %ld rays differ", exact ? "DIFFER" : "not exact",
                    n);
    std::printf("| %s | %zu | %s | %s | %s | %zu | %s | %s | %s | %s |\n", c.stage->name,
                c.secondary.rays, ms_text(c.secondary.single_cpu_ms).c_str(),
                ms_text(c.secondary.packet_cpu_ms).c_str(), speedups(c.secondary).c_str(),
                c.shadow.rays, ms_text(c.shadow.single_cpu_ms).c_str(),
                ms_text(c.shadow.packet_cpu_ms).c_str(), speedups(c.shadow).c_str(), answers);
  }
  std::printf(
      "\nThe recorded rays, each rectangle row's on that row: one by one (closest_hit, occluded) "
      "or 8 consecutive ones a call (closest_hit_packet, occluded_packet; a structure without a "
      "packet kernel answers those one by one). Answers: the packets' against the single rays'.\n");

  // CSV, in the bench's columns: the phase's share is best_ms over the
  // frame row's best_ms; ratio_to_embree compares the same phase. The
  // frame-cpu-* rows give the CPU ms in best_ms.
  const FrameBreakdownColumn* embree = nullptr;
  for (const FrameBreakdownColumn& c : result.columns)
    if (std::string(c.stage->accel) == "embree") embree = &c;
  for (const FrameBreakdownColumn& c : result.columns) {
    const auto row = [&](const std::string& name, double best_ms, double median_ms, size_t rays,
                         long differing_rays, double embree_ms) {
      csv << "frame-" << name << "," << c.stage->name << "," << c.stage->accel << ","
          << c.stage->scheduler << "," << threads << "," << settings.width << "," << settings.height
          << "," << c.runs << "," << best_ms << ",";
      if (!std::isnan(median_ms)) csv << median_ms;  // none for the grouped rays
      csv << ",," << (rays > 0 && best_ms > 0 ? double(rays) / (best_ms * 1e3) : 0.0) << "," << rays
          << "," << differing_rays << ",,,," << (embree_ms > 0 ? best_ms / embree_ms : 0.0) << "\n";
    };
    const double kNoMedian = std::nan("");
    for (int p = 0; p < kFramePhases; ++p) {
      size_t rays = 0;
      if (p >= int(FramePhase::primary_traversal) && p <= int(FramePhase::secondary_traversal))
        rays = c.recorded_rays[p == int(FramePhase::primary_traversal)  ? 0
                               : p == int(FramePhase::shadow_traversal) ? 1
                                                                        : 2];
      if (FramePhase(p) == FramePhase::frame) rays = c.frame_rays.total();
      row(kFramePhaseNames[p], c.best_ms[p], c.median_ms[p], rays, 0,
          embree ? embree->best_ms[p] : 0.0);
      row(std::string("cpu-") + kFramePhaseNames[p], c.best_cpu_ms[p], kNoMedian, rays, 0,
          embree ? embree->best_cpu_ms[p] : 0.0);
    }
    row("secondary-single", c.secondary.single_ms, kNoMedian, c.secondary.rays, 0,
        embree ? embree->secondary.single_ms : 0.0);
    row("secondary-packets8", c.secondary.packet_ms, kNoMedian, c.secondary.rays,
        c.secondary.differing, embree ? embree->secondary.packet_ms : 0.0);
    row("shadow-single", c.shadow.single_ms, kNoMedian, c.shadow.rays, 0,
        embree ? embree->shadow.single_ms : 0.0);
    row("shadow-packets8", c.shadow.packet_ms, kNoMedian, c.shadow.rays, c.shadow.differing,
        embree ? embree->shadow.packet_ms : 0.0);
  }
  return result;
}

}  // namespace tracelab
