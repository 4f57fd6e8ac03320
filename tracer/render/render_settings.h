#pragma once
// The one settings struct: the CLI, the bench and the viewer all fill it in
// and hand it to the Renderer by const reference. Each field's range and
// default are written here and nowhere else: the CLI's checks,
// validate_settings and the viewer's sliders read the constants beside it,
// and each choice's names come from its table (build_modes(),
// offset_methods(), intersectors(), packet_modes() below; accel and
// scheduler: stage_table.h).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tracer/accel/build_mode.h"
#include "tracer/accel/intersector.h"
#include "tracer/accel/octree_bvh.h"
#include "tracer/base/name_table.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/ray_offset.h"
#include "tracer/scene/scene.h"

namespace tracer {

// The values an integer setting may take, both ends included.
struct SettingRange {
  int min;
  int max;
  constexpr bool contains(int value) const { return min <= value && value <= max; }
};

// --packets on/off: a bool, named like the enums so the CLI, the panel and
// the stats read it the same way.
inline std::span<const NamedValue<bool>> packet_modes() {
  static constexpr NamedValue<bool> kRows[] = {
      {true, "on",
       "4x2 packets of primary rays, and their shadow and secondary rays in packets, where the "
       "structure has packet kernels: wide, embree"},
      {false, "off", "one ray at a time"},
  };
  return kRows;
}

inline const char* packet_mode_name(bool packets) { return name_of(packet_modes(), packets); }

// Each field: a comment with its unit, then its range (k*Range: what the CLI
// and validate_settings accept), the viewer's slider where that is narrower
// (k*SliderRange: the full range would make the slider useless), and its
// default (the initialiser). A value outside the range that means "choose
// for me" has a name of its own (kAllCores, kAutoBvhDepth).
struct RenderSettings {
  // Image size, pixels.
  static constexpr SettingRange kImageEdgeRange{1, 16384};
  int width = 1024;
  int height = 768;

  std::string accel = "octree";     // a row of accel_kinds()
  std::string scheduler = "queue";  // a row of scheduler_kinds()

  // Workers of the pooled schedulers (SchedulerKind::uses_threads).
  static constexpr int kAllCores = 0;  // one per core: hardware_threads()
  static constexpr SettingRange kThreadsRange{1, 1024};
  static constexpr SettingRange kThreadsSliderRange{kAllCores, 64};
  int threads = kAllCores;

  // Depth limit of the trees (octree, sah, wide), levels below the root; 0:
  // the root is the only leaf. No deeper than the octree goes.
  static constexpr int kAutoBvhDepth = -1;  // chosen from the scene's triangle count
  static constexpr SettingRange kBvhDepthRange{0, kMaxOctreeDepth};
  int bvh_depth = kAutoBvhDepth;

  // Triangles: a tree node with this many or fewer is a leaf.
  static constexpr SettingRange kLeafSizeRange{1, 1 << 20};
  static constexpr SettingRange kLeafSizeSliderRange{1, 64};
  int leaf_size = 8;

  BuildMode build = BuildMode::sequential;  // a row of build_modes()

  // Mirror/glass bounces after the primary hit (--bounces, alias --max-depth).
  static constexpr SettingRange kBouncesRange{0, 64};
  static constexpr SettingRange kBouncesSliderRange{0, 16};
  int bounces = 5;

  std::optional<CameraSettings> camera;  // unset: frame the scene's bounding box
  // Vertical field of view, degrees, kMinFovDegrees to kMaxFovDegrees
  // (tracer/geometry/camera.h: 0.001 to 179.9); used when the camera is
  // framed automatically.
  float vertical_fov_degrees = 45.0f;
  std::vector<PointLight> lights;  // empty: default_light() (automatic_view.h)
  float ambient = 0.1f;            // constant term of the shading model

  // What trades accuracy for speed (1, 0 and epsilon: the report's tracer).
  // Samples per pixel, correlated multi-jittered.
  static constexpr SettingRange kSppRange{1, 1 << 16};
  static constexpr SettingRange kSppSliderRange{1, 64};
  int spp = 1;
  // Shadow rays per shading point to the emissive triangles; > 0: they are
  // area lights, 0: the point lights.
  static constexpr SettingRange kLightSamplesRange{0, 1 << 16};
  static constexpr SettingRange kLightSamplesSliderRange{0, 16};
  int light_samples = 0;
  OffsetMethod offset = OffsetMethod::epsilon;             // a row of offset_methods()
  Intersector intersector = Intersector::moller_trumbore;  // a row of intersectors()
  uint32_t seed = 0;  // the random numbers: f(seed, pixel, sample)

  // Progressive rendering (the viewer's accumulation): pass k draws the
  // samples k * spp .. (k + 1) * spp - 1 of each pixel, jittered even at 1 spp,
  // so the mean of passes 0 .. k - 1 converges. Pass 0 is the plain frame.
  int pass = 0;
  // Primary rays in 4x2 packets where the structure has a packet kernel
  // (wide): the same image either way, only the speed differs. A row of
  // packet_modes().
  bool packets = true;

  int resolved_threads() const;
  // The viewer restarts a frame exactly when this says the settings changed.
  bool operator==(const RenderSettings&) const = default;
};

}  // namespace tracer
