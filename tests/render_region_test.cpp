// Renderer::render_region: a frame rendered in pieces (as the ranks of an
// MPI job render it, app/distributed) is the whole frame bit for bit, in
// every path a pixel can take: packets, samples, area lights.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

struct Frame {
  Image image;
  FloatImage linear;
};

Frame whole(std::shared_ptr<const Scene> scene, const RenderSettings& s) {
  Renderer renderer(std::move(scene));
  Frame frame;
  renderer.render(s, frame.image, nullptr, nullptr, &frame.linear);
  return frame;
}

// Bands of `rows` rows starting at odd and even rows, each into a fresh image.
Frame in_bands(std::shared_ptr<const Scene> scene, const RenderSettings& s, int rows) {
  Renderer renderer(std::move(scene));
  Frame frame;
  frame.image = Image(s.width, s.height);
  frame.linear = FloatImage(s.width, s.height);
  for (int y = 0; y < s.height; y += rows) {
    Image band_image;
    FloatImage band_linear;
    const PixelRect band{0, y, s.width, std::min(s.height, y + rows)};
    renderer.render_region(s, band, band_image, &band_linear);
    for (int by = band.y0; by < band.y1; ++by)
      for (int x = 0; x < s.width; ++x) {
        frame.linear.at(x, by) = band_linear.at(x, by);
        std::memcpy(frame.image.pixel(x, by), band_image.pixel(x, by), 4);
      }
  }
  return frame;
}

void expect_same(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.image.rgba, b.image.rgba);
  ASSERT_EQ(a.linear.rgb.size(), b.linear.rgb.size());
  EXPECT_EQ(0, std::memcmp(a.linear.rgb.data(), b.linear.rgb.data(),
                           a.linear.rgb.size() * sizeof(glm::vec3)));
}

TEST(RenderRegion, BandsMakeTheWholeFrameInEveryPixelPath) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  RenderSettings s;
  s.width = 40;
  s.height = 29;
  s.threads = 2;
  for (const char* accel : {"octree", "wide"}) {  // wide: 4x2 packets of primary rays
    s.accel = accel;
    s.spp = 1;
    s.light_samples = 0;
    for (int rows : {3, 4}) expect_same(whole(scene, s), in_bands(scene, s, rows));
    s.spp = 3;
    s.light_samples = 2;
    expect_same(whole(scene, s), in_bands(scene, s, 4));
  }
}

TEST(RenderRegion, ARegionOutsideTheImageOrEmptyIsAnInputError) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  RenderSettings s;
  s.width = 16;
  s.height = 8;
  s.threads = 1;
  Renderer renderer(scene);
  Image image;
  EXPECT_THROW(renderer.render_region(s, {0, 4, 16, 9}, image), InputError);
  EXPECT_THROW(renderer.render_region(s, {0, 4, 16, 4}, image), InputError);
  EXPECT_THROW(renderer.render_region(s, {-1, 0, 16, 8}, image), InputError);
}

}  // namespace
}  // namespace tracer
