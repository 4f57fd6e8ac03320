#pragma once
// What the tests share: where the scenes live, loading one with its warnings
// kept, small OBJ files written on the fly, and rendering in one call.
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tracer/image/image.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/scene.h"

namespace tracer::tests {

// A file under the repository's scenes/ ("default.obj", "tests/cube.obj").
std::string scene_path(const std::string& relative);
// A file of the optional shared scene collection; tests GTEST_SKIP() when
// shared_scene_exists() is false.
std::string shared_scene_path(const std::string& name);
bool shared_scene_exists(const std::string& name);

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // what load_obj reported, in order
};
// load_obj with the warnings collected instead of printed.
LoadedScene load_with_warnings(const std::string& path);
// The message loading this file throws (InputError); fails the test when it loads.
std::string load_error(const std::string& path);
// load_obj for scenes that must load cleanly: a warning fails the test.
std::shared_ptr<const Scene> load_scene(const std::string& path);

// A fresh directory under the system's temp dir, removed with everything in it
// when the object goes. Unique per process and per object, so tests run in
// parallel by ctest never share a file.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes text (bytes as given, no newline translation); returns the file's path.
  std::string write(const std::string& name, const std::string& text) const;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The cache of references in a directory of the test's own, so a reference
// cached by an earlier run never stands in for the one the test renders.
class PrivateCache {
 public:
  PrivateCache() { setenv("TRACELAB_CACHE_DIR", dir_.path().c_str(), 1); }
  ~PrivateCache() { unsetenv("TRACELAB_CACHE_DIR"); }
  const TempDir& dir() const { return dir_; }

 private:
  TempDir dir_;
};

// A small view on 2 threads, for the viewer's tests.
inline RenderSettings tiny_view(int width, int height) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.threads = 2;
  return s;
}

// One frame through tracer::Renderer, as the CLI would render it.
Image render_image(std::shared_ptr<const Scene> scene, const RenderSettings& settings);

// Pixels whose RGB is not 0 (alpha is always 255).
long count_lit_pixels(const Image& image);

// Whether a first frame shows lit, shaded surfaces: at least a quarter of
// its pixels are surfaces (not the black background), and their luminance
// spreads over at least 32 of 255 levels between its 10th and 90th
// percentiles (a flat silhouette or a uniform wall spreads over almost
// none). Empty when it does; otherwise what was measured.
std::string shading_problem(const Image& image);

}  // namespace tracer::tests
