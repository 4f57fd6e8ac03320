#pragma once
// Reads the window's back buffer into an Image (row 0 the top), for the
// window screenshot: call it after drawing and before the buffer swap.
#include "tracer/image/image.h"

namespace tracelab::display {

tracer::Image read_back_buffer(int width, int height);

}  // namespace tracelab::display
