#pragma once
// Everything the inspector shows for one pixel: its ray tree as a frame with
// these settings traces it (Renderer::trace_pixel), and every ray of it
// traced again through every structure (ray_tree_retrace.h), with the boxes
// each visited. `tracelab inspect` prints it; the viewer computes it on a
// thread of its own and shows it in its Inspector window.
#include <memory>
#include <vector>

#include "tracer/render/ray_tree.h"
#include "tracer/render/ray_tree_retrace.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracer {

struct PixelInspection {
  int x = 0, y = 0;  // from the image's top-left corner
  RenderSettings settings;
  RayTree tree;
  std::vector<StructureRetrace> structures;  // accel_kinds() order
  // The structure the frame traced with (settings.accel), or nullptr.
  const StructureRetrace* current() const;
};

// Throws InputError as Renderer::trace_pixel does (bad settings, a pixel
// outside the image).
PixelInspection inspect_pixel(std::shared_ptr<const Scene> scene, const RenderSettings& settings,
                              int x, int y);

}  // namespace tracer
