#pragma once
// `tracelab bench --stability`: the named failure scenarios of
// tracer/stability_scenarios.h as a Markdown table (CSV with --csv), each row
// a case, a method, what was measured, the rule and pass or FAIL. Exits 1
// when a rule fails.
#include <string>

namespace tracelab {

int run_stability_bench(const std::string& csv_path, bool quick);

}  // namespace tracelab
