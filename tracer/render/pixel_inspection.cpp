#include "tracer/render/pixel_inspection.h"

#include "tracer/render/renderer.h"

namespace tracer {

const StructureRetrace* PixelInspection::current() const {
  for (const StructureRetrace& column : structures)
    if (settings.accel == column.kind->name) return &column;
  return nullptr;
}

PixelInspection inspect_pixel(std::shared_ptr<const Scene> scene, const RenderSettings& settings,
                              int x, int y) {
  PixelInspection inspection;
  inspection.x = x;
  inspection.y = y;
  inspection.settings = settings;
  Renderer renderer(scene);
  inspection.tree = renderer.trace_pixel(settings, x, y);
  inspection.structures = retrace_ray_tree(*scene, settings, inspection.tree);
  return inspection;
}

}  // namespace tracer
