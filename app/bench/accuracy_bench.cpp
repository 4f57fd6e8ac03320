#include "app/bench/accuracy_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/bench/bench_clock.h"
#include "app/io/reference_images.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"
#include "tracer/image/image_error.h"
#include "tracer/render/area_lights.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

struct Configuration {
  std::string sweep;  // AccuracyRow::sweep
  std::string label;
  tracer::RenderSettings settings;
};

std::string knobs_label(const tracer::RenderSettings& s) {
  std::ostringstream label;
  label << s.spp << "spp";
  if (s.light_samples > 0)
    label << " " << s.light_samples << "ls";
  else
    label << " point";
  label << " d" << s.bounces;
  if (s.offset == tracer::OffsetMethod::robust) label << " robust";
  if (s.intersector == tracer::Intersector::watertight) label << " watertight";
  return label.str();
}

// The sweep: exact variations first (same image, different time), then the
// knobs on the fastest exact stage.
std::vector<Configuration> configurations(const tracer::RenderSettings& base, bool area_lights) {
  std::vector<Configuration> list;
  std::string sweep;
  const auto add = [&](const std::string& label, const tracer::RenderSettings& s) {
    list.push_back({sweep, label, s});
  };
  sweep = "stages";
  for (const tracer::StagePreset& stage : tracer::stage_presets()) {
    tracer::RenderSettings s = base;
    s.accel = stage.accel;
    s.scheduler = stage.scheduler;
    add(std::string("stage ") + stage.name, s);
  }
  sweep = "threads";
  for (int threads : {1, 2}) {
    tracer::RenderSettings s = base;
    s.threads = threads;
    add("octree " + std::to_string(threads) + " thread" + (threads == 1 ? "" : "s"), s);
  }
  sweep = "depth";
  for (int depth : {2, 4}) {
    tracer::RenderSettings s = base;
    s.bvh_depth = depth;
    add("octree depth " + std::to_string(depth), s);
  }
  // The knobs, on the fastest exact stage (wide + tiles, all cores): every
  // exact stage gives the same image, so the front shows the best time.
  tracer::RenderSettings knobs = base;
  knobs.accel = "wide";
  knobs.scheduler = "tiles";
  const std::vector<int> light_options =
      area_lights ? std::vector<int>{0, 1, 4, 16} : std::vector<int>{0};
  sweep = "samples";
  for (int light_samples : light_options)
    for (int spp : {1, 4, 16, 64}) {
      tracer::RenderSettings s = knobs;
      s.spp = spp;
      s.light_samples = light_samples;
      add(knobs_label(s), s);
    }
  sweep = "bounces";
  for (int depth : {0, 1, 2, 16}) {
    tracer::RenderSettings s = knobs;
    s.spp = 16;
    s.light_samples = area_lights ? 4 : 0;
    s.bounces = depth;
    add(knobs_label(s), s);
  }
  sweep = "offsets";
  {
    tracer::RenderSettings s = knobs;
    s.spp = 16;
    s.light_samples = area_lights ? 4 : 0;
    s.offset = tracer::OffsetMethod::robust;
    add(knobs_label(s), s);
    s.intersector = tracer::Intersector::watertight;
    add(knobs_label(s), s);
  }
  sweep = "triangles";
  {
    tracer::RenderSettings s = knobs;
    s.intersector = tracer::Intersector::watertight;
    add(knobs_label(s), s);
  }
  return list;
}

}  // namespace

