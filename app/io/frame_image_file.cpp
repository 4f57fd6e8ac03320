#include "app/io/frame_image_file.h"

#include "tracer/image/image_format.h"

namespace tracelab {

void write_frame_image(const std::string& path, const tracer::FloatImage& linear,
                       const tracer::Image* encoded, const tracer::ToneMapping& tone) {
  if (tracer::holds_float_image(tracer::image_format_of(path)))
    tracer::write_float_image(linear, path);
  else if (encoded && tone.is_default())
    tracer::write_png(*encoded, path);
  else
    tracer::write_png(tracer::tone_map(linear, tone), path);
}

}  // namespace tracelab
