#pragma once
// One frame rendered by every rank of a group (row_bands.h says who renders
// which rows), put together on rank 0: each rank renders all samples of its
// pixels as one process would (Renderer::render_region), so rank 0 only
// places the rows it receives and adds no floats across ranks. The frame is
// the one-process frame bit for bit, for any number of ranks.
// A rank that fails tells rank 0, which throws its message; a rank that
// goes silent (killed, its host gone) for silence_limit() makes rank 0
// throw rather than wait for ever.
#include "app/distributed/process_group.h"
#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/render/renderer.h"

namespace tracelab {

struct DistributedFrame {
  // Rank 0: the frame; the other ranks: empty.
  tracer::FloatImage linear;  // each pixel's linear radiance
  tracer::Image image;        // its bytes, as Renderer::render encodes them
  // Rank 0: rays, traversal counts, CPU time and threads summed over the
  // ranks; render_ms is rank 0's wall time for the whole frame.
  tracer::FrameStats stats;
  int processes = 1;
  // Rank 0, with more than one process: the time it spent placing received
  // rows (the reduction), and waiting for the others once its own rows were
  // done (the imbalance).
  double place_ms = 0.0;
  double wait_ms = 0.0;
};

// Every rank calls it with the same settings, on a renderer of the same
// scene. Validates and builds on each rank before any rank renders (bad
// settings throw InputError everywhere alike). Progress on rank 0's stderr
// when `progress`. Throws RenderError when a rank fails or goes silent.
DistributedFrame render_distributed(ProcessGroup& group, tracer::Renderer& renderer,
                                    const tracer::RenderSettings& settings, bool progress);

// The bytes Renderer::render stores for these radiances: encode_channel on
// each channel, alpha 255.
tracer::Image encode_frame(const tracer::FloatImage& linear);

}  // namespace tracelab
