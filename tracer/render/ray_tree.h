#pragma once
// One pixel's ray tree: every ray the Whitted shader traced for it, in the
// order it traced them, each with its parent and what it found. The shader
// fills one when handed a RayTree (WhittedShader::trace_primary's last
// argument); in a frame it is nullptr and the shader does nothing more than
// test that pointer once per ray. `tracelab inspect` prints it.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "tracer/base/name_table.h"
#include "tracer/geometry/ray.h"
#include "tracer/render/whitted_shader.h"

namespace tracer {

enum class RayKind : uint8_t { primary, shadow, reflection, refraction };

// The names the inspector's table and JSON use.
std::span<const NamedValue<RayKind>> ray_kinds();
inline const char* ray_kind_name(RayKind kind) { return name_of(ray_kinds(), kind); }

inline constexpr int kNoParent = -1;

struct TracedRay {
  RayKind kind = RayKind::primary;
  // Bounces from the camera: 0 for a primary ray, parent's + 1 for a
  // reflection or refraction; a shadow ray has the depth of the ray whose
  // hit it lights.
  int depth = 0;
  int parent = kNoParent;  // index in RayTree::rays(); kNoParent for a primary ray
  int sample = 0;          // the pixel's sample (0 .. spp - 1) this ray belongs to
  Ray ray;
  // False when the ray was not finite: counted like the others (RayCounts),
  // but it never entered a structure (whitted_shader.cpp, traceable()).
  bool traced = true;
  Hit hit;                // primary, reflection, refraction: the closest hit (none: a miss)
  bool occluded = false;  // shadow rays: something lies between the point and the light
};

class RayTree {
 public:
  const std::vector<TracedRay>& rays() const { return rays_; }
  // By kind, as RayCounts counts them: shadow, and secondary = reflection
  // and refraction. For a pixel, its rays in a frame's RayCounts.
  RayCounts counts() const;
  // The pixel's linear radiance, as the renderer computed it (the mean of
  // its samples); set by whoever traced the pixel.
  glm::vec3 radiance{0.0f};

  // What the shader calls, under its `if (tree)`.
  // The next primary ray belongs to this sample of the pixel.
  void begin_sample(int sample) { sample_ = sample; }
  // A primary, reflection or refraction ray and its closest hit. Until the
  // matching leave(), it is the parent of whatever else is recorded: the
  // rays its hit point casts. Returns what leave() takes.
  int enter(RayKind kind, const Ray& ray, bool traced, const Hit& hit);
  void leave(int previous_parent) { parent_ = previous_parent; }
  // A shadow ray cast from the current parent's hit point.
  void add_shadow(const Ray& ray, bool traced, bool occluded);

 private:
  std::vector<TracedRay> rays_;
  int parent_ = kNoParent;  // the ray whose hit point is being shaded
  int sample_ = 0;
};

}  // namespace tracer
