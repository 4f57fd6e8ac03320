// `tracelab bench --accuracy` measures what the configuration controls: each
// row against the reference of its own light model, so at the defaults
// (point lights) more samples per pixel give a lower error.
#include "app/bench/accuracy_bench.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/test_scenes.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

TEST(AccuracyBench, PointLitErrorFallsWithSamplesPerPixel) {
  const tests::PrivateCache cache;
  // A lit sphere: at this size its edge pixels are the error, and each
  // fourfold of samples cuts it clearly (default.obj's glass needs a larger
  // frame before one pixel's noise stops deciding 16 against 64 spp).
  const std::string file = tests::scene_path("tests/sphere.obj");
  tracer::RenderSettings base;
  base.width = 32;
  base.height = 24;
  AccuracyBenchOptions options;
  options.k = 1;
  const std::vector<AccuracyRow> rows =
      measure_accuracy(file, tests::load_scene(file), base, options);
  std::vector<int> spp;
  std::vector<double> rmse;
  for (const AccuracyRow& row : rows) {
    if (row.sweep != "samples" || row.settings.light_samples != 0) continue;
    EXPECT_EQ(row.reference_light_samples, 0) << row.label << ": not the point-light reference";
    EXPECT_GT(row.cpu.best_ms, 0.0) << row.label;
    spp.push_back(row.settings.spp);
    rmse.push_back(row.error.rmse);
  }
  ASSERT_EQ(spp, (std::vector<int>{1, 4, 16, 64}));
  for (size_t i = 1; i < rmse.size(); ++i)
    EXPECT_LT(rmse[i], rmse[i - 1]) << spp[i] << " spp against " << spp[i - 1] << " spp";
}

}  // namespace
}  // namespace tracelab
