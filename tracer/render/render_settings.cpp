#include "tracer/render/render_settings.h"

#include "tracer/schedule/scheduler.h"

namespace tracer {

int RenderSettings::resolved_threads() const { return threads > 0 ? threads : hardware_threads(); }

}  // namespace tracer
