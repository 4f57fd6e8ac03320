#include "app/bench/stability_bench.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/bench/stability_scenarios.h"
#include "app/io/scene_files.h"
#include "app/io/stats_json.h"

namespace tracelab {
namespace {

std::string csv_field(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

int run_stability_bench(const std::string& csv_path, bool quick) {
  StabilityOptions options;
  options.bundled_scenes = std::filesystem::path(default_scene_path()).parent_path().string();
  options.shared_scenes = shared_scenes_dir();
  options.quick = quick;
  const std::vector<StabilityResult> results = run_stability_scenarios(options);
  std::printf("## Stability where methods fail\n\n");
  std::printf(
      "| scenario | case | method | measured | rule | result |\n|---|---|---|---|---|---|\n");
  std::ostringstream csv;
  csv << "scenario,case,method,measured,value,rule,pass\n";
  int failed = 0;
  for (const StabilityResult& r : results) {
    const char* verdict = r.rule == "reported" ? "-" : r.pass ? "pass" : "FAIL";
    failed += r.pass ? 0 : 1;
    std::printf("| %s | %s | %s | %s | %s | %s |\n", r.scenario.c_str(), r.subject.c_str(),
                r.method.c_str(), r.measured.c_str(), r.rule.c_str(), verdict);
    csv << r.scenario << "," << csv_field(r.subject) << "," << csv_field(r.method) << ","
        << csv_field(r.measured) << "," << r.value << "," << csv_field(r.rule) << ","
        << (r.pass ? "pass" : "fail") << "\n";
  }
  std::printf("\n%d of %zu rules failed.\n", failed, results.size());
  if (!csv_path.empty()) write_text_file(csv_path, csv.str(), "stability CSV");
  return failed == 0 ? 0 : 1;
}

}  // namespace tracelab
