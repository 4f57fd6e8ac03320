#pragma once
// `tracelab compare A B`: the error of image A against image B (PNG or PFM):
// RMSE, PSNR, mean and largest absolute error, and the share of pixels that
// differ. Exit 0; 2 when a file cannot be read or the sizes differ.
#include <CLI/CLI.hpp>
#include <string>

namespace tracelab {

struct CompareCommand {
  std::string image;
  std::string reference;
  std::string json_path;  // empty: no JSON
};

CLI::App* add_compare_command(CLI::App& app, CompareCommand& command);
int run_compare_command(const CompareCommand& command);

}  // namespace tracelab
