#pragma once
// Named scenarios where ray tracing methods are known to fail, each measured
// for every method it could break, with the rule that must hold (issue 4,
// "Stability where methods fail"). `tracelab bench --stability` prints them
// as a table; tests/stability_test.cpp asserts the rules on the same numbers.
#include <string>
#include <vector>

namespace tracelab {

struct StabilityResult {
  std::string scenario;  // "watertight", "scale", ...
  std::string subject;   // the case: a mesh, a scale, a thread count
  std::string method;    // what could break: an intersector, an offset, a stage
  std::string measured;  // what happened, in words with numbers
  double value = 0.0;    // the number the rule judges
  std::string rule;      // what must hold; "reported" when nothing must
  bool pass = true;
};

struct StabilityOptions {
  std::string bundled_scenes;  // the repository's scenes/ directory
  std::string shared_scenes;   // ../shared/scenes; meshes there are used when present
  bool quick = false;          // smaller images and fewer repetitions (tests, sanitizers)
};

// Every scenario, in table order.
std::vector<StabilityResult> run_stability_scenarios(const StabilityOptions& options);
// One scenario by name ("watertight", "scale", "axis-rays", "degenerate",
// "coplanar", "octree-pathological", "threads", "parallel-build",
// "empty-and-tiny"); empty for an unknown name.
std::vector<StabilityResult> run_stability_scenario(const std::string& name,
                                                    const StabilityOptions& options);
const std::vector<std::string>& stability_scenario_names();

}  // namespace tracelab
