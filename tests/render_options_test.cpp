// The CLI's render flags against the tracer's name tables and the settings'
// ranges: every name of every table is taken, by the CLI parser and by
// resolve_settings, to that row's value; anything else is refused with a
// message naming the flag. The panel reads the same tables and ranges.
#include "app/cli/render_options.h"

#include <gtest/gtest.h>

#include <span>
#include <string>

#include "tracer/base/error.h"
#include "tracer/base/name_table.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

using tracer::RenderSettings;

// The flags parsed as `tracelab render` parses them, then resolved.
RenderSettings parsed(const std::string& flags) {
  CLI::App app;
  RenderOptions options;
  add_render_options(app, options, OptionSet::render);
  app.parse(flags, false);
  return resolve_settings(options);
}

// Why the flags are refused (the CLI's or resolve_settings' message), or ""
// when they are taken.
std::string refusal(const std::string& flags) {
  try {
    parsed(flags);
  } catch (const CLI::ParseError& e) {
    return e.what();
  } catch (const tracer::InputError& e) {
    return e.what();
  }
  return "";
}

// A choice spelled by name on the CLI: the flag, its table, the string
// RenderOptions holds and the RenderSettings field it resolves to.
template <class Value>
struct Choice {
  const char* flag;
  std::span<const tracer::NamedValue<Value>> rows;
  std::string RenderOptions::*name;
  Value RenderSettings::*value;
};

template <class Value>
void expect_every_name_taken(const Choice<Value>& choice) {
  SCOPED_TRACE(choice.flag);
  ASSERT_FALSE(choice.rows.empty());
  for (const tracer::NamedValue<Value>& row : choice.rows) {
    SCOPED_TRACE(row.name);
    EXPECT_EQ(parsed(std::string(choice.flag) + " " + row.name).*choice.value, row.value);
    RenderOptions options;
    options.*choice.name = row.name;
    EXPECT_EQ(resolve_settings(options).*choice.value, row.value);
  }
}

template <class Value>
void expect_unknown_refused(const Choice<Value>& choice) {
  SCOPED_TRACE(choice.flag);
  const std::string message = refusal(std::string(choice.flag) + " not-a-name");
  EXPECT_NE(message.find(choice.flag), std::string::npos) << message;
  // resolve_settings checks too: RenderOptions filled in by code skips the CLI.
  RenderOptions options;
  options.*choice.name = "not-a-name";
  try {
    resolve_settings(options);
    ADD_FAILURE() << "accepted an unknown name";
  } catch (const tracer::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(choice.flag), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(tracer::joined_names(choice.rows)), std::string::npos)
        << e.what() << " does not list the names";
  }
}

const Choice<tracer::BuildMode> kBuild{"--build", tracer::build_modes(), &RenderOptions::build,
                                       &RenderSettings::build};
const Choice<bool> kPackets{"--packets", tracer::packet_modes(), &RenderOptions::packets,
                            &RenderSettings::packets};
const Choice<tracer::OffsetMethod> kOffset{"--offset", tracer::offset_methods(),
                                           &RenderOptions::offset, &RenderSettings::offset};
const Choice<tracer::Intersector> kIntersector{"--intersector", tracer::intersectors(),
                                               &RenderOptions::intersector,
                                               &RenderSettings::intersector};

TEST(RenderOptions, TakesEveryNameOfTheSmallTables) {
  expect_every_name_taken(kBuild);
  expect_every_name_taken(kPackets);
  expect_every_name_taken(kOffset);
  expect_every_name_taken(kIntersector);
}

TEST(RenderOptions, RefusesUnknownNamesNamingTheFlag) {
  expect_unknown_refused(kBuild);
  expect_unknown_refused(kPackets);
  expect_unknown_refused(kOffset);
  expect_unknown_refused(kIntersector);
  for (const char* flag : {"--stage", "--accel", "--scheduler"}) {
    const std::string message = refusal(std::string(flag) + " not-a-name");
    EXPECT_NE(message.find(flag), std::string::npos) << message;
    EXPECT_NE(message.find("not-a-name"), std::string::npos) << message;
  }
}

