#include "app/io/reference_images.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tracer/base/error.h"
#include "tracer/base/read_file.h"
#include "tracer/image/exr_image.h"
#include "tracer/image/image_format.h"
#include "tracer/render/area_lights.h"
#include "tracer/render/renderer.h"
#include "tracer/render/sample_stream.h"

namespace tracelab {
namespace {

// FNV-1a over bytes, then mixed: a cache key, not a defence against anyone.
class KeyHash {
 public:
  void add(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ull;
  }
  template <typename T>
  void add_value(const T& value) {
    add(&value, sizeof value);
  }
  uint64_t value() const { return tracer::mix_bits(hash_); }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace

LightModel light_model(const tracer::RenderSettings& settings) {
  return settings.light_samples > 0 ? LightModel::area : LightModel::point;
}

const char* light_model_name(LightModel model) {
  return model == LightModel::area ? "area lights" : "point lights";
}

tracer::RenderSettings reference_settings(const tracer::RenderSettings& view,
                                          const tracer::Scene& scene) {
  tracer::RenderSettings r = view;
  r.spp = kReferenceSpp;
  // Light samples need emissive triangles (the renderer refuses them
  // otherwise): a scene without any has only the point-light reference.
  const bool area = light_model(view) == LightModel::area && !tracer::AreaLights(scene).empty();
  r.light_samples = area ? kReferenceLightSamples : 0;
  r.bounces = kReferenceBounces;
  r.offset = tracer::OffsetMethod::robust;
  r.intersector = tracer::Intersector::watertight;
  r.seed = 0x7ef;  // not the default seed: the reference's noise is independent of the images'
  r.pass = 0;
  // Any exact stage gives the same image: the fastest one.
  r.accel = "wide";
  r.scheduler = "tiles";
  r.threads = 0;
  r.bvh_depth = -1;
  r.build = tracer::BuildMode::parallel;
  return r;
}

std::string cache_directory() {
  if (const char* dir = std::getenv("TRACELAB_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/tracelab";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/tracelab";
  return ".tracelab-cache";
}

std::string reference_path(const std::string& scene_file, const tracer::RenderSettings& r) {
  KeyHash key;
  const std::string version = "tracelab-reference-3";
  key.add(version.data(), version.size());
  // The scene was loaded from this file, so it is a regular file within the limit.
  const std::string text =
      tracer::read_regular_file(scene_file, "scene", tracer::kMaxSceneFileBytes);
  key.add(text.data(), text.size());
  // What changes the picture; the structure and scheduler cannot (exact stages).
  for (int v : {r.width, r.height, r.spp, r.light_samples, r.bounces, int(r.offset),
                int(r.intersector), int(r.seed)})
    key.add_value(v);
  key.add_value(r.ambient);
  key.add_value(r.vertical_fov_degrees);
  key.add_value(r.camera.has_value());
  if (r.camera) {
    key.add_value(r.camera->eye);
    key.add_value(r.camera->target);
    key.add_value(r.camera->up);
    key.add_value(r.camera->vertical_fov_degrees);
  }
  for (const tracer::PointLight& light : r.lights) {
    key.add_value(light.position);
    key.add_value(light.intensity);
  }
  char name[64];
  std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(key.value()));
  const std::string stem = std::filesystem::path(scene_file).stem().string();
  return cache_directory() + "/references/" + stem + "-" + std::to_string(r.width) + "x" +
         std::to_string(r.height) + "-" + name + ".exr";
}

std::string cached_reference_file(const std::string& path) {
  if (tracer::is_regular_file(path)) return path;
  const std::string pfm = std::filesystem::path(path).replace_extension(".pfm").string();
  return tracer::is_regular_file(pfm) ? pfm : "";
}

bool usable_reference(const tracer::FloatImage& image, const tracer::RenderSettings& reference) {
  if (image.width != reference.width || image.height != reference.height) return false;
  for (const glm::vec3& p : image.rgb)
    if (!(p.x >= 0.0f && p.y >= 0.0f && p.z >= 0.0f) || !std::isfinite(p.x + p.y + p.z))
      return false;
  return true;
}

std::optional<Reference> read_cached_reference(const std::string& path,
                                               const tracer::RenderSettings& settings) {
  const std::string file = cached_reference_file(path);  // the EXR, or an older PFM
  if (file.empty()) return std::nullopt;
  try {
    Reference reference;
    reference.path = file;
    reference.image = tracer::read_float_image(file);
    if (usable_reference(reference.image, settings)) {
      reference.cached = true;
      return reference;
    }
    std::fprintf(stderr,
                 "tracelab: warning: %s: a cached reference of another size or with pixels "
                 "that are not finite and >= 0; rendering it again\n",
                 file.c_str());
  } catch (const tracer::InputError& e) {
    std::fprintf(stderr, "tracelab: warning: %s; rendering the reference again\n", e.what());
  }
  return std::nullopt;
}

void announce_reference_render(const tracer::RenderSettings& settings, const std::string& path) {
  std::fprintf(stderr,
               "tracelab: rendering the reference (%dx%d, %d spp, %s, %d light samples, "
               "depth %d, robust offsets, watertight test) for %s\n",
               settings.width, settings.height, settings.spp,
               light_model_name(light_model(settings)), settings.light_samples, settings.bounces,
               path.c_str());
}

void cache_reference(Reference& reference) {
  // The cache only saves time: a folder that cannot hold it (read-only, a
  // file, a full disk) costs the next run a render, not this one its result.
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::path(reference.path).parent_path();
  std::filesystem::create_directories(folder, error);
  try {
    if (error)
      throw tracer::OutputError(folder.string() +
                                ": cannot create the cache folder: " + error.message());
    tracer::write_exr(reference.image, reference.path);
  } catch (const tracer::OutputError& e) {
    std::fprintf(stderr, "tracelab: warning: %s; the reference is not cached\n", e.what());
    reference.path.clear();
  }
}

Reference load_or_render_reference(const std::string& scene_file,
                                   std::shared_ptr<const tracer::Scene> scene,
                                   const tracer::RenderSettings& view) {
  const tracer::RenderSettings settings = reference_settings(view, *scene);
  const std::string path = reference_path(scene_file, settings);
  if (std::optional<Reference> cached = read_cached_reference(path, settings)) return *cached;
  Reference reference;
  reference.path = path;
  announce_reference_render(settings, path);
  tracer::Renderer renderer(std::move(scene));
  tracer::Image encoded;
  const auto start = std::chrono::steady_clock::now();
  renderer.render(settings, encoded, nullptr, nullptr, &reference.image);
  reference.render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  cache_reference(reference);
  return reference;
}

}  // namespace tracelab
