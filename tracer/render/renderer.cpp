#include "tracer/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <mutex>
#include <optional>
#include <sstream>
#include <vector>

#include "tracer/accel/octree_bvh.h"
#include "tracer/base/error.h"
#include "tracer/base/thread_cpu_time.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/coordinate_range.h"
#include "tracer/render/pixel_samples.h"
#include "tracer/render/sample_stream.h"
#include "tracer/render/stage_table.h"

namespace tracer {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError(message);
}

uint32_t saturate_u32(uint64_t n) { return n > UINT32_MAX ? UINT32_MAX : uint32_t(n); }

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The radiance of rows y and y + 1 (if inside rect) in 4x2 packets, row by
// row into band (width rect.x1 - rect.x0): each packet's primary rays traced
// together, then shaded together (WhittedShader::shade_primary_packet).
void shade_primary_band(const WhittedShader& shader, const Accel& accel, const Camera& camera,
                        const PixelRect& rect, int y, std::vector<glm::vec3>& band, RayCounts& rays,
                        TraversalCounters& traversal) {
  const int width = rect.x1 - rect.x0;
  const int rows = std::min(2, rect.y1 - y);
  band.resize(size_t(width) * 2);
  for (int x0 = rect.x0; x0 < rect.x1; x0 += 4) {
    const int columns = std::min(4, rect.x1 - x0);
    RayPacket packet;
    camera.primary_packet(x0, y, columns, rows, packet);
    Hit hits[RayPacket::kSize];
    accel.closest_hit_packet(packet, hits, traversal);
    glm::vec3 colours[RayPacket::kSize];
    shader.shade_primary_packet(packet, hits, colours, rays, traversal);
    for (int row = 0, lane = 0; row < rows; ++row)
      for (int column = 0; column < columns; ++column)
        band[size_t(row) * size_t(width) + size_t(x0 - rect.x0 + column)] = colours[lane++];
  }
}

// One sample at the pixel centre and no area lights: the report's tracer,
// with no random number drawn at all. A later progressive pass jitters.
bool sampled_pixels(const RenderSettings& s) {
  return s.spp > 1 || s.light_samples > 0 || s.pass > 0;
}

// The mean of a sampled pixel's samples (sampled_pixels(s)), each primary
// ray traced alone; tree, when given, records their rays. Out of line: the
// pixel traces spp paths, beside which a call is nothing, and inlined into
// the frame's loop it cost a wide frame (packets) 0.15% more instructions.
[[gnu::noinline]] glm::vec3 sampled_pixel_radiance(const WhittedShader& shader,
                                                   const Camera& camera, const RenderSettings& s,
                                                   int x, int y, RayCounts& rays,
                                                   TraversalCounters& traversal, RayTree* tree) {
  const uint32_t first_sample = uint32_t(s.pass) * uint32_t(s.spp);
  const uint64_t pixel = uint64_t(y) * uint64_t(s.width) + uint64_t(x);
  glm::vec3 colour(0.0f);
  for (int sample = 0; sample < s.spp; ++sample) {
    if (tree) tree->begin_sample(sample);
    SampleStream stream(s.seed, pixel, first_sample + uint32_t(sample));
    const glm::vec2 offset =
        render_sample(s.seed, pixel, s.pass, uint32_t(sample), uint32_t(s.spp));
    colour +=
        shader.trace_primary(camera.primary_ray_through(float(x) + offset.x, float(y) + offset.y),
                             rays, traversal, &stream, tree);
  }
  return colour * (1.0f / float(s.spp));
}

// Pixel (x, y)'s radiance as a frame traces it, one primary ray at a time;
// tree, when given, records its rays (Renderer::trace_pixel). sampled is
// sampled_pixels(s), which a frame computes once. Inlined by force: as a
// call, g++'s choice, it cost 57 instructions a pixel, 0.8% of an octree
// frame's (callgrind).
[[gnu::always_inline]] inline glm::vec3 pixel_radiance(
    const WhittedShader& shader, const Camera& camera, const RenderSettings& s, bool sampled, int x,
    int y, RayCounts& rays, TraversalCounters& traversal, RayTree* tree = nullptr) {
  if (!sampled)
    return shader.trace_primary(camera.primary_ray(x, y), rays, traversal, nullptr, tree);
  return sampled_pixel_radiance(shader, camera, s, x, y, rays, traversal, tree);
}

}  // namespace

