// The stability scenarios (tracer/stability_scenarios.h), in their quick
// form: each rule of `tracelab bench --stability` must hold. The numbers are
// asserted here directly, so a broken rule names its case and measurement.
#include <gtest/gtest.h>

#include "app/bench/stability_scenarios.h"
#include "tests/test_scenes.h"

namespace tracelab {
namespace {

StabilityOptions quick_options() {
  StabilityOptions o;
  o.bundled_scenes = TRACELAB_SCENES_DIR;
  o.shared_scenes = TRACELAB_SHARED_SCENES_DIR;
  o.quick = true;
  return o;
}

void expect_rules_hold(const std::string& scenario) {
  const std::vector<StabilityResult> results = run_stability_scenario(scenario, quick_options());
  ASSERT_FALSE(results.empty()) << scenario;
  for (const StabilityResult& r : results)
    EXPECT_TRUE(r.pass) << r.scenario << " / " << r.subject << " / " << r.method << ": "
                        << r.measured << " (rule: " << r.rule << ")";
}

TEST(Stability, WatertightIntersectorNeverLeaksAndMollerTrumboreDoes) {
  const auto results = run_stability_scenario("watertight", quick_options());
  bool moller_trumbore_leaked = false;
  for (const StabilityResult& r : results) {
    if (r.method.rfind("watertight", 0) == 0) {
      EXPECT_EQ(r.value, 0.0) << r.subject << ": " << r.measured;
    }
    if (r.method == "Moller-Trumbore" && r.subject == "sphere.obj")
      moller_trumbore_leaked = r.value > 0;
  }
  EXPECT_TRUE(moller_trumbore_leaked) << "the scenario should find the cracks MT is known for";
}

TEST(Stability, ScaledScenesKeepTheirImageWithRobustOffsets) { expect_rules_hold("scale"); }
TEST(Stability, AxisAlignedAndSignedZeroRaysAgreeEverywhere) { expect_rules_hold("axis-rays"); }
TEST(Stability, DegenerateTrianglesChangeNoStageAndMakeNoNaN) { expect_rules_hold("degenerate"); }
TEST(Stability, CoplanarOverlapsShowTheLowerIdInEveryStage) { expect_rules_hold("coplanar"); }
TEST(Stability, PathologicalOctreeInputsStayBounded) { expect_rules_hold("octree-pathological"); }
TEST(Stability, AnyThreadCountGivesTheSameImage) { expect_rules_hold("threads"); }
TEST(Stability, EmptyAndTinyScenes) { expect_rules_hold("empty-and-tiny"); }

TEST(Stability, UnknownScenarioGivesNoRows) {
  EXPECT_EQ(stability_scenario_names().size(), 9u);
  EXPECT_TRUE(run_stability_scenario("no-such-scenario", quick_options()).empty());
}

}  // namespace
}  // namespace tracelab
