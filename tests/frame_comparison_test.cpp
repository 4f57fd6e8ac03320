// The viewer's A/B comparison without GL (app/viewer/frame_comparison.h):
// which pairs compare (one scene, view and size), what a pinned frame and
// the reference give as B, and the pair's error.
#include "app/viewer/frame_comparison.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/test_scenes.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

class FrameComparisonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = tests::load_scene(tests::scene_path("default.obj"));
    session_ = std::make_unique<ViewerSession>(tests::tiny_view(24, 16), true);
    session_->accumulate = false;
    session_->set_scene(scene_, tests::scene_path("default.obj"));
  }
  // UI frames until `done`, the comparison updated after each as the display does.
  template <class Done>
  void frames_until(Done done) {
    const auto start = std::chrono::steady_clock::now();
    do {
      session_->update(0, 0, now_ += 0.016);
      comparison_.update(*session_);
      ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(120));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } while (!done());
  }
  void until_complete() {
    frames_until([&] { return session_->current_frame_complete(); });
  }

  tests::PrivateCache cache_;  // the reference is rendered here, never read from a cache
  std::shared_ptr<const tracer::Scene> scene_;
  std::unique_ptr<ViewerSession> session_;
  FrameComparison comparison_;
  double now_ = 0.0;
};

TEST_F(FrameComparisonTest, PinnedFrameOfTheSameViewComparesAndIsIdentical) {
  until_complete();
  comparison_.mode = CompareMode::difference;
  comparison_.source = CompareSource::pinned;
  EXPECT_TRUE(comparison_.update(*session_) || !comparison_.comparable());
  EXPECT_FALSE(comparison_.comparable());
  EXPECT_NE(comparison_.reason().find("pin"), std::string::npos) << comparison_.reason();

  ASSERT_TRUE(comparison_.pin(*session_));
  EXPECT_TRUE(comparison_.update(*session_));
  ASSERT_TRUE(comparison_.comparable()) << comparison_.reason();
  EXPECT_EQ(comparison_.b_image(), session_->shown_image());
  EXPECT_EQ(comparison_.error().rmse, 0.0);
  EXPECT_EQ(comparison_.difference().largest(), 0.0f);
  EXPECT_EQ(comparison_.b_label(), "pinned: " + session_->configuration());
  EXPECT_FALSE(comparison_.update(*session_)) << "nothing changed: nothing to recompute";

  // Another configuration of the same view still compares: that is the point.
  session_->settings.spp = 2;
  until_complete();
  comparison_.update(*session_);
  ASSERT_TRUE(comparison_.comparable()) << comparison_.reason();
  EXPECT_GT(comparison_.error().rmse, 0.0);
  EXPECT_EQ(comparison_.difference().width, 24);
  EXPECT_EQ(comparison_.difference_colours().width, 24);
}

TEST_F(FrameComparisonTest, PinnedFrameOfAnotherViewSaysWhyAndShowsNoDifference) {
  until_complete();
  comparison_.mode = CompareMode::split;
  comparison_.source = CompareSource::pinned;
  ASSERT_TRUE(comparison_.pin(*session_));
  session_->editable_camera().eye.x += 0.5f;
  until_complete();
  comparison_.update(*session_);
  EXPECT_FALSE(comparison_.comparable());
  EXPECT_NE(comparison_.reason().find("another camera"), std::string::npos) << comparison_.reason();
  EXPECT_TRUE(comparison_.b_image().rgba.empty());
  EXPECT_TRUE(comparison_.difference().values.empty());

  session_->settings.width = 30;
  until_complete();
  comparison_.update(*session_);
  EXPECT_FALSE(comparison_.comparable());
  EXPECT_NE(comparison_.reason().find("another size"), std::string::npos) << comparison_.reason();
}

TEST_F(FrameComparisonTest, ReferenceIsBOnceItHasAPassOfThisView) {
  comparison_.mode = CompareMode::toggle;
  comparison_.source = CompareSource::reference;
  frames_until([&] { return comparison_.comparable(); });
  const ViewReference& reference = session_->reference();
  ASSERT_GT(reference.samples_per_pixel(), 0);
  EXPECT_EQ(reference.view(), view_of(session_->request()));
  const tracer::DisplayImage a = tracer::to_display(session_->shown_image());
  EXPECT_EQ(comparison_.b_image().width, a.width);
  EXPECT_EQ(comparison_.b_image().height, a.height);
  // The RMSE of the pair as the chart measures it (the reference at that version).
  EXPECT_DOUBLE_EQ(comparison_.error().rmse, tracer::measure_error(a, reference.display()).rmse);
  EXPECT_NE(comparison_.b_label().find("reference"), std::string::npos);
}

TEST_F(FrameComparisonTest, OffComparesNothing) {
  until_complete();
  ASSERT_TRUE(comparison_.pin(*session_));
  comparison_.source = CompareSource::pinned;
  comparison_.update(*session_);
  EXPECT_FALSE(comparison_.comparable());
  EXPECT_EQ(comparison_.reason(), "comparison off");
}

}  // namespace
}  // namespace tracelab
