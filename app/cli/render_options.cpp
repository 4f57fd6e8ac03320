#include "app/cli/render_options.h"

#include <cmath>
#include <sstream>

#include "tracer/base/error.h"
#include "tracer/render/renderer.h"
#include "tracer/render/stage_table.h"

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
  if (!std::isfinite(light.intensity) || light.intensity < 0.0f)
    throw tracer::InputError("--light '" + text + "': intensity must be finite and >= 0");
  return light;
}

}  // namespace

void add_render_options(CLI::App& command, RenderOptions& o, OptionSet set) {
  tracer::RenderSettings& s = o.settings;
  command.add_option("scene", o.scene, "Wavefront OBJ file (default: the bundled scene)");
  command.add_option("--width", s.width, "Image width in pixels")->capture_default_str();
  command.add_option("--height", s.height, "Image height in pixels")->capture_default_str();
  command.add_option("--threads", s.threads, "Worker threads for pooled schedulers")
      ->check(CLI::Range(1, 1024))
      ->default_str("cores");
  command.add_option("--bvh-depth", s.bvh_depth, "Octree depth limit (0: one leaf)")
      ->check(CLI::Range(0, 16))
      ->default_str("auto, from the triangle count");
  command.add_option("--leaf-size", s.leaf_size, "Triangles per leaf at most")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  command.add_option("--build", o.build, "Tree build: sequential or parallel (std::async)")
      ->check(CLI::IsMember({"sequential", "parallel"}))
      ->capture_default_str();
  command
      .add_option("--packets", o.packets,
                  "Primary rays in 4x2 packets where the structure has a packet kernel (wide)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  command.add_option("--eye", o.eye, "Camera position x,y,z")->delimiter(',')->expected(3);
  command.add_option("--target", o.target, "Camera target x,y,z")->delimiter(',')->expected(3);
  command.add_option("--up", o.up, "Camera up vector x,y,z")->delimiter(',')->expected(3);
  command.add_option("--fov", o.fov, "Vertical field of view, degrees")->default_str("45");
  command.add_option("--light", o.lights, "Point light x,y,z[,intensity] (repeatable)");
  command
      .add_option("--bounces,--max-depth", s.bounces, "Mirror/glass bounces after the primary hit")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  command.add_option("--spp", s.spp, "Samples per pixel (correlated multi-jittered)")
      ->check(CLI::Range(1, 1 << 16))
      ->capture_default_str();
  command
      .add_option("--light-samples", s.light_samples,
                  "Shadow rays per shading point to the emissive triangles (0: point lights)")
      ->check(CLI::Range(0, 1 << 16))
      ->capture_default_str();
  command
      .add_option("--offset", o.offset, "Secondary ray origins: epsilon or robust (Wächter-Binder)")
      ->check(CLI::IsMember({"epsilon", "robust"}))
      ->capture_default_str();
  command
      .add_option("--intersector", o.intersector,
                  "Triangle test: mt (Moller-Trumbore) or watertight (Woop-Benthin-Wald)")
      ->check(CLI::IsMember({"mt", "watertight"}))
      ->capture_default_str();
  command.add_option("--seed", s.seed, "Seed of the sample pattern")->capture_default_str();
  if (set == OptionSet::render) {
    command.add_option("--stage", o.stage, "Optimisation stage: " + tracer::stage_names())
        ->default_str("octree");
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
  s.build = o.build == "parallel" ? tracer::BuildMode::parallel : tracer::BuildMode::sequential;
  s.packets = o.packets == "on";
  s.offset = o.offset == "robust" ? tracer::OffsetMethod::robust : tracer::OffsetMethod::epsilon;
  s.intersector = *tracer::parse_intersector(o.intersector);  // CLI checked the name
  if (o.fov) s.vertical_fov_degrees = *o.fov;
  if (!o.eye.empty() || !o.target.empty() || !o.up.empty()) {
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
