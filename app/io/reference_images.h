#pragma once
// Reference images: the same renderer, at settings beyond every knob, for a
// scene and a view; the ground truth that errors are measured against.
// Computed once, kept on disk as EXR (linear 32-bit float, lossless) under the
// cache directory (a PFM cached before EXR is still read), keyed by the scene
// file's bytes, the view, the lights and these settings.
//
// The reference settings (chosen so that a 256x192 reference of
// CornellBox-Water takes about a minute on 2 cores, and its own noise sits
// far below every configuration the accuracy bench sweeps):
//   256 samples per pixel, 16 bounces, robust ray offsets, the watertight
//   triangle test (no ray slips through an edge), and the frame's own light
//   model: point lights for a frame with light_samples 0, else 16 area-light
//   samples per shading point where the scene has emissive triangles (4096
//   light paths per pixel). A point-lit frame measured against an area-lit
//   reference would show the gap between the two models, the same at every
//   stage and sample count, instead of what the configuration controls.
// The cache key holds the light samples, so a reference of one light model
// is never read for the other.
#include <memory>
#include <optional>
#include <string>

#include "tracer/image/float_image.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracelab {

inline constexpr int kReferenceSpp = 256;
inline constexpr int kReferenceLightSamples = 16;
inline constexpr int kReferenceBounces = 16;

// How a frame lights the scene: point lights (light_samples 0), or the
// scene's emissive triangles sampled as area lights.
enum class LightModel { point, area };
LightModel light_model(const tracer::RenderSettings& settings);
const char* light_model_name(LightModel model);  // "point lights", "area lights"

// The view of `view` (size, camera, lights, light model) at reference quality.
tracer::RenderSettings reference_settings(const tracer::RenderSettings& view,
                                          const tracer::Scene& scene);

// $TRACELAB_CACHE_DIR, else $XDG_CACHE_HOME/tracelab, else ~/.cache/tracelab.
std::string cache_directory();
// Where the reference for this scene file and these settings lives (.exr).
std::string reference_path(const std::string& scene_file, const tracer::RenderSettings& reference);
// The file the cache holds for reference_path `path`: the EXR, else the PFM
// an older tracelab cached under the same name; empty when neither is a
// regular file.
std::string cached_reference_file(const std::string& path);

struct Reference {
  tracer::FloatImage image;
  std::string path;     // where it is cached; empty when the cache could not take it
  bool cached = false;  // read from disk, not rendered now
  double render_ms = 0.0;
};

// Reads the cached reference or renders and caches it (progress on stderr).
// Whether a cached reference may stand in for `reference`'s render: its size,
// and every pixel finite and >= 0 (a corrupted cache file is rendered again).
bool usable_reference(const tracer::FloatImage& image, const tracer::RenderSettings& reference);

Reference load_or_render_reference(const std::string& scene_file,
                                   std::shared_ptr<const tracer::Scene> scene,
                                   const tracer::RenderSettings& view);

// The halves of load_or_render_reference, for a caller that renders the
// reference its own way (app/distributed): the usable reference cached at
// `path` for these reference settings, if any (a warning for an unusable
// one); and the rendered reference written to reference.path (a folder that
// cannot take it costs a warning and clears reference.path).
std::optional<Reference> read_cached_reference(const std::string& path,
                                               const tracer::RenderSettings& reference);
void cache_reference(Reference& reference);
// The line on stderr before a reference is rendered.
void announce_reference_render(const tracer::RenderSettings& reference, const std::string& path);

}  // namespace tracelab