std::vector<AccuracyRow> measure_accuracy(const std::string& scene_file,
                                          std::shared_ptr<const tracer::Scene> scene,
                                          const tracer::RenderSettings& base,
                                          const AccuracyBenchOptions& bench) {
  const bool area_lights = !tracer::AreaLights(*scene).empty();
  // One reference per light model the sweep uses, each rendered (or read)
  // when its first row needs it.
  std::vector<std::pair<int, tracer::DisplayImage>> truths;  // by reference light samples
  const auto truth_for = [&](const tracer::RenderSettings& s) -> const tracer::DisplayImage& {
    const int light_samples = reference_settings(s, *scene).light_samples;
    for (const auto& [samples, image] : truths)
      if (samples == light_samples) return image;
    tracer::RenderSettings view = base;
    view.light_samples = s.light_samples;
    const Reference reference = load_or_render_reference(scene_file, scene, view);
    std::fprintf(stderr, "bench --accuracy: reference (%s, %d spp): %s (%s)\n",
                 light_model_name(light_model(s)), kReferenceSpp,
                 reference.path.empty() ? "not cached" : reference.path.c_str(),
                 reference.cached ? "cached" : "rendered now");
    truths.emplace_back(light_samples, tracer::to_display(reference.image));
    return truths.back().second;
  };

  std::vector<AccuracyRow> rows;
  for (const Configuration& c : configurations(base, area_lights)) {
    const tracer::RenderSettings& s = c.settings;
    const tracer::DisplayImage& truth = truth_for(s);
    tracer::Renderer renderer(scene);
    renderer.prepare(s);
    tracer::Image image;
    std::fprintf(stderr, "bench --accuracy: %-28s", c.label.c_str());
    const tracer::FrameStats frame = renderer.render(s, image);  // warm-up; its image is measured
    AccuracyRow row;
    row.sweep = c.sweep;
    row.label = c.label;
    row.settings = s;
    row.threads = frame.threads;
    row.error = tracer::measure_error(tracer::to_display(image), truth);
    row.reference_light_samples = reference_settings(s, *scene).light_samples;
    std::vector<double> wall, cpu;
    const double start = now_ms();
    for (int run = 0; run < bench.k; ++run) {
      const tracer::FrameStats timed = renderer.render(s, image);
      wall.push_back(timed.render_ms);
      cpu.push_back(timed.cpu_ms);
      if (now_ms() - start > bench.budget_seconds * 1e3) break;
    }
    row.wall = k_best(wall);
    row.cpu = k_best(cpu);
    row.mrays_per_second = double(frame.rays.total()) / (row.wall.best_ms * 1e3);
    std::fprintf(stderr, " %8.1f ms (CPU %8.1f ms)  rmse %.5f\n", row.wall.best_ms, row.cpu.best_ms,
                 row.error.rmse);
    rows.push_back(std::move(row));
  }
  return rows;
}

int run_accuracy_bench(const std::string& scene_path, const tracer::RenderSettings& base,
                       const AccuracyBenchOptions& bench) {
  const std::string scene_file = scene_path.empty() ? default_scene_path() : scene_path;
  const auto scene = load_scene(scene_file);
  const std::vector<AccuracyRow> rows = measure_accuracy(scene_file, scene, base, bench);
  const tracer::RenderSettings ref = reference_settings(base, *scene);

  std::printf("# tracelab bench --accuracy: %s (%zu triangles), %dx%d, k = %d\n\n",
              scene->source.c_str(), scene->triangle_count(), base.width, base.height, bench.k);
  std::printf(
      "Reference: %d spp, depth %d, robust offsets, watertight test, in each row's light model "
      "(point lights, or %d area-light samples).\n\n",
      ref.spp, ref.bounces, kReferenceLightSamples);
  std::printf(
      "| configuration | stage | threads | best ms | CPU ms | Mrays/s | reference | RMSE | "
      "PSNR dB | mean abs | max abs | differing pixels |\n");
  std::printf("|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
  std::ostringstream csv;
  csv << "label,sweep,stage,accel,scheduler,threads,bvh_depth,spp,light_samples,bounces,offset,"
         "intersector,"
         "width,height,runs,best_ms,median_ms,best_cpu_ms,median_cpu_ms,mrays_per_s,"
         "reference_light_samples,rmse,psnr_db,mean_abs,max_abs,differing_pixels,pixels\n";
  for (const AccuracyRow& row : rows) {
    const tracer::RenderSettings& s = row.settings;
    const tracer::ImageError& error = row.error;
    const std::string stage_name = tracer::stage_label(s);
    const char* reference = row.reference_light_samples > 0 ? "area" : "point";
    std::printf("| %s | %s | %d | %.1f | %.1f | %.2f | %s | %.5f | %.2f | %.5f | %.4f | %ld |\n",
                row.label.c_str(), stage_name.c_str(), row.threads, row.wall.best_ms,
                row.cpu.best_ms, row.mrays_per_second, reference, error.rmse, error.psnr_db,
                error.mean_absolute, error.max_absolute, error.differing_pixels);
    csv << '"' << row.label << "\"," << row.sweep << "," << stage_name << "," << s.accel << ","
        << s.scheduler << "," << row.threads << "," << s.bvh_depth << "," << s.spp << ","
        << s.light_samples << "," << s.bounces << "," << tracer::offset_method_name(s.offset) << ","
        << tracer::intersector_name(s.intersector) << "," << s.width << "," << s.height << ","
        << row.wall.runs << "," << row.wall.best_ms << "," << row.wall.median_ms << ","
        << row.cpu.best_ms << "," << row.cpu.median_ms << "," << row.mrays_per_second << ","
        << row.reference_light_samples << "," << error.rmse << "," << error.psnr_db << ","
        << error.mean_absolute << "," << error.max_absolute << "," << error.differing_pixels << ","
        << error.pixels << "\n";
  }
  if (!bench.csv_path.empty()) write_text_file(bench.csv_path, csv.str(), "accuracy CSV");
  return 0;
}

}  // namespace tracelab
