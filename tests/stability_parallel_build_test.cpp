// The stability table's parallel-build row (app/bench), in the thread tests:
// CI runs them under ThreadSanitizer.
#include <gtest/gtest.h>

#include "app/bench/stability_scenarios.h"
#include "tests/test_scenes.h"

namespace tracelab {
namespace {

// The stability table's parallel-build row, in the thread tests (TSan in CI).
TEST(ParallelBuild, StabilityScenarioRepeatedBuildsAgree) {
  StabilityOptions o;
  o.bundled_scenes = TRACELAB_SCENES_DIR;
  o.quick = true;
  for (const StabilityResult& r : run_stability_scenario("parallel-build", o))
    EXPECT_TRUE(r.pass) << r.method << ": " << r.measured;
}

}  // namespace
}  // namespace tracelab
