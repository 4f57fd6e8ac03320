#pragma once
// Where `render` writes its frame: every output goes through write_frame,
// which picks the writer by the file's extension, so a new format is one
// more case here.
#include <string>

#include "tracer/image/float_image.h"
#include "tracer/image/image.h"

namespace tracelab {

// .pfm: the linear radiance as PFM (the float frame, before clamping and
// gamma); anything else: the encoded bytes as PNG. Written atomically;
// throws OutputError naming the path.
void write_frame(const tracer::FloatImage& linear, const tracer::Image& encoded,
                 const std::string& path);

}  // namespace tracelab
