#pragma once
// `tracelab bench`: its flags, and which of the bench's tables (app/bench/)
// they run: ladder (the report's Table 3.1), schedulers, build (Table 3.2),
// rays, growth; or --accuracy, or --stability instead. Every table checks
// images or trees before it prints a time.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "app/cli/render_options.h"

namespace tracelab {

struct BenchCommand {
  RenderOptions options;
  int k = 8;                        // k-best: the report's k
  double budget_seconds = 120.0;    // stop repeating a stage after this long (at least one run)
  std::vector<std::string> stages;  // empty: every preset
  std::vector<std::string> tables{"ladder", "schedulers", "build"};
  std::string scheduler_accel = "wide";  // the schedulers table's accel
  size_t growth_triangles = 1000000;     // the growth table's generated sphere (about)
  std::string csv_path;
  std::string reference_stage = "sequential";  // whose image the others must equal
  bool accuracy = false;                       // speed against accuracy instead (accuracy_bench.h)
  bool stability = false;                      // the failure scenarios instead (stability_bench.h)
  bool quick = false;                          // --stability: the tests' smaller cases
  std::string sweep_path;  // --sweep: a sweep file's jobs instead (sweep_command.h)
  std::string sweep_out;   // --out: its results folder
  CLI::App* command = nullptr;
};

CLI::App* add_bench_command(CLI::App& app, BenchCommand& command);
int run_bench_command(const BenchCommand& command);

}  // namespace tracelab
