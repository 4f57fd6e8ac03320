#pragma once
// What `render -o PATH` writes for a frame, by PATH's extension
// (tracer/image/image_format.h): .exr or .pfm get the linear float image,
// what a reference holds and what the frame's bytes were encoded from;
// anything else a PNG of the bytes tone mapped with `tone`, which with the
// default settings are the Renderer's own bytes. Written atomically; throws
// tracer::OutputError naming the path.
#include <string>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"
#include "tracer/image/tone_mapping.h"

namespace tracelab {

// encoded: the Renderer's bytes of linear, when there are any (else they are
// computed from linear).
void write_frame_image(const std::string& path, const tracer::FloatImage& linear,
                       const tracer::Image* encoded, const tracer::ToneMapping& tone);

}  // namespace tracelab
