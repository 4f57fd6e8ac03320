// The viewer's results table (app/viewer/results_table.h): k-best and
// median of each (scene, view, configuration)'s last frames, views kept
// apart, and the CSV it exports.
#include "app/viewer/results_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"

namespace tracelab {
namespace {

tracer::RenderSettings view(int width) {
  tracer::RenderSettings v;
  v.width = width;
  v.height = 10;
  return v;
}

TEST(ResultsTable, BestAndMedianOfTheLastKFrames) {
  ResultsTable table;
  // 12 frames: 1..12 ms wall, twice that CPU; the last 8 are 5..12.
  for (int i = 1; i <= 12; ++i) table.add("a.obj", view(10), "wide, 1 spp", i, 2.0 * i);
  ASSERT_EQ(table.rows().size(), 1u);
  const ResultRow& row = table.rows()[0];
  EXPECT_EQ(row.frames, 12);
  EXPECT_EQ(row.wall().runs, int(ResultsTable::kBest));
  EXPECT_EQ(row.wall().best_ms, 5.0);
  EXPECT_EQ(row.wall().median_ms, 9.0);  // k_best's median of 8: the 5th smallest
  EXPECT_EQ(row.cpu().best_ms, 10.0);
  EXPECT_EQ(row.cpu().median_ms, 18.0);

  ResultsTable few;
  for (double ms : {30.0, 10.0, 20.0}) few.add("a.obj", view(10), "wide", ms, ms);
  EXPECT_EQ(few.rows()[0].wall().best_ms, 10.0);
  EXPECT_EQ(few.rows()[0].wall().median_ms, 20.0);
  EXPECT_EQ(few.rows()[0].frames, 3);
}

TEST(ResultsTable, EachViewAndSceneHasItsOwnRows) {
  ResultsTable table;
  table.add("a.obj", view(10), "wide", 1.0, 1.0);
  table.add("a.obj", view(20), "wide", 2.0, 2.0);
  table.add("a.obj", view(10), "octree", 3.0, 3.0);
  table.add("b.obj", view(10), "wide", 4.0, 4.0);
  table.add("a.obj", view(10), "wide", 5.0, 5.0);
  EXPECT_EQ(table.rows().size(), 4u);
  const auto rows = table.rows_of("a.obj", view(10));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]->configuration, "wide");
  EXPECT_EQ(rows[0]->frames, 2);
  EXPECT_EQ(rows[0]->wall().best_ms, 1.0);
  EXPECT_EQ(rows[1]->configuration, "octree");
  EXPECT_EQ(table.rows_of("a.obj", view(20)).size(), 1u);
  EXPECT_EQ(table.rows_of("b.obj", view(10))[0]->wall().best_ms, 4.0);
  EXPECT_TRUE(table.rows_of("b.obj", view(20)).empty());
}

TEST(ResultsTable, CsvQuotesLabelsWithCommasAndNumbersViews) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("wide, 1 spp"), "\"wide, 1 spp\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");

  ResultsTable table;
  tracer::RenderSettings moved = view(10);
  moved.camera = tracer::CameraSettings{};
  moved.camera->eye = {1.0f, 2.0f, 3.0f};
  moved.camera->target = {0.0f, 0.5f, 0.0f};
  moved.camera->vertical_fov_degrees = 40.0f;
  table.add("scenes/a,b.obj", view(10), "wide, 1 spp, point lights", 2.0, 3.5);
  table.add("scenes/a,b.obj", moved, "wide, 1 spp, point lights", 4.0, 7.0);
  moved.light_samples = 1;
  table.add("scenes/a,b.obj", moved, "wide, 1 spp, 4 light samples", 8.0, 15.0);
  const std::string csv = table.csv();
  const std::string header =
      "scene,view,width,height,eye_x,eye_y,eye_z,target_x,target_y,target_z,fov_degrees,"
      "lights,configuration,frames,k,best_wall_ms,median_wall_ms,best_cpu_ms,median_cpu_ms\n";
  ASSERT_EQ(csv.substr(0, header.size()), header);
  ASSERT_EQ(tracer::RenderSettings{}.vertical_fov_degrees, 45.0f);
  EXPECT_EQ(csv.substr(header.size()),
            "\"scenes/a,b.obj\",1,10,10,,,,,,,45.000,point lights,\"wide, 1 spp, point "
            "lights\",1,1,2.000,2.000,3.500,3.500\n"
            "\"scenes/a,b.obj\",2,10,10,1.000,2.000,3.000,0.000,0.500,0.000,40.000,"
            "point lights,\"wide, 1 spp, point lights\",1,1,4.000,4.000,7.000,7.000\n"
            "\"scenes/a,b.obj\",3,10,10,1.000,2.000,3.000,0.000,0.500,0.000,40.000,"
            "area lights,\"wide, 1 spp, 4 light samples\",1,1,8.000,8.000,15.000,15.000\n");
}

TEST(ResultsTable, WritesTheCsvAtomicallyOrSaysWhyNot) {
  const tracer::tests::TempDir dir;
  ResultsTable table;
  table.add("a.obj", view(10), "wide", 1.0, 1.0);
  write_results_csv(table, dir.file("results.csv"));
  std::ifstream in(dir.file("results.csv"), std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(written, table.csv());
  EXPECT_THROW(write_results_csv(table, dir.file("missing/results.csv")), tracer::OutputError);
}

}  // namespace
}  // namespace tracelab
