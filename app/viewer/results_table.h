#pragma once
// The viewer's results that survive: for each (scene, view, configuration)
// the render times of its full-resolution frames (pass 0, the frame
// `tracelab render` times), wall and CPU, summed up as the report times its
// stages (k-best: the best of the last k = 8 frames, with their median), and
// how many frames it rendered. Rows stay across camera moves, setting
// changes and scenes, so a view comes back with its rows; "export CSV"
// writes them all.
#include <deque>
#include <string>
#include <vector>

#include "app/io/k_best.h"
#include "tracer/render/render_settings.h"

namespace tracelab {

struct ResultRow {
  std::string scene;            // the scene file
  tracer::RenderSettings view;  // view_of the frames' settings
  std::string configuration;    // configuration_label of the frames' settings
  int frames = 0;               // every frame added, not only the last k
  std::deque<double> wall_ms;   // the last kBest frames', oldest first
  std::deque<double> cpu_ms;    // the same frames' CPU time (FrameStats::cpu_ms)

  KBest wall() const { return k_best({wall_ms.begin(), wall_ms.end()}); }
  KBest cpu() const { return k_best({cpu_ms.begin(), cpu_ms.end()}); }
};

class ResultsTable {
 public:
  static constexpr size_t kBest = 8;  // the report's k

  void add(const std::string& scene, const tracer::RenderSettings& view,
           const std::string& configuration, double wall_ms, double cpu_ms);

  // In the order each (scene, view, configuration) first appeared.
  const std::vector<ResultRow>& rows() const { return rows_; }
  std::vector<const ResultRow*> rows_of(const std::string& scene,
                                        const tracer::RenderSettings& view) const;
  // Header, then one line per row; views numbered 1, 2, ... in order of
  // appearance, with their size, camera and light model.
  std::string csv() const;

 private:
  std::vector<ResultRow> rows_;
};

// text as one CSV field: quoted (quotes doubled) when it holds a comma, a
// quote or a line break (RFC 4180).
std::string csv_field(const std::string& text);

// Writes table.csv() to path atomically (atomic_file.h); throws OutputError.
void write_results_csv(const ResultsTable& table, const std::string& path);

}  // namespace tracelab
