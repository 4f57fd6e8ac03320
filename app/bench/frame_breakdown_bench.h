#pragma once
// `tracelab bench --tables frame`: where the Whitted frame's time goes
// (issue 14). Each stage's frame is recorded once through a wrapper around
// its structure (recorded_rays.h), with the grouping the frame used (single
// rays or packets, per kind); then each phase runs alone on a scheduler of
// the frame's kind and threads, over the frame's own rectangles, k-best and
// round-robin with the other phases and stages:
//   ray generation       each pixel's camera ray, made as the frame makes them
//                        (4x2 bands when its primary calls were packets)
//   primary, shadow and  the recorded calls of that kind, replayed with the
//   secondary traversal  frame's grouping, each rectangle row's calls on it
//   accumulation and     encode_channel of each channel into the RGBA image,
//   encoding             and the float store when the frame keeps one
//   frame                Renderer::render
//   shading              the remainder: frame minus the phases above
// A second table traces the recorded secondary and shadow rays 8 at a time
// in frame order (closest_hit_packet, occluded_packet) against one by one:
// whether the frame should group them. Exact structures must give the
// single rays' answers bit for bit.
#include <array>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/bench/recorded_rays.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/scene.h"

namespace tracelab {

enum class FramePhase {
  ray_generation,
  primary_traversal,
  shadow_traversal,
  secondary_traversal,
  shading,
  accumulation,
  frame
};
inline constexpr int kFramePhases = 7;
// The table's row labels and the CSV's names, in FramePhase order.
inline constexpr const char* kFramePhaseLabels[kFramePhases] = {"ray generation",
                                                                "primary traversal",
                                                                "shadow traversal",
                                                                "secondary traversal",
                                                                "shading (remainder)",
                                                                "accumulation and encoding",
                                                                "frame"};
inline constexpr const char* kFramePhaseNames[kFramePhases] = {
    "ray_generation", "primary", "shadow", "secondary", "shading", "accumulation", "frame"};

struct FrameBreakdownOptions {
  int k = 8;                      // timed rounds
  double budget_seconds = 120.0;  // per stage: no further rounds start for it after this long
  // The columns; none: the wide and embree stages (embree when built).
  std::vector<const tracer::StagePreset*> stages;
  bool keep_linear = false;  // the frame also stores its float image (Renderer::render's linear)
};

// Packets of 8 in frame order against one by one, for one kind of ray.
struct GroupedRays {
  size_t rays = 0;
  double single_ms = 0.0;      // closest_hit / occluded, each ray alone
  double packet_ms = 0.0;      // closest_hit_packet / occluded_packet, 8 consecutive rays a call
  double single_cpu_ms = 0.0;  // the same runs' CPU time, summed over the threads
  double packet_cpu_ms = 0.0;
  long differing = 0;  // rays whose packet answer differs from their single answer
};

struct FrameBreakdownColumn {
  const tracer::StagePreset* stage = nullptr;
  int runs = 0;                                // timed rounds it took part in
  std::array<double, kFramePhases> best_ms{};  // shading: the frame's minus the others'
  std::array<double, kFramePhases> median_ms{};
  std::array<double, kFramePhases> share{};  // percent of the frame's best
  // The same from the threads' CPU time (summed over them), which other
  // processes' load inflates far less than wall time.
  std::array<double, kFramePhases> best_cpu_ms{};
  std::array<double, kFramePhases> cpu_share{};
  std::array<size_t, kRayUses> recorded_rays{};
  tracer::RayCounts frame_rays;  // the recording frame's FrameStats
  // Per kind, how the frame asked for its rays, read off the recording:
  // "98304 packets of 8", "1256504 single rays", or both joined by " + ".
  std::array<std::string, kRayUses> grouping;
  GroupedRays secondary, shadow;
};

struct FrameBreakdown {
  std::vector<FrameBreakdownColumn> columns;
  bool answers_match = true;  // every exact structure's packets gave the single rays' answers
};

// Prints both tables on stdout and appends CSV rows to csv.
FrameBreakdown run_frame_breakdown_table(std::shared_ptr<const tracer::Scene> scene,
                                         const tracer::RenderSettings& settings,
                                         const FrameBreakdownOptions& options, std::ostream& csv);

// "98304 packets of 8 + 12 packets of 4", "925564 single rays": how calls
// grouped their rays.
std::string describe_grouping(const RecordedCalls& calls);

}  // namespace tracelab
