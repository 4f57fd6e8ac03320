#pragma once
// `tracelab bench --tables rays`: Mrays/s per kind of ray. The Whitted frame's
// rays are recorded once (a sah frame through a recording wrapper,
// recorded_rays.h), split into primary, shadow and secondary (reflection and
// refraction), and each structure then traces each kind alone on the bench's
// threads: closest hits for primary and secondary rays, occlusion for shadow
// rays. The exact structures must give sah's answers bit for bit before a
// time is printed; Embree's agreement is reported.
#include <memory>
#include <ostream>

#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

struct RayKindsBenchOptions {
  int k = 8;                      // timed runs of each (structure, kind)
  double budget_seconds = 120.0;  // per structure: no further runs start after this long
};

// Prints the table on stdout and appends CSV rows to csv. False when an exact
// structure's answers differ from sah's.
bool run_ray_kinds_table(std::shared_ptr<const tracer::Scene> scene,
                         const tracer::RenderSettings& settings,
                         const RayKindsBenchOptions& options, std::ostream& csv);

}  // namespace tracelab
