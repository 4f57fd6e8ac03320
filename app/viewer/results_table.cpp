#include "app/viewer/results_table.h"

#include <cstdio>
#include <sstream>

#include "app/io/reference_images.h"
#include "tracer/base/atomic_file.h"

namespace tracelab {

void ResultsTable::add(const std::string& scene, const tracer::RenderSettings& view,
                       const std::string& configuration, double wall_ms, double cpu_ms) {
  ResultRow* row = nullptr;
  for (ResultRow& r : rows_)
    if (r.scene == scene && r.configuration == configuration && r.view == view) row = &r;
  if (!row) {
    row = &rows_.emplace_back();
    row->scene = scene;
    row->view = view;
    row->configuration = configuration;
  }
  ++row->frames;
  row->wall_ms.push_back(wall_ms);
  row->cpu_ms.push_back(cpu_ms);
  if (row->wall_ms.size() > kBest) {
    row->wall_ms.pop_front();
    row->cpu_ms.pop_front();
  }
}

std::vector<const ResultRow*> ResultsTable::rows_of(const std::string& scene,
                                                    const tracer::RenderSettings& view) const {
  std::vector<const ResultRow*> rows;
  for (const ResultRow& r : rows_)
    if (r.scene == scene && r.view == view) rows.push_back(&r);
  return rows;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string ResultsTable::csv() const {
  std::ostringstream out;
  out << "scene,view,width,height,eye_x,eye_y,eye_z,target_x,target_y,target_z,"
         "fov_degrees,lights,configuration,frames,k,best_wall_ms,median_wall_ms,best_cpu_ms,"
         "median_cpu_ms\n";
  std::vector<const ResultRow*> views;  // the first row of each view, in order
  const auto number = [&](const ResultRow& row) {
    for (size_t i = 0; i < views.size(); ++i)
      if (views[i]->scene == row.scene && views[i]->view == row.view) return i + 1;
    views.push_back(&row);
    return views.size();
  };
  const auto cell = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    return std::string(text);
  };
  for (const ResultRow& row : rows_) {
    const tracer::RenderSettings& v = row.view;
    out << csv_field(row.scene) << "," << number(row) << "," << v.width << "," << v.height;
    if (v.camera) {  // unset: framed from the scene's box
      for (const glm::vec3& p : {v.camera->eye, v.camera->target})
        out << "," << cell(p.x) << "," << cell(p.y) << "," << cell(p.z);
      out << "," << cell(v.camera->vertical_fov_degrees);
    } else {
      out << ",,,,,,," << cell(v.vertical_fov_degrees);
    }
    const KBest wall = row.wall(), cpu = row.cpu();
    out << "," << light_model_name(light_model(v)) << "," << csv_field(row.configuration) << ","
        << row.frames << "," << wall.runs << "," << cell(wall.best_ms) << ","
        << cell(wall.median_ms) << "," << cell(cpu.best_ms) << "," << cell(cpu.median_ms) << "\n";
  }
  return out.str();
}

void write_results_csv(const ResultsTable& table, const std::string& path) {
  tracer::write_file_atomically(path, table.csv(), "results CSV");
}

}  // namespace tracelab
