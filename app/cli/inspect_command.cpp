#include "app/cli/inspect_command.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/pixel_option.h"
#include "app/cli/render_options.h"
#include "app/io/ray_tree_json.h"
#include "app/io/ray_tree_text.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/base/error.h"
#include "tracer/image/display_encoding.h"
#include "tracer/render/pixel_inspection.h"
#include "tracer/render/ray_tree.h"
#include "tracer/render/ray_tree_retrace.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

// printf's formatting, into a string.
template <class... Args>
std::string format(const char* pattern, Args... args) {
  const int size = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(size_t(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, args...);
  text.pop_back();
  return text;
}

// A table row, without the padding its last column leaves.
void print_row(std::string row) {
  while (!row.empty() && row.back() == ' ') row.pop_back();
  std::puts(row.c_str());
}

std::string vec3_text(const glm::vec3& v) {
  return format("(%9.4g, %9.4g, %9.4g)", double(v.x), double(v.y), double(v.z));
}

void print_tree(const tracer::Scene& scene, const tracer::RayTree& tree,
                const std::vector<tracer::StructureRetrace>& structures, bool samples) {
  const std::vector<tracer::TracedRay>& rays = tree.rays();
  std::vector<std::string> kinds(rays.size());  // indented by the ray's ancestors
  std::vector<int> level(rays.size(), 0);
  int kind_width = 4;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (rays[i].parent != tracer::kNoParent) level[i] = level[size_t(rays[i].parent)] + 1;
    kinds[i] = std::string(size_t(2 * level[i]), ' ') + tracer::ray_kind_name(rays[i].kind);
    kind_width = std::max(kind_width, int(kinds[i].size()));
  }
  std::printf("\nray tree: every ray the shader traced for the pixel, in its order\n");
  print_row(format("%4s %s%-*s %5s %6s  %-33s  %-33s  %-9s  %s", "#", samples ? "sample " : "",
                   kind_width, "kind", "depth", "parent", "origin", "direction", "t range",
                   "found"));
  for (size_t i = 0; i < rays.size(); ++i) {
    const tracer::TracedRay& r = rays[i];
    const std::string parent = r.parent == tracer::kNoParent ? "-" : std::to_string(r.parent);
    print_row(format("%4zu %s%-*s %5d %6s  %s  %s  %-9s  %s", i,
                     samples ? format("%6d ", r.sample).c_str() : "", kind_width, kinds[i].c_str(),
                     r.depth, parent.c_str(), vec3_text(r.ray.origin).c_str(),
                     vec3_text(r.ray.direction).c_str(),
                     format("%g..%g", double(r.ray.t_min), double(r.ray.t_max)).c_str(),
                     found_text(scene, tree, structures, i).c_str()));
  }
  std::printf(
      "(shadow rays: direction = light - origin, so t 1 is the light; reflection and "
      "refraction rays start off the surface)\n");
}

void print_structures(const tracer::RayTree& tree,
                      const std::vector<tracer::StructureRetrace>& structures) {
  std::printf(
      "\neach ray again, alone, through every structure: the boxes and triangles it tested "
      "there, and the triangle it found\n(shadow rays: lit, or occl when something is in the "
      "way; flat names the first triangle in the way; * differs from the shader; - not "
      "counted)\n");
  std::string names = format("%4s %-11s", "", ""), header = format("%4s %-11s", "#", "kind");
  for (const tracer::StructureRetrace& column : structures) {
    names += format(" | %-22s", column.kind->name);
    header += format(" | %6s %7s %-7s", "boxes", "tris", "found");
  }
  print_row(names);
  print_row(header);
  const std::vector<tracer::TracedRay>& rays = tree.rays();
  std::vector<uint64_t> boxes(structures.size(), 0), triangles(structures.size(), 0);
  std::vector<std::string> disagreements;
  for (size_t i = 0; i < rays.size(); ++i) {
    std::string row = format("%4zu %-11s", i, tracer::ray_kind_name(rays[i].kind));
    for (size_t k = 0; k < structures.size(); ++k) {
      const RetraceCell cell = retrace_cell(structures[k], rays[i], i);
      row +=
          format(" | %6s %7s %-7s", cell.boxes.c_str(), cell.triangles.c_str(), cell.found.c_str());
      boxes[k] += structures[k].rays[i].counters.boxes_tested;
      triangles[k] += structures[k].rays[i].counters.triangles_tested;
      if (cell.differs)
        disagreements.push_back("ray " + std::to_string(i) + " in " + structures[k].kind->name +
                                (structures[k].kind->exact ? "" : " (not exact)"));
    }
    print_row(row);
  }
  std::string total = format("%4s %-11s", "", "total");
  for (size_t k = 0; k < structures.size(); ++k) {
    const bool counted = structures[k].kind->counts_traversal;
    total += format(" | %6s %7s %-7s", counted ? std::to_string(boxes[k]).c_str() : "-",
                    counted ? std::to_string(triangles[k]).c_str() : "-", "");
  }
  print_row(total);
  if (disagreements.empty()) {
    std::printf("agree      every structure found what the shader found, on every ray\n");
  } else {
    std::string list;
    for (const std::string& d : disagreements) list += (list.empty() ? "" : ", ") + d;
    std::printf("differ     %s\n", list.c_str());
  }
}

}  // namespace

