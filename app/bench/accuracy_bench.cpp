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
  std::string label;  // what the chart prints next to the point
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
  const auto add = [&](const std::string& label, const tracer::RenderSettings& s) {
    list.push_back({label, s});
  };
  for (const tracer::StagePreset& stage : tracer::stage_presets()) {
    tracer::RenderSettings s = base;
    s.accel = stage.accel;
    s.scheduler = stage.scheduler;
    add(std::string("stage ") + stage.name, s);
  }
  for (int threads : {1, 2}) {
    tracer::RenderSettings s = base;
    s.threads = threads;
    add("octree " + std::to_string(threads) + " thread" + (threads == 1 ? "" : "s"), s);
  }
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
  for (int light_samples : light_options)
    for (int spp : {1, 4, 16, 64}) {
      tracer::RenderSettings s = knobs;
      s.spp = spp;
      s.light_samples = light_samples;
      add(knobs_label(s), s);
    }
  for (int depth : {0, 1, 2, 16}) {
    tracer::RenderSettings s = knobs;
    s.spp = 16;
    s.light_samples = area_lights ? 4 : 0;
    s.bounces = depth;
    add(knobs_label(s), s);
  }
  {
    tracer::RenderSettings s = knobs;
    s.spp = 16;
    s.light_samples = area_lights ? 4 : 0;
    s.offset = tracer::OffsetMethod::robust;
    add(knobs_label(s), s);
    s.intersector = tracer::Intersector::watertight;
    add(knobs_label(s), s);
  }
  {
    tracer::RenderSettings s = knobs;
    s.intersector = tracer::Intersector::watertight;
    add(knobs_label(s), s);
  }
  return list;
}

}  // namespace

int run_accuracy_bench(const std::string& scene_path, const tracer::RenderSettings& base,
                       const AccuracyBenchOptions& bench) {
  const std::string scene_file = scene_path.empty() ? default_scene_path() : scene_path;
  const auto scene = load_scene(scene_file);
  const bool area_lights = !tracer::AreaLights(*scene).empty();
  const Reference reference = load_or_render_reference(scene_file, scene, base);
  const tracer::DisplayImage truth = tracer::to_display(reference.image);
  const tracer::RenderSettings ref = reference_settings(base, *scene);

  std::printf("# tracelab bench --accuracy: %s (%zu triangles), %dx%d, k = %d\n\n",
              scene->source.c_str(), scene->triangle_count(), base.width, base.height, bench.k);
  std::printf(
      "Reference: %d spp, %d light samples, depth %d, robust offsets, watertight test (%s, "
      "%s).\n\n",
      ref.spp, ref.light_samples, ref.bounces,
      reference.path.empty() ? "not cached" : reference.path.c_str(),
      reference.cached ? "cached" : "rendered now");
  std::printf(
      "| configuration | stage | threads | best ms | Mrays/s | RMSE | PSNR dB | "
      "mean abs | max abs | differing pixels |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::ostringstream csv;
  csv << "label,stage,accel,scheduler,threads,bvh_depth,spp,light_samples,bounces,offset,"
         "intersector,"
         "width,height,runs,best_ms,median_ms,mrays_per_s,rmse,psnr_db,mean_abs,max_abs,"
         "differing_pixels,pixels\n";
  for (const Configuration& c : configurations(base, area_lights)) {
    const tracer::RenderSettings& s = c.settings;
    tracer::Renderer renderer(scene);
    renderer.prepare(s);
    tracer::Image image;
    std::fprintf(stderr, "bench --accuracy: %-28s", c.label.c_str());
    tracer::FrameStats frame = renderer.render(s, image);  // warm-up; its image is measured
    const tracer::ImageError error = tracer::measure_error(tracer::to_display(image), truth);
    std::vector<double> samples;
    const double start = now_ms();
    for (int run = 0; run < bench.k; ++run) {
      samples.push_back(renderer.render(s, image).render_ms);
      if (now_ms() - start > bench.budget_seconds * 1e3) break;
    }
    std::sort(samples.begin(), samples.end());
    const double best = samples.front(), median = samples[samples.size() / 2];
    const double mrays = double(frame.rays.total()) / (best * 1e3);
    std::fprintf(stderr, " %8.1f ms  rmse %.5f\n", best, error.rmse);
    const tracer::StagePreset* stage = tracer::stage_of(s);
    const std::string stage_name = stage ? stage->name : s.accel + "+" + s.scheduler;
    std::printf("| %s | %s | %d | %.1f | %.2f | %.5f | %.2f | %.5f | %.4f | %ld |\n",
                c.label.c_str(), stage_name.c_str(), frame.threads, best, mrays, error.rmse,
                error.psnr_db, error.mean_absolute, error.max_absolute, error.differing_pixels);
    csv << '"' << c.label << "\"," << stage_name << "," << s.accel << "," << s.scheduler << ","
        << frame.threads << "," << s.bvh_depth << "," << s.spp << "," << s.light_samples << ","
        << s.bounces << "," << tracer::offset_method_name(s.offset) << ","
        << tracer::intersector_name(s.intersector) << "," << s.width << "," << s.height << ","
        << samples.size() << "," << best << "," << median << "," << mrays << "," << error.rmse
        << "," << error.psnr_db << "," << error.mean_absolute << "," << error.max_absolute << ","
        << error.differing_pixels << "," << error.pixels << "\n";
  }
  if (!bench.csv_path.empty()) write_text_file(bench.csv_path, csv.str(), "accuracy CSV");
  return 0;
}

}  // namespace tracelab
