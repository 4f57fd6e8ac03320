#pragma once
// The name tables the CLI, the bench and the viewer all read. A stage is a
// pair (accel structure, scheduler); the report's stages are presets.
// A new structure or scheduler is one new file and one new row here. Rows
// have a name and a summary like base/name_table.h's NamedValue, so its
// helpers (find_by_name, names_of, joined_names) serve these tables too.
#include <memory>
#include <span>
#include <string>

#include "tracer/accel/accel.h"
#include "tracer/base/name_table.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"
#include "tracer/schedule/scheduler.h"

namespace tracer {

struct AccelKind {
  const char* name;
  const char* summary;
  bool uses_tree_settings;  // reads bvh_depth, leaf_size and build
  std::unique_ptr<Accel> (*build)(const Scene&, const RenderSettings&);
  // True when the structure gives the sequential image bit for bit (its own
  // triangle test is intersect_triangle()'s arithmetic). Only a third-party
  // kernel (Embree) is not: the parity tests and the bench measure its
  // difference instead of requiring none.
  bool exact = true;
  // True when its traversal fills TraversalCounters (boxes and triangles
  // tested). Embree's kernel does not say what it tested.
  bool counts_traversal = true;
};

struct SchedulerKind {
  const char* name;
  const char* summary;
  bool uses_threads;  // reads RenderSettings::threads
  std::unique_ptr<Scheduler> (*make)(int threads);
};

struct StagePreset {
  const char* name;
  const char* accel;
  const char* scheduler;
  const char* summary;
  double report_ms;  // the Minho report's time (1024x768, CornellBox-Water); 0: not in the report
};

std::span<const AccelKind> accel_kinds();
std::span<const SchedulerKind> scheduler_kinds();
std::span<const StagePreset> stage_presets();

// nullptr when the name is unknown.
const AccelKind* find_accel(const std::string& name);
const SchedulerKind* find_scheduler(const std::string& name);
const StagePreset* find_stage(const std::string& name);
// The preset matching the settings' pair, or nullptr for a custom pair.
const StagePreset* stage_of(const RenderSettings& settings);
// The preset's name, or "accel+scheduler" for a custom pair: a stage in
// tables, labels and file names.
std::string stage_label(const RenderSettings& settings);
// "a, b, c": for error messages and help text.
std::string accel_names();
std::string scheduler_names();
std::string stage_names();

}  // namespace tracer
