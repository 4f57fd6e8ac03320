// RenderSettings validation (renderer.h) and the name tables (stage_table.h)
// the CLI, the bench and the viewer share.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <span>
#include <string>

#include "tracer/base/error.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

// validate_settings must reject the settings with a message naming the flag.
void expect_rejected(const RenderSettings& settings, const std::string& flag) {
  try {
    validate_settings(settings);
    ADD_FAILURE() << "accepted; expected an InputError naming " << flag;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(flag), std::string::npos)
        << "'" << e.what() << "' does not name " << flag;
  }
}

TEST(Settings, DefaultsAreValid) { EXPECT_NO_THROW(validate_settings(RenderSettings{})); }

TEST(Settings, RejectsBadWidthAndHeight) {
  for (int bad : {0, -3, 100000}) {
    SCOPED_TRACE(bad);
    RenderSettings s;
    s.width = bad;
    expect_rejected(s, "--width");
    s = RenderSettings{};
    s.height = bad;
    expect_rejected(s, "--height");
  }
}

TEST(Settings, RejectsNegativeThreads) {
  RenderSettings s;
  s.threads = -1;
  expect_rejected(s, "--threads");
  s.threads = 0;  // 0: the machine's cores
  EXPECT_NO_THROW(validate_settings(s));
}

TEST(Settings, RejectsBvhDepthOutOfRange) {
  RenderSettings s;
  s.bvh_depth = 99;
  expect_rejected(s, "--bvh-depth");
  s.bvh_depth = -2;
  expect_rejected(s, "--bvh-depth");
  for (int depth : {-1, 0, 16}) {
    s.bvh_depth = depth;
    EXPECT_NO_THROW(validate_settings(s)) << depth;
  }
}

TEST(Settings, RejectsBadLeafSizeAndMaxDepth) {
  RenderSettings s;
  s.leaf_size = 0;
  expect_rejected(s, "--leaf-size");
  s = RenderSettings{};
  s.bounces = -1;
  expect_rejected(s, "--bounces");
}

TEST(Settings, RejectsUnknownAccelerationAndScheduler) {
  RenderSettings s;
  s.accel = "kd-tree";
  expect_rejected(s, "--accel");
  expect_rejected(s, "kd-tree");
  s = RenderSettings{};
  s.scheduler = "work-stealing";
  expect_rejected(s, "--scheduler");
  expect_rejected(s, "work-stealing");
}

TEST(Settings, RejectsBadCameraAndLights) {
  RenderSettings s;
  s.vertical_fov_degrees = 180.0f;
  expect_rejected(s, "--fov");
  s = RenderSettings{};
  s.lights = {PointLight{{0.0f, 1.0f, 0.0f}, -1.0f}};
  expect_rejected(s, "--light");
}

TEST(Settings, RendererRejectsBeforeBuilding) {
  Renderer renderer(std::make_shared<const Scene>(make_triangle_scene(
      {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}, "one triangle")));
  RenderSettings s;
  s.width = 0;
  EXPECT_THROW(renderer.prepare(s), InputError);
}

TEST(Settings, PresetsNameExistingRows) {
  ASSERT_FALSE(stage_presets().empty());
  for (const StagePreset& stage : stage_presets()) {
    SCOPED_TRACE(stage.name);
    EXPECT_NE(find_accel(stage.accel), nullptr) << stage.accel;
    EXPECT_NE(find_scheduler(stage.scheduler), nullptr) << stage.scheduler;
    EXPECT_EQ(find_stage(stage.name), &stage);
    RenderSettings s;
    s.accel = stage.accel;
    s.scheduler = stage.scheduler;
    EXPECT_EQ(stage_of(s), &stage);
    EXPECT_NO_THROW(validate_settings(s));
  }
  // The parity tests and the bench compare every stage with this one.
  const StagePreset* sequential = find_stage("sequential");
  ASSERT_NE(sequential, nullptr);
  EXPECT_STREQ(sequential->accel, "nested");
  EXPECT_STREQ(sequential->scheduler, "sequential");
  // The default settings are the last, fastest stage.
  EXPECT_NE(stage_of(RenderSettings{}), nullptr);
}

TEST(Settings, UnknownNamesNotFound) {
  EXPECT_EQ(find_stage("nope"), nullptr);
  EXPECT_EQ(find_accel("nope"), nullptr);
  EXPECT_EQ(find_scheduler("nope"), nullptr);
  EXPECT_EQ(find_stage(""), nullptr);
  RenderSettings s;
  s.accel = "flat";
  s.scheduler = "sequential";
  EXPECT_EQ(stage_of(s), nullptr) << "a custom pair is no preset";
}

template <typename Row>
void expect_unique_listed_names(std::span<const Row> rows, const std::string& listed) {
  std::set<std::string> names;
  for (const Row& row : rows) {
    EXPECT_TRUE(names.insert(row.name).second) << "duplicate name " << row.name;
    EXPECT_NE(listed.find(row.name), std::string::npos) << row.name << " missing from " << listed;
    EXPECT_NE(std::string(row.summary), "") << row.name;
  }
}

TEST(Settings, NamesUnique) {
  expect_unique_listed_names(accel_kinds(), accel_names());
  expect_unique_listed_names(scheduler_kinds(), scheduler_names());
  expect_unique_listed_names(stage_presets(), stage_names());
}

}  // namespace
}  // namespace tracer
