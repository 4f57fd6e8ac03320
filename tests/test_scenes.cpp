#include "tests/test_scenes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "tracer/base/error.h"
#include "tracer/render/renderer.h"
#include "tracer/scene/scene_reader.h"

namespace tracer::tests {

std::string scene_path(const std::string& relative) {
  return std::string(TRACELAB_SCENES_DIR) + "/" + relative;
}

std::string shared_scene_path(const std::string& name) {
  return std::string(TRACELAB_SHARED_SCENES_DIR) + "/" + name;
}

bool shared_scene_exists(const std::string& name) {
  return std::filesystem::is_regular_file(shared_scene_path(name));
}

LoadedScene load_with_warnings(const std::string& path) {
  std::vector<std::string> warnings;
  Scene scene =
      load_scene_file(path, [&](const std::string& warning) { warnings.push_back(warning); });
  return {std::move(scene), std::move(warnings)};
}

std::string load_error(const std::string& path) {
  try {
    load_with_warnings(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without an error";
  return "";
}

std::shared_ptr<const Scene> load_scene(const std::string& path) {
  LoadedScene loaded = load_with_warnings(path);
  for (const std::string& warning : loaded.warnings)
    ADD_FAILURE() << "unexpected warning loading " << path << ": " << warning;
  return std::make_shared<const Scene>(std::move(loaded.scene));
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const std::string name =
      "tracelab-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  path_ = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;  // a destructor must not throw; a leftover dir is harmless
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path file = path_ / name;
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file.string();
}

Image render_image(std::shared_ptr<const Scene> scene, const RenderSettings& settings) {
  Renderer renderer(std::move(scene));
  Image image;
  renderer.render(settings, image);
  return image;
}

long count_lit_pixels(const Image& image) {
  long lit = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 0 || image.rgba[i + 1] != 0 || image.rgba[i + 2] != 0) ++lit;
  return lit;
}

std::string shading_problem(const Image& image) {
  std::vector<int> luminance;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    const uint8_t* p = &image.rgba[i];
    if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
    luminance.push_back(int(std::lround(0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2])));
  }
  const size_t pixels = size_t(image.width) * size_t(image.height);
  if (luminance.size() * 4 < pixels)
    return "only " + std::to_string(luminance.size()) + " of " + std::to_string(pixels) +
           " pixels are surfaces";
  std::sort(luminance.begin(), luminance.end());
  const int p10 = luminance[luminance.size() / 10];
  const int p90 = luminance[luminance.size() * 9 / 10];
  if (p90 - p10 < 32)
    return "the surfaces' luminance spreads from " + std::to_string(p10) + " to " +
           std::to_string(p90) + " (10th to 90th percentile): flat, not shaded";
  return "";
}

}  // namespace tracer::tests
