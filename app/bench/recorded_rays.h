#pragma once
// The Whitted frame's rays, recorded the way the frame asked for them: a
// frame rendered by Renderer::render_through with a wrapper around its
// structure that keeps every call (closest_hit, closest_hit_packet, occluded,
// occluded_packet) with its rays. The benches replay them: each kind alone
// (the rays table) or each kind in the frame's own grouping on the frame's
// own rectangles (the frame table). Whatever grouping the frame uses, the
// record follows it, since it sees the calls the frame makes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tracer/geometry/ray.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"

namespace tracelab {

// Closest-hit calls whose rays all start at the camera's eye are primary (a
// pinhole camera: every primary ray starts there, no secondary ray does);
// the other closest-hit calls are secondary (reflection, refraction);
// occlusion calls are shadow rays.
enum class RayUse : uint8_t { primary, shadow, secondary };
inline constexpr int kRayUses = 3;
inline constexpr const char* kRayUseNames[kRayUses] = {"primary", "shadow", "secondary"};

// One call the frame made: rays [first, first + count) of its use's list.
struct RayCall {
  size_t first = 0;
  uint8_t count = 1;
  bool packet = false;  // closest_hit_packet or occluded_packet; else closest_hit or occluded
};

struct RecordedCalls {
  std::vector<tracer::Ray> rays;  // every call's rays, call after call
  std::vector<RayCall> calls;
};

// One row of one of the frame's rectangles (scheduler.h): the calls made
// while the frame rendered pixels [x0, x1) of row y. A 4x2 packet band is
// traced ahead of its first row, so its calls fall in that row.
struct RecordedRow {
  int x0 = 0, x1 = 0, y = 0;
  std::array<size_t, kRayUses> first_call{}, end_call{};  // per use: calls [first, end)
};

struct RecordedRays {
  std::array<RecordedCalls, kRayUses> uses;
  // Every rectangle row of the frame, in image order (by y, then x0), and
  // each use's calls in that order: deterministic whatever thread rendered
  // which rectangle.
  std::vector<RecordedRow> rows;
  tracer::FrameStats frame;  // the recording frame's stats (its rays)

  const RecordedCalls& of(RayUse use) const { return uses[size_t(use)]; }
  // The row of the rectangle starting at x0 in row y; nullptr if none.
  const RecordedRow* row(int x0, int y) const;
};

// Renders one frame with these settings through a recorder wrapped around
// renderer's structure (prepared here), on the settings' scheduler and
// threads, as Renderer::render would. linear, when given, receives the
// frame's linear radiance.
RecordedRays record_frame(tracer::Renderer& renderer, const tracer::RenderSettings& settings,
                          tracer::FloatImage* linear = nullptr);

}  // namespace tracelab
