// The viewer's pixel inspector (app/viewer/pixel_inspector.h): on its own
// thread it computes what `tracelab inspect` computes, the last request wins,
// and a bad pixel is an error it shows rather than throws.
#include "app/viewer/pixel_inspector.h"

#include <gtest/gtest.h>

#include "app/viewer/structure_boxes.h"
#include "tests/test_scenes.h"
#include "tracer/render/pixel_inspection.h"
#include "tracer/render/stage_table.h"

namespace tracelab {
namespace {

namespace tests = tracer::tests;

TEST(PixelInspector, ComputesWhatInspectComputesAndTheLastRequestWins) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings settings = tests::tiny_view(64, 48);
  PixelInspector inspector;
  EXPECT_FALSE(inspector.busy());
  inspector.inspect(scene, settings, 3, 4);
  inspector.inspect(scene, settings, 30, 20);  // while the first may still run
  EXPECT_TRUE(inspector.busy());
  inspector.wait();
  ASSERT_TRUE(inspector.result().has_value()) << inspector.error();
  EXPECT_EQ(inspector.result()->x, 30);
  EXPECT_EQ(inspector.result()->y, 20);
  const tracer::PixelInspection direct = tracer::inspect_pixel(scene, settings, 30, 20);
  ASSERT_EQ(inspector.result()->tree.rays().size(), direct.tree.rays().size());
  ASSERT_EQ(inspector.result()->structures.size(), direct.structures.size());
  for (size_t k = 0; k < direct.structures.size(); ++k)
    for (size_t i = 0; i < direct.tree.rays().size(); ++i)
      EXPECT_EQ(inspector.result()->structures[k].rays[i].visited,
                direct.structures[k].rays[i].visited);

  inspector.inspect(scene, settings, 64, 0);  // outside the 64x48 image
  inspector.wait();
  EXPECT_FALSE(inspector.result().has_value());
  EXPECT_NE(inspector.error().find("outside the 64x48 image"), std::string::npos)
      << inspector.error();
  inspector.clear();
  EXPECT_FALSE(inspector.requested().has_value());
  EXPECT_TRUE(inspector.error().empty());
}

TEST(StructureBoxes, ListsTheTreeOfTheStructureOnScreenAndSaysWhenThereIsNone) {
  const auto scene = tests::load_scene(tests::scene_path("default.obj"));
  tracer::RenderSettings settings = tests::tiny_view(64, 48);
  StructureBoxes boxes;
  for (const char* name : {"octree", "sah", "wide"}) {
    settings.accel = name;
    boxes.update(scene, settings);
    boxes.wait();
    EXPECT_TRUE(boxes.update(scene, settings)) << name;
    EXPECT_EQ(boxes.structure(), name);
    EXPECT_TRUE(boxes.has_tree()) << name;
    const tracer::TreeBoxes expected =
        tracer::find_accel(name)->build(*scene, settings)->tree_boxes();
    EXPECT_EQ(boxes.boxes().boxes.size(), expected.boxes.size()) << name;
  }
  settings.accel = "flat";
  EXPECT_TRUE(boxes.update(scene, settings));
  EXPECT_FALSE(boxes.has_tree());
  EXPECT_TRUE(boxes.boxes().boxes.empty());
  EXPECT_FALSE(boxes.update(scene, settings)) << "nothing changed";
}

}  // namespace
}  // namespace tracelab