CLI::App* add_inspect_command(CLI::App& app, InspectCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "inspect",
      "One pixel's ray tree (primary, shadow, reflection, refraction rays), each ray then "
      "traced alone through every structure: boxes and triangles tested, triangle found");
  add_render_options(*sub, command.options, OptionSet::render);
  sub->add_option("--pixel", command.pixel,
                  "The pixel X,Y (column, row from the top-left corner) whose rays to show: "
                  "every sample of it (one, at its centre, unless --spp or --light-samples say "
                  "otherwise), each ray traced alone")
      ->required();
  sub->add_option("--json", command.json_path, "Also write the ray tree and structures as JSON");
  return sub;
}

int run_inspect_command(const InspectCommand& command) {
  const tracer::RenderSettings settings = resolve_settings(command.options);
  const auto [x, y] = parse_pixel(command.pixel, "--pixel");
  tracer::validate_pixel(settings, x, y);
  const std::string scene_file =
      command.options.scene.empty() ? default_scene_path() : command.options.scene;
  const auto scene = load_scene(scene_file);
  const tracer::PixelInspection inspection = tracer::inspect_pixel(scene, settings, x, y);
  const tracer::RayTree& tree = inspection.tree;
  const std::vector<tracer::StructureRetrace>& structures = inspection.structures;

  const tracer::StagePreset* stage = tracer::stage_of(settings);
  const tracer::RayCounts counts = tree.counts();
  const bool sampled = settings.spp > 1 || settings.light_samples > 0;
  std::printf("scene      %s: %zu triangles, %zu shapes, %zu materials\n", scene->source.c_str(),
              scene->triangle_count(), scene->shapes.size(), scene->materials.size());
  std::printf("pixel      %d,%d of %dx%d, %s, %d bounce%s\n", x, y, settings.width, settings.height,
              sampled ? (std::to_string(settings.spp) + " sample" + (settings.spp == 1 ? "" : "s") +
                         " (correlated multi-jittered, seed " + std::to_string(settings.seed) + ")")
                            .c_str()
                      : "1 sample at the pixel centre",
              settings.bounces, settings.bounces == 1 ? "" : "s");
  std::printf("stage      %s (%s + %s): the structure the shader traced with\n",
              stage ? stage->name : "custom", settings.accel.c_str(), settings.scheduler.c_str());
  std::printf("radiance   %.6g %.6g %.6g linear, RGB %d %d %d\n", double(tree.radiance.r),
              double(tree.radiance.g), double(tree.radiance.b),
              tracer::encode_channel(tree.radiance.r), tracer::encode_channel(tree.radiance.g),
              tracer::encode_channel(tree.radiance.b));
  std::printf("rays       %llu primary, %llu shadow, %llu secondary\n",
              static_cast<unsigned long long>(counts.primary),
              static_cast<unsigned long long>(counts.shadow),
              static_cast<unsigned long long>(counts.secondary));
  print_tree(*scene, tree, structures, settings.spp > 1);
  print_structures(tree, structures);
  if (!command.json_path.empty()) {
    write_text_file(command.json_path, ray_tree_json(*scene, settings, x, y, tree, structures),
                    "inspect JSON");
    std::printf("wrote      %s\n", command.json_path.c_str());
  }
  return 0;
}

}  // namespace tracelab