void validate_settings(const RenderSettings& s) {
  using R = RenderSettings;
  // Each field against its own range (render_settings.h); automatic: the one
  // value outside it that means "choose for me" (threads 0, bvh_depth -1).
  const auto require_in = [](const SettingRange& range, int got, const char* flag,
                             std::optional<int> automatic = std::nullopt) {
    require(range.contains(got) || got == automatic,
            std::string(flag) + " must be between " + std::to_string(range.min) + " and " +
                std::to_string(range.max) + " (got " + std::to_string(got) + ")");
  };
  require_in(R::kImageEdgeRange, s.width, "--width");
  require_in(R::kImageEdgeRange, s.height, "--height");
  require_in(R::kThreadsRange, s.threads, "--threads", R::kAllCores);
  require_in(R::kBvhDepthRange, s.bvh_depth, "--bvh-depth", R::kAutoBvhDepth);
  require_in(R::kLeafSizeRange, s.leaf_size, "--leaf-size");
  require_in(R::kBouncesRange, s.bounces, "--bounces");
  require_in(R::kSppRange, s.spp, "--spp");
  require_in(R::kLightSamplesRange, s.light_samples, "--light-samples");
  // Sample indices pass * spp + i must fit the 32 bits SampleStream takes.
  require(s.pass >= 0 && (int64_t(s.pass) + 1) * int64_t(s.spp) <= int64_t(INT32_MAX),
          "pass " + std::to_string(s.pass) + " at " + std::to_string(s.spp) +
              " spp: sample index out of range");
  require(find_accel(s.accel) != nullptr,
          "--accel: unknown structure '" + s.accel + "' (known: " + accel_names() + ")");
  require(find_scheduler(s.scheduler) != nullptr, "--scheduler: unknown scheduler '" + s.scheduler +
                                                      "' (known: " + scheduler_names() + ")");
  const auto fov_in_range = [](float degrees) {
    return degrees >= kMinFovDegrees && degrees <= kMaxFovDegrees;  // false for NaN
  };
  const auto fov_range = [](float got) {
    std::ostringstream text;
    text << "--fov must be between " << kMinFovDegrees << " and " << kMaxFovDegrees
         << " degrees (got " << got << ")";
    return text.str();
  };
  require(fov_in_range(s.vertical_fov_degrees), fov_range(s.vertical_fov_degrees));
  if (s.camera) {
    require(finite(s.camera->eye) && finite(s.camera->target) && finite(s.camera->up),
            "--eye/--target/--up must be finite numbers");
    require(fov_in_range(s.camera->vertical_fov_degrees),
            fov_range(s.camera->vertical_fov_degrees));
  }
  for (const PointLight& light : s.lights)
    require(within_light_range(light),
            "--light must be x,y,z within +-4e12 with an intensity from 0 to 1e6");
}

void validate_pixel(const RenderSettings& s, int x, int y, const char* flag) {
  require(x >= 0 && x < s.width && y >= 0 && y < s.height,
          std::string(flag) + " " + std::to_string(x) + "," + std::to_string(y) +
              " is outside the " + std::to_string(s.width) + "x" + std::to_string(s.height) +
              " image (x from 0 to " + std::to_string(s.width - 1) + ", y from 0 to " +
              std::to_string(s.height - 1) + ")");
}

Renderer::Renderer(std::shared_ptr<const Scene> scene)
    : scene_(std::move(scene)), automatic_view_(automatic_view(*scene_)), area_lights_(*scene_) {
  const Aabb& bounds = automatic_view_.bounds;
  if (!bounds.empty()) {
    const glm::vec3 magnitude = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
    ray_offset_ = 1e-4f * std::max(glm::length(bounds.extent()),
                                   std::max({magnitude.x, magnitude.y, magnitude.z}));
  }
}
Renderer::~Renderer() = default;

