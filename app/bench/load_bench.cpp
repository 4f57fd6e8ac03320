#include "app/bench/load_bench.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench/bench_clock.h"
#include "app/bench/scene_format_writers.h"
#include "app/io/k_best.h"
#include "tracer/scene/scene_reader.h"

namespace tracelab {
namespace {

struct Format {
  std::string name;
  std::string path;
  bool exact;  // reads back the very floats written (binary), else within float printing
  std::vector<double> samples_ms;
  uintmax_t bytes = 0;
};

// Same triangle count and corner positions (bitwise, or to 1e-6 relative for
// printed decimals).
bool same_triangles(const tracer::Scene& a, const tracer::Scene& b, bool exact) {
  if (a.triangle_count() != b.triangle_count()) return false;
  for (uint32_t id = 0; id < a.triangle_count(); ++id)
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 p = a.vertex(id, c), q = b.vertex(id, c);
      if (exact ? std::memcmp(&p, &q, sizeof p) != 0
                : glm::length(p - q) > 1e-6f * std::max(1.0f, glm::length(p)))
        return false;
    }
  return true;
}

}  // namespace

bool run_load_table(const tracer::Scene& scene, const LoadBenchOptions& options,
                    std::ostream& csv) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("tracelab-load-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } cleanup{dir};
  const std::string stem = (dir / "scene").string();
  std::string source_format = fs::path(scene.source).extension().string();
  if (!source_format.empty()) source_format.erase(0, 1);
  std::vector<Format> formats = {{source_format + " (the scene)", scene.source, false, {}},
                                 {"gltf", stem + ".gltf", true, {}},
                                 {"glb", stem + ".glb", true, {}},
                                 {"ply ascii", stem + "-ascii.ply", false, {}},
                                 {"ply binary le", stem + "-le.ply", true, {}},
                                 {"ply binary be", stem + "-be.ply", true, {}}};
  write_gltf(scene, formats[1].path, false);
  write_gltf(scene, formats[2].path, true);
  write_ply(scene, formats[3].path, PlyEncoding::ascii);
  write_ply(scene, formats[4].path, PlyEncoding::binary_little_endian);
  write_ply(scene, formats[5].path, PlyEncoding::binary_big_endian);

  const auto quiet = [](const std::string&) {};
  bool all_match = true;
  for (Format& f : formats) {
    f.bytes = fs::file_size(f.path);
    if (f.name == "gltf") f.bytes += fs::file_size(stem + ".bin");
    const tracer::Scene read = tracer::load_scene_file(f.path, quiet);
    if (!same_triangles(scene, read, f.exact)) {
      std::fprintf(stderr, "bench: %s read back other triangles than %s\n", f.name.c_str(),
                   scene.source.c_str());
      all_match = false;
      f.samples_ms.push_back(NAN);
    }
  }
  const double start = now_ms();
  for (int round = 0; round < options.k && all_match; ++round) {
    for (Format& f : formats) {
      std::fprintf(stderr, "\rbench: load round %d/%d: %-14s", round + 1, options.k,
                   f.name.c_str());
      const double t0 = now_ms();
      const tracer::Scene read = tracer::load_scene_file(f.path, quiet);
      f.samples_ms.push_back(now_ms() - t0);
    }
    if (now_ms() - start > options.budget_seconds * 1e3) break;
  }
  std::fprintf(stderr, "\n");

  const double millions = double(scene.triangle_count()) / 1e6;
  std::printf("## Scene loading (k-best of %d, round-robin): %zu triangles\n\n", options.k,
              scene.triangle_count());
  std::printf(
      "| format | file MB | runs | best ms | median ms | best ms per M triangles | "
      "same triangles |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|\n");
  for (const Format& f : formats) {
    const KBest t = k_best(f.samples_ms);
    std::printf("| %s | %.1f | %d | %.1f | %.1f | %.0f | %s |\n", f.name.c_str(),
                double(f.bytes) / 1e6, t.runs, t.best_ms, t.median_ms, t.best_ms / millions,
                !all_match ? "-"
                : f.exact  ? "bit for bit"
                           : "within 1e-6");
    csv << "load," << f.name << ",,,,,," << t.runs << "," << t.best_ms << "," << t.median_ms
        << ",,,,,,,,\n";
  }
  std::printf(
      "\nOBJ: tinyobjloader after tracelab's line check; glTF: tinygltf; PLY: Assimp. "
      "The glTF and PLY files are written from the loaded scene (vertices unwelded per "
      "position and normal).\n\n");
  return all_match;
}

}  // namespace tracelab
