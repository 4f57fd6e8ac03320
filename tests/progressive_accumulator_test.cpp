// Progressive rendering (RenderSettings::pass, progressive_accumulator.h): the
// viewer's accumulation must be a pure function of the passes, so after k
// passes the image is the mean of k renders anyone can repeat.
#include "tracer/render/progressive_accumulator.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"
#include "tracer/render/renderer.h"

namespace tracer {
namespace {

RenderSettings small_pass(int pass) {
  RenderSettings s;
  s.width = 32;
  s.height = 24;
  s.threads = 2;
  s.pass = pass;
  return s;
}

FloatImage render_linear(std::shared_ptr<const Scene> scene, const RenderSettings& settings,
                         Image* encoded = nullptr) {
  Renderer renderer(std::move(scene));
  Image image;
  FloatImage linear;
  renderer.render(settings, image, nullptr, nullptr, &linear);
  if (encoded) *encoded = image;
  return linear;
}

TEST(ProgressivePasses, PassZeroIsThePlainFrameAndLaterPassesJitterEvenAtOneSample) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  const Image pass0 = tests::render_image(scene, small_pass(0));
  const Image pass1 = tests::render_image(scene, small_pass(1));
  const Image pass2 = tests::render_image(scene, small_pass(2));
  EXPECT_NE(pass0, pass1) << "pass 1 at 1 spp took the pixel centre again";
  EXPECT_NE(pass1, pass2) << "two passes drew the same samples";
  EXPECT_EQ(pass1, tests::render_image(scene, small_pass(1))) << "a pass is not reproducible";
  // With several samples, pass 1 draws other samples than pass 0.
  RenderSettings four = small_pass(0);
  four.spp = 4;
  RenderSettings four_next = four;
  four_next.pass = 1;
  EXPECT_NE(tests::render_image(scene, four), tests::render_image(scene, four_next));
}

TEST(ProgressivePasses, SampleIndexOutOfRangeIsAnInputError) {
  RenderSettings s = small_pass(1 << 30);
  s.spp = 4;
  EXPECT_THROW(validate_settings(s), InputError);
  s.pass = -1;
  EXPECT_THROW(validate_settings(s), InputError);
}

TEST(ProgressiveAccumulator, MeanOfKPassesIsTheMeanOfKRenders) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  ProgressiveAccumulator accumulator;
  constexpr int kPasses = 4;
  std::vector<FloatImage> passes;
  for (int k = 0; k < kPasses; ++k) {
    passes.push_back(render_linear(scene, small_pass(k)));
    accumulator.add(passes.back());
  }
  ASSERT_EQ(accumulator.passes(), kPasses);
  const FloatImage mean = accumulator.mean();
  ASSERT_EQ(mean.width, 32);
  for (size_t i = 0; i < mean.rgb.size(); ++i) {
    glm::dvec3 sum(0.0);
    for (const FloatImage& p : passes) sum += glm::dvec3(p.rgb[i]);
    ASSERT_EQ(mean.rgb[i], glm::vec3(sum * (1.0 / kPasses))) << "pixel " << i;
  }
}

TEST(ProgressiveAccumulator, OnePassEncodesToTheFramesBytesAndResetStartsAgain) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  Image frame;
  const FloatImage linear = render_linear(scene, small_pass(0), &frame);
  ProgressiveAccumulator accumulator;
  accumulator.add(linear);
  Image encoded;
  accumulator.encode(encoded);
  EXPECT_EQ(encoded, frame);

  accumulator.add(render_linear(scene, small_pass(1)));
  EXPECT_EQ(accumulator.passes(), 2);
  accumulator.reset();
  EXPECT_EQ(accumulator.passes(), 0);
  accumulator.add(linear);
  accumulator.encode(encoded);
  EXPECT_EQ(encoded, frame);

  // A pass of another size starts again from it.
  RenderSettings other = small_pass(0);
  other.width = 16;
  accumulator.add(render_linear(scene, other));
  EXPECT_EQ(accumulator.passes(), 1);
  EXPECT_EQ(accumulator.width(), 16);
}

}  // namespace
}  // namespace tracer
