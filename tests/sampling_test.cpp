// The random numbers and sample patterns behind --spp and --light-samples
// (sample_stream.h, pixel_samples.h, area_lights.h): reproducible, in range,
// stratified, and an unbiased light sampler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <set>
#include <vector>

#include "tests/test_scenes.h"
#include "tracer/geometry/ray_offset.h"
#include "tracer/render/area_lights.h"
#include "tracer/render/pixel_samples.h"
#include "tracer/render/sample_stream.h"

namespace tracer {
namespace {

TEST(SampleStream, SameKeyGivesSameNumbersAndKeysDiffer) {
  SampleStream a(1, 42, 3), b(1, 42, 3), other_pixel(1, 43, 3), other_seed(2, 42, 3);
  for (int i = 0; i < 100; ++i) {
    const float x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_GE(x, 0.0f);
    EXPECT_LT(x, 1.0f);
  }
  EXPECT_NE(SampleStream(1, 42, 3).next(), other_pixel.next());
  EXPECT_NE(SampleStream(1, 42, 3).next(), other_seed.next());
}

TEST(SampleStream, NumbersAreUniform) {
  std::vector<int> bins(16, 0);
  const int n = 160000;
  SampleStream stream(0, 0, 0);
  for (int i = 0; i < n; ++i) ++bins[size_t(stream.next() * 16.0f)];
  for (int count : bins) EXPECT_NEAR(count, n / 16, 5 * std::sqrt(n / 16.0)) << "bin count";
}

TEST(ShuffledIndex, IsAPermutation) {
  for (uint32_t count : {1u, 2u, 3u, 7u, 16u, 100u, 257u}) {
    std::set<uint32_t> seen;
    for (uint32_t i = 0; i < count; ++i)
      seen.insert(shuffled_index(i, count, 0x1234567ull * count));
    EXPECT_EQ(seen.size(), count);
    EXPECT_LT(*seen.rbegin(), count);
  }
}

TEST(PixelSamples, OneSampleIsThePixelCentre) {
  EXPECT_EQ(pixel_sample(0, 1, 99), glm::vec2(0.5f, 0.5f));
}

// Correlated multi-jittered: one sample in each of the N horizontal strips,
// and, for N = m * m, one in each cell of the m x m grid.
TEST(PixelSamples, AreStratifiedInEachAxisAndOnTheGrid) {
  for (uint32_t count : {2u, 4u, 5u, 9u, 16u, 30u, 64u}) {
    for (uint64_t pixel : {0ull, 1ull, 12345ull}) {
      SCOPED_TRACE(std::to_string(count) + " samples, pixel " + std::to_string(pixel));
      std::set<uint32_t> strips;
      std::set<std::pair<uint32_t, uint32_t>> cells;
      const uint32_t m = uint32_t(std::sqrt(double(count)));
      for (uint32_t s = 0; s < count; ++s) {
        const glm::vec2 p = pixel_sample(s, count, mix_bits(pixel));
        ASSERT_GE(p.x, 0.0f);
        ASSERT_LT(p.x, 1.0f);
        ASSERT_GE(p.y, 0.0f);
        ASSERT_LT(p.y, 1.0f);
        strips.insert(uint32_t(p.y * float(count)));
        cells.insert({uint32_t(p.x * float(m)), uint32_t(p.y * float(m))});
      }
      EXPECT_EQ(strips.size(), count);
      if (m * m == count) {
        EXPECT_EQ(cells.size(), count);
      }
    }
  }
}

// What the renderer traces: a pixel's samples in one pass share one pattern,
// so they are stratified together (a key per sample left a 16-sample pixel
// with 10 or 11 of its 16 strips), and each pass has a pattern of its own.
TEST(PixelSamples, TheRenderersSamplesOfAPassAreStratified) {
  for (uint32_t count : {4u, 16u, 64u})
    for (int pass : {0, 1, 5})
      for (uint64_t pixel : {0ull, 7ull, 99999ull}) {
        SCOPED_TRACE(std::to_string(count) + " samples, pass " + std::to_string(pass) + ", pixel " +
                     std::to_string(pixel));
        std::set<uint32_t> strips;
        std::set<std::pair<uint32_t, uint32_t>> cells;
        const uint32_t m = uint32_t(std::sqrt(double(count)));
        for (uint32_t s = 0; s < count; ++s) {
          const glm::vec2 p = render_sample(3, pixel, pass, s, count);
          strips.insert(uint32_t(p.y * float(count)));
          cells.insert({uint32_t(p.x * float(m)), uint32_t(p.y * float(m))});
        }
        EXPECT_EQ(strips.size(), count);
        EXPECT_EQ(cells.size(), count);
      }
  EXPECT_NE(render_sample(3, 7, 0, 0, 16), render_sample(3, 7, 1, 0, 16));
  EXPECT_NE(render_sample(3, 7, 1, 0, 1), render_sample(3, 7, 2, 0, 1));
}

// E[1 / pdf] over the sampled points is the lights' total area: the sampler's
// density is right, whatever the triangle choice weights.
TEST(AreaLights, DensityIntegratesToTheLightsArea) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const AreaLights lights(*scene);
  ASSERT_FALSE(lights.empty());
  double area = 0.0;
  for (uint32_t id = 0; id < scene->triangles.size(); ++id) {
    const TriangleIndices& t = scene->triangles[id];
    if (!scene->materials[t.material].is_emissive()) continue;
    const glm::vec3 p0 = scene->positions[t.vertex[0]];
    area += 0.5 * glm::length(glm::cross(scene->positions[t.vertex[1]] - p0,
                                         scene->positions[t.vertex[2]] - p0));
  }
  SampleStream stream(3, 0, 0);
  double estimate = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const LightSample s = lights.sample(stream.next(), stream.next(), stream.next());
    ASSERT_GT(s.pdf_area, 0.0f);
    ASSERT_TRUE(scene->materials[scene->triangles[s.triangle].material].is_emissive());
    estimate += 1.0 / double(s.pdf_area);
  }
  EXPECT_NEAR(estimate / n, area, 1e-3 * area);
}

TEST(RayOffset, RobustOffsetMovesOffTheSurfaceAtAnyScale) {
  const glm::vec3 n(0.0f, 1.0f, 0.0f);
  for (float scale : {1e-4f, 1.0f, 1e4f, 1e7f}) {
    const glm::vec3 p(0.3f * scale, 0.7f * scale, -0.2f * scale);
    const glm::vec3 q = robust_offset(p, n);
    EXPECT_GT(q.y, p.y) << scale;  // off the plane y = p.y, on the normal's side
    EXPECT_LT(q.y - p.y, 1e-3f * std::max(1.0f, scale)) << "and not far";
    const glm::vec3 below = robust_offset(p, -n);
    EXPECT_LT(below.y, p.y) << scale;
  }
  // The epsilon method is the report's: p + epsilon * n.
  EXPECT_EQ(offset_origin(OffsetMethod::epsilon, glm::vec3(1.0f), n, 0.25f, 1.0f),
            glm::vec3(1.0f, 1.25f, 1.0f));
  // Near the origin the step is a fixed share of the scene's size.
  const glm::vec3 tiny = robust_offset(glm::vec3(1e-6f), n, 1e-4f);
  EXPECT_GT(tiny.y, 1e-6f);
  EXPECT_LT(tiny.y - 1e-6f, 1e-8f);
}

}  // namespace
}  // namespace tracer