double Renderer::prepare(const RenderSettings& s) {
  const double build_ms = prepare_accel(s);
  const SchedulerKind& scheduler = *find_scheduler(s.scheduler);
  std::string scheduler_key = s.scheduler;
  if (scheduler.uses_threads) scheduler_key += "/" + std::to_string(s.resolved_threads());
  if (!scheduler_ || scheduler_key != scheduler_key_) {
    scheduler_.reset();  // join the old pool first
    scheduler_key_.clear();
    scheduler_ = scheduler.make(s.resolved_threads());
    scheduler_key_ = scheduler_key;
  }
  return build_ms;
}

double Renderer::prepare_accel(const RenderSettings& s) {
  validate_settings(s);
  if (s.light_samples > 0 && area_lights_.empty())
    throw InputError(
        "--light-samples: " + scene_->source +
        " has no emissive triangles (Ke) to sample; use point lights (--light-samples 0)");
  const AccelKind& accel = *find_accel(s.accel);
  std::string accel_key = s.accel + "/" + intersector_name(s.intersector);
  if (accel.uses_tree_settings)
    accel_key += "/" + std::to_string(s.bvh_depth) + "/" + std::to_string(s.leaf_size) + "/" +
                 build_mode_name(s.build);
  double build_ms = 0.0;
  accel_reused_ = accel_ && accel_key == accel_key_;
  if (!accel_reused_) {
    accel_.reset();  // free the old structure before building the new one
    const auto start = std::chrono::steady_clock::now();
    accel_ = accel.build(*scene_, s);
    build_ms = milliseconds_since(start);
    accel_build_ms_ = build_ms;
    accel_key_ = accel_key;
  }
  return build_ms;
}

RayTree Renderer::trace_pixel(const RenderSettings& s, int x, int y) {
  prepare_accel(s);
  validate_pixel(s, x, y);
  const Camera camera(camera_for(s), s.width, s.height);
  const WhittedShader shader(*scene_, *accel_, shading_for(s));
  RayTree tree;
  RayCounts rays;
  TraversalCounters traversal;
  tree.radiance =
      pixel_radiance(shader, camera, s, sampled_pixels(s), x, y, rays, traversal, &tree);
  return tree;
}

CameraSettings Renderer::camera_for(const RenderSettings& s) const {
  if (s.camera) return *s.camera;
  return automatic_camera(automatic_view_, s.vertical_fov_degrees,
                          float(s.width) / float(s.height));
}

ShadingSettings Renderer::shading_for(const RenderSettings& s) const {
  ShadingSettings shading;
  shading.lights = !s.lights.empty() ? s.lights
                   : !scene_->lights.empty()
                       ? scene_->lights  // the file's (glTF)
                       : std::vector<PointLight>{default_light(automatic_view_, camera_for(s))};
  shading.ambient = s.ambient;
  shading.bounces = s.bounces;
  shading.ray_offset = ray_offset_;
  shading.offset = s.offset;
  shading.light_samples = s.light_samples;
  shading.area_lights = &area_lights_;
  return shading;
}

FrameStats Renderer::render(const RenderSettings& s, Image& image, RenderControl* control,
                            TraversalImage* costs, FloatImage* linear) {
  const double build_ms = prepare(s);
  FrameStats stats =
      render_frame(*accel_, s, PixelRect{0, 0, s.width, s.height}, image, control, costs, linear);
  stats.build_ms = build_ms;
  return stats;
}

FrameStats Renderer::render_through(const Accel& accel, const RenderSettings& s, Image& image,
                                    RenderControl* control, FloatImage* linear) {
  const double build_ms = prepare(s);
  FrameStats stats =
      render_frame(accel, s, PixelRect{0, 0, s.width, s.height}, image, control, nullptr, linear);
  stats.build_ms = build_ms;
  return stats;
}

FrameStats Renderer::render_region(const RenderSettings& s, const PixelRect& region, Image& image,
                                   FloatImage* linear, RenderControl* control) {
  const double build_ms = prepare(s);
  require(0 <= region.x0 && region.x0 < region.x1 && region.x1 <= s.width && 0 <= region.y0 &&
              region.y0 < region.y1 && region.y1 <= s.height,
          "region " + std::to_string(region.x0) + "," + std::to_string(region.y0) + " to " +
              std::to_string(region.x1) + "," + std::to_string(region.y1) +
              " is empty or outside the " + std::to_string(s.width) + "x" +
              std::to_string(s.height) + " image");
  FrameStats stats = render_frame(*accel_, s, region, image, control, nullptr, linear);
  stats.build_ms = build_ms;
  return stats;
}

