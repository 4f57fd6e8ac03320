#include "app/cli/render_command.h"

#include <cstdio>
#include <iostream>
#include <optional>

#include "app/cli/render_options.h"
#include "app/distributed/distributed_reference.h"
#include "app/distributed/distributed_render.h"
#include "app/distributed/row_bands.h"
#include "app/io/frame_image_file.h"
#include "app/io/reference_images.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/image/image_error.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

void print_processes(const ProcessGroup& group, double place_ms, double wait_ms) {
  if (group.size() > 1)
    std::printf(
        "processes  %d (%s), rows in bands of %d; rank 0 placed rows in %.1f ms, "
        "waited %.1f ms for the others\n",
        group.size(), group.implementation().c_str(), kBandRows, place_ms, wait_ms);
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderCommand& command) {
  CLI::App* sub = app.add_subcommand("render", "Render one frame to a PNG and print its stats");
  add_render_options(*sub, command.options, OptionSet::render);
  add_tone_options(*sub, command.options.tone);
  sub->add_option("-o,--output", command.output,
                  "PNG to write (.exr or .pfm: the linear float image, before tone "
                  "mapping); under mpirun, the ranks render interleaved rows and rank 0 "
                  "writes the one-process frame")
      ->capture_default_str();
  sub->add_option("--stats", command.stats_path, "Write the frame's stats as JSON here");
  sub->add_flag("--reference", command.reference,
                "Render this view's reference (256 spp, depth 16, robust offsets, in the "
                "frame's light model: point lights, or 16 area-light samples with "
                "--light-samples > 0), cached as EXR; -o gets its PNG (or EXR)");
  sub->add_flag("--error", command.measure_error,
                "Measure the frame against its view's reference in its light model (rendered "
                "once, then cached)");
  return sub;
}

int run_render_command(const RenderCommand& command) {
  const tracer::RenderSettings view = resolve_settings(command.options);
  const tracer::ToneMapping tone = resolve_tone(command.options.tone);
  const std::string scene_file =
      command.options.scene.empty() ? default_scene_path() : command.options.scene;
  const auto scene = load_scene(scene_file);
  // Under mpirun or srun every rank runs this command; rank 0 prints and writes.
  const std::unique_ptr<ProcessGroup> group = join_process_group();
  if (command.reference) {
    DistributedReference distributed = distributed_reference(*group, scene_file, scene, view);
    if (group->rank() != 0) {
      group->finish();
      return 0;
    }
    const Reference& reference = distributed.reference;
    write_frame_image(command.output, reference.image, nullptr, tone);
    if (reference.cached)
      std::printf("reference  cached: %s\n", reference.path.c_str());
    else
      std::printf("reference  rendered in %.1f s: %s\n", reference.render_ms / 1e3,
                  reference.path.empty() ? "(not cached)" : reference.path.c_str());
    print_processes(*group, distributed.place_ms, distributed.wait_ms);
    std::printf("wrote      %s\n", command.output.c_str());
    group->finish();
    return 0;
  }
  const tracer::RenderSettings& settings = view;
  tracer::Renderer renderer(scene);
  const DistributedFrame distributed = render_distributed(*group, renderer, settings, true);
  const double build_ms = distributed.stats.build_ms;
  const tracer::FrameStats& frame = distributed.stats;
  std::optional<tracer::ImageError> error;
  if (command.measure_error) {
    const Reference reference = distributed_reference(*group, scene_file, scene, view).reference;
    if (group->rank() == 0)
      error = tracer::measure_error(tracer::to_display(distributed.image),
                                    tracer::to_display(reference.image));
  }
  if (group->rank() != 0) {
    group->finish();
    return 0;
  }
  write_frame_image(command.output, distributed.linear, &distributed.image, tone);

  const tracer::StagePreset* stage = tracer::stage_of(settings);
  const tracer::AccelStats& a = frame.accel;
  const double n = double(std::max<size_t>(scene->triangle_count(), 1));
  std::printf("scene      %s: %zu triangles, %zu shapes, %zu materials, %.1f bytes/triangle\n",
              scene->source.c_str(), scene->triangle_count(), scene->shapes.size(),
              scene->materials.size(), double(scene->memory_bytes()) / n);
  std::printf("stage      %s (%s + %s), %d thread%s\n", stage ? stage->name : "custom",
              settings.accel.c_str(), settings.scheduler.c_str(), frame.threads,
              frame.threads == 1 ? "" : "s");
  if (a.nodes > 0)
    std::printf(
        "bvh        depth limit %d%s (deepest leaf %d), %zu nodes, %zu leaves, "
        "<= %zu triangles/leaf, %.1f bytes/triangle, %s build %.2f ms\n",
        a.depth_limit, settings.bvh_depth < 0 ? " (auto)" : "", a.depth, a.nodes, a.leaves,
        a.max_leaf_triangles, double(a.bytes) / n, tracer::build_mode_name(settings.build),
        build_ms);
  std::printf("frame      %dx%d in %.1f ms (CPU %.1f ms, %.0f%% of %d core%s), %.2f Mrays/s\n",
              settings.width, settings.height, frame.render_ms, frame.cpu_ms,
              100.0 * frame.cpu_utilisation(), frame.cores, frame.cores == 1 ? "" : "s",
              frame.mrays_per_second());
  std::printf("rays       %llu primary, %llu shadow, %llu secondary\n",
              static_cast<unsigned long long>(frame.rays.primary),
              static_cast<unsigned long long>(frame.rays.shadow),
              static_cast<unsigned long long>(frame.rays.secondary));
  print_processes(*group, distributed.place_ms, distributed.wait_ms);
  if (error)
    std::printf("error      rmse %.6f, psnr %.2f dB, %ld of %ld pixels differ from the reference\n",
                error->rmse, error->psnr_db, error->differing_pixels, error->pixels);
  std::printf("wrote      %s\n", command.output.c_str());
  if (!command.stats_path.empty()) {
    write_text_file(command.stats_path,
                    frame_stats_json(*scene, settings, frame, build_ms, error ? &*error : nullptr),
                    "stats JSON");
    std::printf("wrote      %s\n", command.stats_path.c_str());
  }
  group->finish();
  return 0;
}

}  // namespace tracelab
