// The CLI's render flags against the tracer's name tables: every name the
// panel offers, the CLI takes, to the same settings.
#include "app/cli/render_options.h"

#include <gtest/gtest.h>

#include "app/display/viewer_panel.h"
#include "tracer/base/error.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

// The panel's combos list exactly the tracer's tables, and the CLI takes every
// name the panel offers to the same pair of structure and scheduler.
TEST(ViewerPanel, OffersWhatTheCliAccepts) {
  const display::PanelChoices choices = display::panel_choices();
  ASSERT_EQ(choices.stages.size(), tracer::stage_presets().size());
  for (size_t i = 0; i < choices.stages.size(); ++i) {
    const tracer::StagePreset& preset = tracer::stage_presets()[i];
    EXPECT_EQ(choices.stages[i], preset.name);
    RenderOptions options;
    options.stage = choices.stages[i];
    const tracer::RenderSettings s = resolve_settings(options);
    EXPECT_EQ(s.accel, preset.accel);
    EXPECT_EQ(s.scheduler, preset.scheduler);
  }
  ASSERT_EQ(choices.structures.size(), tracer::accel_kinds().size());
  for (const std::string& name : choices.structures) {
    RenderOptions options;
    options.accel = name;
    EXPECT_EQ(resolve_settings(options).accel, name);
  }
  ASSERT_EQ(choices.schedulers.size(), tracer::scheduler_kinds().size());
  for (const std::string& name : choices.schedulers) {
    RenderOptions options;
    options.scheduler = name;
    EXPECT_EQ(resolve_settings(options).scheduler, name);
  }
  for (const std::string& mode : choices.build_modes) {
    RenderOptions options;
    options.build = mode;
    EXPECT_EQ(tracer::build_mode_name(resolve_settings(options).build), mode);
  }
  RenderOptions unknown;
  unknown.stage = "not-a-stage";
  EXPECT_THROW(resolve_settings(unknown), tracer::InputError);
}

}  // namespace
}  // namespace tracelab
