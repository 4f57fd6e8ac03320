#include "app/cli/compare_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/io/stats_json.h"
#include "app/viewer/image_difference.h"
#include "tracer/base/error.h"
#include "tracer/base/name_table.h"
#include "tracer/image/image_error.h"

namespace tracelab {
namespace {

// --diff-scale: a name of difference_scales() but "fixed", or the fixed scale itself.
struct ParsedScale {
  DifferenceScale scale = DifferenceScale::largest;
  float fixed = 0.0f;
};

ParsedScale parse_diff_scale(const std::string& text) {
  for (const auto& row : difference_scales())
    if (row.value != DifferenceScale::fixed && text == row.name) return {row.value, 0.0f};
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) || value <= 0.0f ||
      value > 1.0f)
    throw tracer::InputError("--diff-scale '" + text +
                             "': expected max, p99 or a difference in (0, 1] (display values)");
  return {DifferenceScale::fixed, value};
}

}  // namespace

CLI::App* add_compare_command(CLI::App& app, CompareCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Error of an image against another (PNG, EXR or PFM): RMSE, PSNR, differing pixels");
  sub->add_option("image", command.image, "The image measured (.png, .exr or .pfm)")->required();
  sub->add_option("reference", command.reference,
                  "What it is measured against (.png, .exr or .pfm)")
      ->required();
  sub->add_option("--json", command.json_path, "Also write the measures as JSON here");
  sub->add_option("--diff-image", command.diff_image,
                  "Also write where they differ as a PNG: per pixel max |A - B| over R, G, B, "
                  "in false colour (black 0, pale yellow at the scale)");
  sub->add_option("--diff-scale", command.diff_scale,
                  "With --diff-image: the difference at the ramp's top: max (the largest), p99 "
                  "(99% of the pixels below it) or a number in (0, 1]")
      ->capture_default_str();
  command.command = sub;
  return sub;
}

int run_compare_command(const CompareCommand& command) {
  if (command.command && command.command->count("--diff-scale") > 0 && command.diff_image.empty())
    throw tracer::InputError("--diff-scale needs --diff-image FILE");
  const ParsedScale scale = parse_diff_scale(command.diff_scale);
  const tracer::DisplayImage image = tracer::load_display_image(command.image);
  const tracer::DisplayImage reference = tracer::load_display_image(command.reference);
  const tracer::ImageError e = tracer::measure_error(image, reference);
  std::printf("image       %s\nreference   %s\n", command.image.c_str(), command.reference.c_str());
  std::printf("size        %dx%d\n", image.width, image.height);
  std::printf("rmse        %.6f\n", e.rmse);
  if (std::isfinite(e.psnr_db))
    std::printf("psnr        %.2f dB\n", e.psnr_db);
  else
    std::printf("psnr        inf (identical)\n");
  std::printf("mean abs    %.6f\nmax abs     %.6f\n", e.mean_absolute, e.max_absolute);
  std::printf("differing   %ld of %ld pixels (%.4f%%)\n", e.differing_pixels, e.pixels,
              100.0 * e.differing_share());
  if (!command.diff_image.empty()) {
    const DifferenceImage difference = difference_image(image, reference);
    const float top = difference_scale(difference, scale.scale, scale.fixed);
    tracer::write_png(false_colour(difference, top), command.diff_image);
    std::printf("diff image  %s\ndiff scale  %.6f (%s; ramp black 0 ... pale yellow %.6f)\n",
                command.diff_image.c_str(), top, command.diff_scale.c_str(), top);
  }
  if (!command.json_path.empty())
    write_text_file(command.json_path, image_error_json(e) + "\n", "error JSON");
  return 0;
}

}  // namespace tracelab
