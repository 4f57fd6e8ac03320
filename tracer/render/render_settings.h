#pragma once
// The one settings struct: the CLI, the bench and the viewer all fill it in
// and hand it to the Renderer by const reference.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracer/accel/build_mode.h"
#include "tracer/accel/intersector.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/ray_offset.h"
#include "tracer/scene/scene.h"

namespace tracer {

struct RenderSettings {
  int width = 1024;                 // pixels
  int height = 768;                 // pixels
  std::string accel = "octree";     // a row of accel_kinds()
  std::string scheduler = "queue";  // a row of scheduler_kinds()
  int threads = 0;                  // workers for pooled schedulers; 0: the machine's cores
  int bvh_depth = -1;               // octree depth limit; -1: chosen from the scene
  int leaf_size = 8;                // a tree node with this many triangles or fewer is a leaf
  BuildMode build = BuildMode::sequential;
  int bounces = 5;  // mirror/glass bounces after the primary hit (--bounces, alias --max-depth)
  std::optional<CameraSettings> camera;  // unset: frame the scene's bounding box
  float vertical_fov_degrees = 45.0f;    // used when the camera is framed automatically
  std::vector<PointLight> lights;        // empty: Scene::default_light()
  float ambient = 0.1f;                  // constant term of the shading model
  // What trades accuracy for speed (1, 0 and epsilon: the report's tracer).
  int spp = 1;                                  // samples per pixel, correlated multi-jittered
  int light_samples = 0;                        // > 0: emissive triangles are area lights
  OffsetMethod offset = OffsetMethod::epsilon;  // secondary ray origins
  Intersector intersector = Intersector::moller_trumbore;  // the triangle test of every structure
  uint32_t seed = 0;  // the random numbers: f(seed, pixel, sample)
  // Progressive rendering (the viewer's accumulation): pass k draws the
  // samples k * spp .. (k + 1) * spp - 1 of each pixel, jittered even at 1 spp,
  // so the mean of passes 0 .. k - 1 converges. Pass 0 is the plain frame.
  int pass = 0;
  // Primary rays in 4x2 packets where the structure has a packet kernel
  // (wide): the same image either way, only the speed differs.
  bool packets = true;

  int resolved_threads() const;
  // The viewer restarts a frame exactly when this says the settings changed.
  bool operator==(const RenderSettings&) const = default;
};

}  // namespace tracer
