#pragma once
// `tracelab bench --tables load`: how long each scene format takes to read.
// The bench scene is written as glTF (.gltf + .bin, .glb) and PLY (ASCII,
// binary little- and big-endian) into a temporary folder; every file is read
// once and checked against the scene (same triangles; the binary formats bit
// for bit) before any time is taken; then the formats are read round-robin,
// k times each, so a busy machine slows them alike. Reported: best and median
// ms, and the best per million triangles.
#include <memory>
#include <ostream>

#include "tracer/scene/scene.h"

namespace tracelab {

struct LoadBenchOptions {
  int k = 5;                     // reads per format
  double budget_seconds = 60.0;  // no further round starts after this long (one always runs)
};

// Prints the table on stdout and appends CSV rows to csv. False when a
// format read back other triangles than the scene's.
bool run_load_table(const tracer::Scene& scene, const LoadBenchOptions& options, std::ostream& csv);

}  // namespace tracelab
