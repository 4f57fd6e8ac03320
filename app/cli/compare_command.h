#pragma once
// `tracelab compare A B`: the error of image A against image B (PNG, EXR or PFM):
// RMSE, PSNR, mean and largest absolute error, and the share of pixels that
// differ. With --diff-image F, also where they differ: per pixel, the
// largest channel difference in false colour (app/viewer/image_difference.h)
// as a PNG, on the scale --diff-scale says (max, p99 or a number), printed.
// Exit 0; 2 when a file cannot be read, the sizes differ or a flag is wrong.
#include <CLI/CLI.hpp>
#include <string>

namespace tracelab {

struct CompareCommand {
  std::string image;
  std::string reference;
  std::string json_path;           // empty: no JSON
  std::string diff_image;          // empty: no difference image
  std::string diff_scale = "max";  // max, p99 or the difference at the ramp's top, in (0, 1]
  CLI::App* command = nullptr;
};

CLI::App* add_compare_command(CLI::App& app, CompareCommand& command);
int run_compare_command(const CompareCommand& command);

}  // namespace tracelab
