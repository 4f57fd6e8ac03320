#include "app/cli/compare_command.h"

#include <cmath>
#include <cstdio>

#include "app/io/stats_json.h"
#include "tracer/image/image_error.h"

namespace tracelab {

CLI::App* add_compare_command(CLI::App& app, CompareCommand& command) {
  CLI::App* sub = app.add_subcommand(
      "compare", "Error of an image against another (PNG or PFM): RMSE, PSNR, differing pixels");
  sub->add_option("image", command.image, "The image measured (.png or .pfm)")->required();
  sub->add_option("reference", command.reference, "What it is measured against (.png or .pfm)")
      ->required();
  sub->add_option("--json", command.json_path, "Also write the measures as JSON here");
  return sub;
}

int run_compare_command(const CompareCommand& command) {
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
  if (!command.json_path.empty())
    write_text_file(command.json_path, image_error_json(e) + "\n", "error JSON");
  return 0;
}

}  // namespace tracelab