TEST(RenderOptions, TakesEveryStageStructureAndScheduler) {
  for (const tracer::StagePreset& stage : tracer::stage_presets()) {
    SCOPED_TRACE(stage.name);
    const RenderSettings s = parsed(std::string("--stage ") + stage.name);
    EXPECT_EQ(s.accel, stage.accel);
    EXPECT_EQ(s.scheduler, stage.scheduler);
  }
  for (const tracer::AccelKind& kind : tracer::accel_kinds())
    EXPECT_EQ(parsed(std::string("--accel ") + kind.name).accel, kind.name);
  for (const tracer::SchedulerKind& kind : tracer::scheduler_kinds())
    EXPECT_EQ(parsed(std::string("--scheduler ") + kind.name).scheduler, kind.name);
  // --accel and --scheduler override the stage's halves.
  const RenderSettings pair = parsed("--stage sequential --accel wide");
  EXPECT_EQ(pair.accel, "wide");
  EXPECT_EQ(pair.scheduler, tracer::find_stage("sequential")->scheduler);
}

TEST(RenderOptions, NoFlagsGiveTheDefaultSettings) {
  EXPECT_EQ(parsed(""), RenderSettings{});
  EXPECT_EQ(resolve_settings(RenderOptions{}), RenderSettings{});
}

// The help lists every name of every table, and each choice's default.
TEST(RenderOptions, HelpListsTheTables) {
  CLI::App app;
  RenderOptions options;
  add_render_options(app, options, OptionSet::render);
  const std::string help = app.help();
  const auto expect_listed = [&](auto rows) {
    for (const auto& row : rows) EXPECT_NE(help.find(row.name), std::string::npos) << row.name;
  };
  expect_listed(tracer::stage_presets());
  expect_listed(tracer::accel_kinds());
  expect_listed(tracer::scheduler_kinds());
  expect_listed(tracer::build_modes());
  expect_listed(tracer::packet_modes());
  expect_listed(tracer::offset_methods());
  expect_listed(tracer::intersectors());
  const RenderSettings defaults;
  for (const std::string& shown :
       {std::string("--build TEXT:{sequential,parallel}=") +
            tracer::build_mode_name(defaults.build),
        std::string("--packets TEXT:{on,off}=") + tracer::packet_mode_name(defaults.packets),
        std::string("=") + tracer::offset_method_name(defaults.offset),
        std::string("=") + tracer::intersector_name(defaults.intersector)})
    EXPECT_NE(help.find(shown), std::string::npos) << shown << " not in\n" << help;
}

// Each ranged flag takes both ends of its field's range and refuses one
// past either, naming the flag (the CLI's check or validate_settings').
TEST(RenderOptions, TakesEachFieldsRangeAndNoMore) {
  struct Ranged {
    const char* flag;
    const char* named;  // the flag the refusal names (--max-depth is --bounces)
    tracer::SettingRange range;
    int RenderSettings::*field;
  };
  using R = RenderSettings;
  const Ranged ranged[] = {
      {"--width", "--width", R::kImageEdgeRange, &R::width},
      {"--height", "--height", R::kImageEdgeRange, &R::height},
      {"--threads", "--threads", R::kThreadsRange, &R::threads},
      {"--bvh-depth", "--bvh-depth", R::kBvhDepthRange, &R::bvh_depth},
      {"--leaf-size", "--leaf-size", R::kLeafSizeRange, &R::leaf_size},
      {"--bounces", "--bounces", R::kBouncesRange, &R::bounces},
      {"--max-depth", "--bounces", R::kBouncesRange, &R::bounces},
      {"--spp", "--spp", R::kSppRange, &R::spp},
      {"--light-samples", "--light-samples", R::kLightSamplesRange, &R::light_samples},
  };
  for (const Ranged& r : ranged) {
    SCOPED_TRACE(r.flag);
    for (int value : {r.range.min, r.range.max})
      EXPECT_EQ(parsed(std::string(r.flag) + " " + std::to_string(value)).*r.field, value);
    for (int value : {r.range.min - 1, r.range.max + 1}) {
      const std::string message = refusal(std::string(r.flag) + " " + std::to_string(value));
      EXPECT_NE(message.find(r.named), std::string::npos) << value << ": '" << message << "'";
    }
  }
}

}  // namespace
}  // namespace tracelab