FrameStats Renderer::render_frame(const Accel& accel, const RenderSettings& s,
                                  const PixelRect& region, Image& image, RenderControl* control,
                                  TraversalImage* costs, FloatImage* linear) {
  FrameStats stats;
  stats.tree_cached = accel_reused_;
  stats.tree_build_ms = accel_build_ms_;
  const Camera camera(camera_for(s), s.width, s.height);
  const WhittedShader shader(*scene_, accel, shading_for(s));
  if (image.width != s.width || image.height != s.height) image = Image(s.width, s.height);
  if (costs && (costs->width != s.width || costs->height != s.height))
    costs->resize(s.width, s.height);
  if (linear && (linear->width != s.width || linear->height != s.height))
    *linear = FloatImage(s.width, s.height);
  const bool sampled = sampled_pixels(s);
  // Primary rays in 4x2 packets when the structure has a packet kernel: the
  // same hits (ray_packet.h), traced and shaded a band of two rows ahead of
  // the pixels' output, with the packet's shadow rays to each light grouped
  // too. Not with the cost image, which needs each pixel's own traversal work.
  const bool packets = !sampled && !costs && s.packets && accel.traces_packets();

  std::mutex totals_mutex;
  const auto start = std::chrono::steady_clock::now();
  const RectJob job = [&](const PixelRect& rect) {
    const double cpu_start = thread_cpu_ms();
    RayCounts rays;
    TraversalCounters traversal;
    const auto cancelled = [control] {
      return control && control->cancel.load(std::memory_order_relaxed);
    };
    std::vector<glm::vec3> band;  // packets: the radiance of rows band_y, band_y + 1
    int band_y = rect.y0;
    for (int y = rect.y0; y < rect.y1 && !cancelled(); ++y) {
      if (packets && (y - rect.y0) % 2 == 0) {
        band_y = y;
        shade_primary_band(shader, accel, camera, rect, y, band, rays, traversal);
      }
      int x = rect.x0;
      for (; x < rect.x1 && !cancelled(); ++x) {
        const TraversalCounters before = traversal;
        const glm::vec3 colour =
            packets ? band[size_t(y - band_y) * size_t(rect.x1 - rect.x0) + size_t(x - rect.x0)]
                    : pixel_radiance(shader, camera, s, sampled, x, y, rays, traversal);
        if (linear) linear->at(x, y) = colour;
        uint8_t* out = image.pixel(x, y);
        out[0] = encode_channel(colour.r);
        out[1] = encode_channel(colour.g);
        out[2] = encode_channel(colour.b);
        out[3] = 255;
        if (costs) {
          const size_t i = costs->index(x, y);
          costs->boxes[i] = saturate_u32(traversal.boxes_tested - before.boxes_tested);
          costs->triangles[i] = saturate_u32(traversal.triangles_tested - before.triangles_tested);
        }
      }
      if (control && x == rect.x1) {
        control->pixels_done.fetch_add(rect.x1 - rect.x0, std::memory_order_relaxed);
        if (control->on_row_done) control->on_row_done({rect.x0, y, rect.x1, y + 1});
      }
    }
    const double cpu_ms = thread_cpu_ms() - cpu_start;
    std::lock_guard lock(totals_mutex);
    stats.cpu_ms += cpu_ms;
    stats.rays += rays;
    stats.traversal.boxes_tested += traversal.boxes_tested;
    stats.traversal.triangles_tested += traversal.triangles_tested;
  };
  // The scheduler shares out the region as if it were a whole image.
  scheduler_->run(region.x1 - region.x0, region.y1 - region.y0, [&](const PixelRect& r) {
    job({r.x0 + region.x0, r.y0 + region.y0, r.x1 + region.x0, r.y1 + region.y0});
  });
  stats.render_ms = milliseconds_since(start);
  stats.complete = !(control && control->cancel.load());
  stats.accel = accel.stats();
  stats.threads = scheduler_->threads() > 0 ? scheduler_->threads() : region.y1 - region.y0;
  stats.cores = std::clamp(stats.threads, 1, hardware_threads());
  return stats;
}

}  // namespace tracer
