// `tracelab bench --tables frame`: every phase of the Whitted frame timed
// alone, each structure's rays recorded in the grouping its frame used. The
// tests check what the table says, never how long anything took.
#include "app/bench/frame_breakdown_bench.h"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/render/renderer.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

tracer::RenderSettings small_frame() {
  tracer::RenderSettings settings;
  settings.width = 40;  // tiles that are not multiples of 4x2: partial packets too
  settings.height = 30;
  settings.threads = 2;
  return settings;
}

TEST(FrameBreakdownBench, DescribesTheGroupingOfTheCalls) {
  RecordedCalls calls;
  for (int i = 0; i < 2; ++i) calls.calls.push_back({0, 8, true});
  calls.calls.push_back({0, 4, true});
  for (int i = 0; i < 3; ++i) calls.calls.push_back({0, 1, false});
  EXPECT_EQ(describe_grouping(calls), "2 packets of 8 + 1 packet of 4 + 3 single rays");
  EXPECT_EQ(describe_grouping(RecordedCalls{}), "0 single rays");
}

// The record follows the frame: wide traces primary rays in 4x2 packets
// unless --packets off, sah never; and its rays are the frame's, in the
// same order whatever thread rendered which rectangle.
TEST(FrameBreakdownBench, RecordsTheCallsTheFrameMakes) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings settings = small_frame();
  settings.accel = "wide";
  settings.scheduler = "tiles";
  tracer::Renderer renderer(scene);
  const RecordedRays packets = record_frame(renderer, settings);
  EXPECT_EQ(packets.of(RayUse::primary).rays.size(), packets.frame.rays.primary);
  EXPECT_EQ(packets.of(RayUse::shadow).rays.size(), packets.frame.rays.shadow);
  EXPECT_EQ(packets.of(RayUse::secondary).rays.size(), packets.frame.rays.secondary);
  EXPECT_GT(packets.frame.rays.secondary, 0u) << "default.obj has glass: secondary rays";
  EXPECT_TRUE(contains(describe_grouping(packets.of(RayUse::primary)), "packets of 8"));

  const RecordedRays again = record_frame(renderer, settings);
  for (int u = 0; u < kRayUses; ++u) {
    const auto& a = packets.uses[u].rays;
    const auto& b = again.uses[u].rays;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(tracer::Ray)), 0)
        << kRayUseNames[u] << " rays in another order";
  }

  settings.packets = false;
  const RecordedRays singles = record_frame(renderer, settings);
  EXPECT_EQ(describe_grouping(singles.of(RayUse::primary)),
            std::to_string(settings.width * settings.height) + " single rays");
}

TEST(FrameBreakdownBench, PrintsEveryPhaseAndTheGrouping) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  FrameBreakdownOptions options;
  options.k = 1;
  std::vector<std::string> names{"wide", "sah"};
  if (tracer::find_stage("embree")) names.push_back("embree");
  for (const std::string& name : names) options.stages.push_back(tracer::find_stage(name));
  std::ostringstream csv;
  testing::internal::CaptureStdout();
  const FrameBreakdown breakdown = run_frame_breakdown_table(scene, small_frame(), options, csv);
  const std::string out = testing::internal::GetCapturedStdout();

  EXPECT_TRUE(breakdown.answers_match) << out;
  ASSERT_EQ(breakdown.columns.size(), names.size());
  for (int p = 0; p < kFramePhases; ++p)
    EXPECT_TRUE(contains(out, std::string("\n| ") + kFramePhaseLabels[p] + " |"))
        << kFramePhaseLabels[p] << " missing in\n"
        << out;
  EXPECT_TRUE(contains(out, "Grouping (read off the recording)")) << out;
  EXPECT_TRUE(contains(out, "shading is the remainder")) << out;
  for (const FrameBreakdownColumn& column : breakdown.columns) {
    const std::string name = column.stage->name;
    EXPECT_EQ(column.recorded_rays[0], column.frame_rays.primary) << name;
    EXPECT_EQ(column.recorded_rays[1], column.frame_rays.shadow) << name;
    EXPECT_EQ(column.recorded_rays[2], column.frame_rays.secondary) << name;
    double shares = 0.0, cpu_shares = 0.0;
    for (int p = 0; p < kFramePhases; ++p)
      if (FramePhase(p) != FramePhase::frame) {
        shares += column.share[p];
        cpu_shares += column.cpu_share[p];
      }
    EXPECT_NEAR(shares, 100.0, 0.01) << name;
    EXPECT_NEAR(cpu_shares, 100.0, 0.01) << name;
    EXPECT_DOUBLE_EQ(column.share[size_t(FramePhase::frame)], 100.0) << name;
    EXPECT_EQ(column.runs, 1) << name;
    // The grouping line, with what the recording saw.
    const std::string line = "- " + name + " (" + column.stage->accel + ", " +
                             column.stage->scheduler + "): primary " + column.grouping[0] +
                             "; shadow " + column.grouping[1] + "; secondary " +
                             column.grouping[2] + " (";
    EXPECT_TRUE(contains(out, line)) << line << "\nin\n" << out;
    EXPECT_TRUE(contains(out, "the frame's counts")) << out;
    if (column.stage->accel == std::string("sah")) {
      EXPECT_EQ(column.grouping[0], std::to_string(40 * 30) + " single rays");
    }
    if (column.stage->accel == std::string("wide")) {
      EXPECT_TRUE(contains(column.grouping[0], "packets of 8")) << column.grouping[0];
    }
    EXPECT_EQ(column.secondary.rays, column.frame_rays.secondary) << name;
    EXPECT_EQ(column.shadow.rays, column.frame_rays.shadow) << name;
    if (tracer::find_accel(column.stage->accel)->exact) {
      EXPECT_EQ(column.secondary.differing, 0) << name;
      EXPECT_EQ(column.shadow.differing, 0) << name;
    }
    EXPECT_TRUE(contains(csv.str(), "frame-shading," + name + ",")) << csv.str();
    EXPECT_TRUE(contains(csv.str(), "frame-cpu-shading," + name + ",")) << csv.str();
    EXPECT_TRUE(contains(csv.str(), "frame-shadow-packets8," + name + ",")) << csv.str();
  }
  EXPECT_TRUE(contains(out, "### Secondary and shadow rays: 8 at a time")) << out;
}

}  // namespace
}  // namespace tracelab
