#include "app/cli/render_options.h"

#include <cmath>
#include <filesystem>
#include <span>
#include <sstream>
#include <system_error>

#include "app/io/view_file.h"
#include "tracer/base/error.h"
#include "tracer/base/name_table.h"
#include "tracer/geometry/coordinate_range.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"
#include "tracer/scene/scene_reader.h"

namespace tracelab {
namespace {

glm::vec3 to_vec3(const std::vector<float>& values, const char* flag) {
  if (values.size() != 3) throw tracer::InputError(std::string(flag) + " needs x,y,z");
  for (float v : values)
    if (!std::isfinite(v)) throw tracer::InputError(std::string(flag) + " needs finite numbers");
  return {values[0], values[1], values[2]};
}

tracer::PointLight parse_light(const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) {
    try {
      size_t used = 0;
      values.push_back(std::stof(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw tracer::InputError("--light '" + text + "': '" + part + "' is not a number");
    }
  }
  if (values.size() != 3 && values.size() != 4)
    throw tracer::InputError("--light '" + text + "': expected x,y,z or x,y,z,intensity");
  tracer::PointLight light;
  light.position = to_vec3({values[0], values[1], values[2]}, "--light");
  if (values.size() == 4) light.intensity = values[3];
  if (!(light.intensity >= 0.0f && light.intensity <= tracer::kMaxLightIntensity))
    throw tracer::InputError("--light '" + text + "': intensity must be from 0 to 1e6");
  if (!tracer::within_view_range(light.position))
    throw tracer::InputError("--light '" + text +
                             "': the position must lie within +-4e12 (float ray arithmetic "
                             "overflows beyond)");
  return light;
}

// A field's range (render_settings.h) as the CLI's check.
CLI::Range in_range(const tracer::SettingRange& range) { return CLI::Range(range.min, range.max); }

// "lead: a (what a does); b (what b does)", from the choice's table.
template <class Value>
std::string choice_help(const char* lead, std::span<const tracer::NamedValue<Value>> rows) {
  std::string help = std::string(lead) + ": ";
  for (const tracer::NamedValue<Value>& row : rows)
    help += std::string(&row == rows.data() ? "" : "; ") + row.name + " (" + row.summary + ")";
  return help;
}

// A flag taking one name of rows, shown with value's name as its default.
template <class Value>
void add_choice(CLI::App& command, const char* flag, std::string& name, const char* lead,
                std::span<const tracer::NamedValue<Value>> rows, Value value) {
  command.add_option(flag, name, choice_help(lead, rows))
      ->check(CLI::IsMember(tracer::names_of(rows)))
      ->default_str(tracer::name_of(rows, value));
}

// The value called name in rows; an empty name keeps value.
template <class Value>
void resolve_choice(const std::string& name, std::span<const tracer::NamedValue<Value>> rows,
                    const char* flag, const char* what, Value& value) {
  if (name.empty()) return;
  const tracer::NamedValue<Value>* row = tracer::find_by_name(rows, name);
  if (!row)
    throw tracer::InputError(std::string(flag) + ": unknown " + what + " '" + name +
                             "' (known: " + tracer::joined_names(rows) + ")");
  value = row->value;
}

// Anything there, even what cannot be read: read_view_file says what is wrong.
bool exists(const std::string& path) {
  std::error_code error;
  return std::filesystem::symlink_status(path, error).type() !=
         std::filesystem::file_type::not_found;
}

}  // namespace

void add_render_options(CLI::App& command, RenderOptions& o, OptionSet set) {
  using R = tracer::RenderSettings;
  R& s = o.settings;
  command.add_option(
      "scene", o.scene,
      "Scene file: " + std::string(tracer::kSceneFormats) + " (default: the bundled scene)");
  command.add_option("--width", s.width, "Image width in pixels")->capture_default_str();
  command.add_option("--height", s.height, "Image height in pixels")->capture_default_str();
  command.add_option("--threads", s.threads, "Worker threads for pooled schedulers")
      ->check(in_range(R::kThreadsRange))
      ->default_str("cores");
  command.add_option("--bvh-depth", s.bvh_depth, "Octree depth limit (0: one leaf)")
      ->check(in_range(R::kBvhDepthRange))
      ->default_str("auto, from the triangle count");
  command.add_option("--leaf-size", s.leaf_size, "Triangles per leaf at most")
      ->check(in_range(R::kLeafSizeRange))
      ->capture_default_str();
  add_choice(command, "--build", o.build, "Tree build", tracer::build_modes(), s.build);
  add_choice(command, "--packets", o.packets, "Ray packets", tracer::packet_modes(), s.packets);
  command.add_option("--eye", o.eye, "Camera position x,y,z")->delimiter(',')->expected(3);
  command.add_option("--target", o.target, "Camera target x,y,z")->delimiter(',')->expected(3);
  command.add_option("--up", o.up, "Camera up vector x,y,z")->delimiter(',')->expected(3);
  std::ostringstream fov;
  fov << s.vertical_fov_degrees;
  command.add_option("--fov", o.fov, "Vertical field of view, degrees")->default_str(fov.str());
  command.add_option("--light", o.lights, "Point light x,y,z[,intensity] (repeatable)");
  if (set == OptionSet::render) {
    command.add_option("--view-file", o.view_file,
                       "Named camera views, one a line (docs/view-file.md); the viewer saves "
                       "views there");
    command.add_option("--view", o.view,
                       "Camera: the view of this name in --view-file, or built-in ('" +
                           builtin_views()[0].name + "')");
  }
  command
      .add_option("--bounces,--max-depth", s.bounces, "Mirror/glass bounces after the primary hit")
      ->check(in_range(R::kBouncesRange))
      ->capture_default_str();
  command.add_option("--spp", s.spp, "Samples per pixel (correlated multi-jittered)")
      ->check(in_range(R::kSppRange))
      ->capture_default_str();
  command
      .add_option("--light-samples", s.light_samples,
                  "Shadow rays per shading point to the emissive triangles (0: point lights)")
      ->check(in_range(R::kLightSamplesRange))
      ->capture_default_str();
  add_choice(command, "--offset", o.offset, "Secondary ray origins", tracer::offset_methods(),
             s.offset);
  add_choice(command, "--intersector", o.intersector, "Triangle test", tracer::intersectors(),
             s.intersector);
  command.add_option("--seed", s.seed, "Seed of the sample pattern")->capture_default_str();
  if (set == OptionSet::render) {
    command.add_option("--stage", o.stage, "Optimisation stage: " + tracer::stage_names())
        ->default_str(tracer::stage_of(s) ? tracer::stage_of(s)->name : "custom");
    command.add_option("--accel", o.accel, "Acceleration structure: " + tracer::accel_names());
    command.add_option("--scheduler", o.scheduler, "Scheduler: " + tracer::scheduler_names());
  }
}

tracer::RenderSettings resolve_settings(const RenderOptions& o) {
  tracer::RenderSettings s = o.settings;
  if (!o.stage.empty()) {
    const tracer::StagePreset* stage = tracer::find_stage(o.stage);
    if (!stage)
      throw tracer::InputError("--stage: unknown stage '" + o.stage +
                               "' (known: " + tracer::stage_names() + ")");
    s.accel = stage->accel;
    s.scheduler = stage->scheduler;
  }
  if (!o.accel.empty()) s.accel = o.accel;
  if (!o.scheduler.empty()) s.scheduler = o.scheduler;
  resolve_choice(o.build, tracer::build_modes(), "--build", "build mode", s.build);
  resolve_choice(o.packets, tracer::packet_modes(), "--packets", "packets value", s.packets);
  resolve_choice(o.offset, tracer::offset_methods(), "--offset", "offset method", s.offset);
  resolve_choice(o.intersector, tracer::intersectors(), "--intersector", "triangle test",
                 s.intersector);
  if (o.fov) s.vertical_fov_degrees = *o.fov;
  // A view file that exists must be good, whether or not --view picks from it.
  std::vector<NamedView> listed;
  if (!o.view_file.empty() && (!o.view.empty() || exists(o.view_file)))
    listed = read_view_file(o.view_file);
  if (!o.view.empty()) {
    if (!o.eye.empty() || !o.target.empty() || !o.up.empty() || o.fov)
      throw tracer::InputError("--view and --eye/--target/--up/--fov: give one or the other");
    const NamedView* view = find_view(listed, o.view);
    if (!view) {
      std::string known;
      for (const NamedView& v : builtin_views())
        known += (known.empty() ? "'" : ", '") + v.name + "'";
      for (const NamedView& v : listed) known += ", '" + v.name + "'";
      throw tracer::InputError("--view '" + o.view + "': no such view in " +
                               (o.view_file.empty() ? std::string("the built-in views")
                                                    : o.view_file + " or the built-in views") +
                               " (known: " + known + ")");
    }
    s.camera = view->camera;
    s.vertical_fov_degrees = view->camera.vertical_fov_degrees;
  } else if (!o.eye.empty() || !o.target.empty() || !o.up.empty()) {
    if (o.eye.empty() || o.target.empty())
      throw tracer::InputError("--eye and --target must be given together");
    tracer::CameraSettings camera;
    camera.eye = to_vec3(o.eye, "--eye");
    camera.target = to_vec3(o.target, "--target");
    if (!o.up.empty()) camera.up = to_vec3(o.up, "--up");
    camera.vertical_fov_degrees = s.vertical_fov_degrees;
    s.camera = camera;
  }
  s.lights.clear();
  for (const std::string& light : o.lights) s.lights.push_back(parse_light(light));
  tracer::validate_settings(s);
  return s;
}

}  // namespace tracelab
