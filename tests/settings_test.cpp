// RenderSettings validation (renderer.h) against each field's range
// (render_settings.h), and the name tables (stage_table.h and beside each
// enum) the CLI, the bench and the viewer share.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>

#include "tracer/base/error.h"
#include "tracer/base/name_table.h"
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
  expect_unique_listed_names(build_modes(), joined_names(build_modes()));
  expect_unique_listed_names(packet_modes(), joined_names(packet_modes()));
  expect_unique_listed_names(offset_methods(), joined_names(offset_methods()));
  expect_unique_listed_names(intersectors(), joined_names(intersectors()));
}

// Each small table names every value once, and the *_name functions the
// stats and the bench print read the same rows.
template <typename Value>
void expect_round_trip(std::span<const NamedValue<Value>> rows, const char* (*name)(Value)) {
  for (const NamedValue<Value>& row : rows) {
    SCOPED_TRACE(row.name);
    EXPECT_STREQ(name_of(rows, row.value), row.name) << "two rows share a value";
    EXPECT_STREQ(name(row.value), row.name);
    ASSERT_NE(find_by_name(rows, row.name), nullptr);
    EXPECT_EQ(find_by_name(rows, row.name)->value, row.value);
  }
  EXPECT_EQ(find_by_name(rows, "nope"), nullptr);
}

TEST(Settings, SmallTablesNameEachValueOnce) {
  expect_round_trip(build_modes(), build_mode_name);
  expect_round_trip(packet_modes(), packet_mode_name);
  expect_round_trip(offset_methods(), offset_method_name);
  expect_round_trip(intersectors(), intersector_name);
  ASSERT_EQ(build_modes().size(), 2u);
  ASSERT_EQ(packet_modes().size(), 2u);
  ASSERT_EQ(offset_methods().size(), 2u);
  ASSERT_EQ(intersectors().size(), 2u);
  EXPECT_EQ(parse_intersector("watertight"), Intersector::watertight);
  EXPECT_EQ(parse_intersector("mt"), Intersector::moller_trumbore);
  EXPECT_EQ(parse_intersector("nope"), std::nullopt);
}

// validate_settings takes each field's range (render_settings.h), both ends,
// and refuses one past either end naming the flag; the viewer's slider stays
// inside it, apart from the "choose for me" value at the slider's left end.
TEST(Settings, EachFieldHasOneRange) {
  using R = RenderSettings;
  struct Ranged {
    const char* flag;
    SettingRange range;
    std::optional<SettingRange> slider;
    std::optional<int> automatic;
    int RenderSettings::*field;
  };
  const Ranged ranged[] = {
      {"--width", R::kImageEdgeRange, {}, {}, &R::width},
      {"--height", R::kImageEdgeRange, {}, {}, &R::height},
      {"--threads", R::kThreadsRange, R::kThreadsSliderRange, R::kAllCores, &R::threads},
      {"--bvh-depth", R::kBvhDepthRange, {}, R::kAutoBvhDepth, &R::bvh_depth},
      {"--leaf-size", R::kLeafSizeRange, R::kLeafSizeSliderRange, {}, &R::leaf_size},
      {"--bounces", R::kBouncesRange, R::kBouncesSliderRange, {}, &R::bounces},
      {"--spp", R::kSppRange, R::kSppSliderRange, {}, &R::spp},
      {"--light-samples",
       R::kLightSamplesRange,
       R::kLightSamplesSliderRange,
       {},
       &R::light_samples},
  };
  for (const Ranged& r : ranged) {
    SCOPED_TRACE(r.flag);
    const int default_value = RenderSettings{}.*r.field;
    EXPECT_TRUE(r.range.contains(default_value) || default_value == r.automatic);
    for (int value : {r.range.min, r.range.max}) {
      RenderSettings s;
      s.*r.field = value;
      EXPECT_NO_THROW(validate_settings(s)) << value;
    }
    for (int value : {r.range.min - 1, r.range.max + 1}) {
      if (value == r.automatic) continue;
      RenderSettings s;
      s.*r.field = value;
      expect_rejected(s, r.flag);
    }
    if (r.automatic) {
      RenderSettings s;
      s.*r.field = *r.automatic;
      EXPECT_NO_THROW(validate_settings(s));
    }
    if (r.slider) {
      EXPECT_TRUE(r.range.contains(r.slider->min) || r.slider->min == r.automatic);
      EXPECT_TRUE(r.range.contains(r.slider->max));
      EXPECT_LT(r.slider->max, r.range.max) << "no narrower than the full range: use that";
    }
  }
}

}  // namespace
}  // namespace tracer
