#include "app/io/stats_json.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tracer/base/atomic_file.h"
#include "tracer/base/error.h"
#include "tracer/render/stage_table.h"

namespace tracelab {

std::string json_quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string frame_stats_json(const tracer::Scene& scene, const tracer::RenderSettings& s,
                             const tracer::FrameStats& f, double build_ms,
                             const tracer::ImageError* error) {
  const tracer::StagePreset* stage = tracer::stage_of(s);
  const size_t triangles = scene.triangle_count();
  const auto per_triangle = [&](size_t bytes) {
    return triangles ? double(bytes) / double(triangles) : 0.0;
  };
  std::ostringstream j;
  j.precision(6);
  j << "{\n";
  j << "  \"scene\": " << json_quoted(scene.source) << ",\n";
  j << "  \"triangles\": " << triangles << ",\n";
  j << "  \"shapes\": " << scene.shapes.size() << ",\n";
  j << "  \"materials\": " << scene.materials.size() << ",\n";
  j << "  \"width\": " << s.width << ",\n";
  j << "  \"height\": " << s.height << ",\n";
  j << "  \"stage\": " << json_quoted(stage ? stage->name : "custom") << ",\n";
  j << "  \"accel\": " << json_quoted(s.accel) << ",\n";
  j << "  \"scheduler\": " << json_quoted(s.scheduler) << ",\n";
  j << "  \"threads\": " << f.threads << ",\n";
  j << "  \"build\": " << json_quoted(tracer::build_mode_name(s.build)) << ",\n";
  j << "  \"bvh_depth\": " << f.accel.depth_limit << ",\n";
  j << "  \"bvh_depth_auto\": " << (s.bvh_depth < 0 ? "true" : "false") << ",\n";
  j << "  \"bvh_max_leaf_depth\": " << f.accel.depth << ",\n";
  j << "  \"bvh_nodes\": " << f.accel.nodes << ",\n";
  j << "  \"bvh_leaves\": " << f.accel.leaves << ",\n";
  j << "  \"bvh_max_leaf_triangles\": " << f.accel.max_leaf_triangles << ",\n";
  j << "  \"bvh_triangle_references\": " << f.accel.triangle_references << ",\n";
  j << "  \"bvh_bytes\": " << f.accel.bytes << ",\n";
  j << "  \"bvh_bytes_per_triangle\": " << per_triangle(f.accel.bytes) << ",\n";
  j << "  \"scene_bytes\": " << scene.memory_bytes() << ",\n";
  j << "  \"scene_bytes_per_triangle\": " << per_triangle(scene.memory_bytes()) << ",\n";
  j << "  \"build_ms\": " << build_ms << ",\n";
  j << "  \"render_ms\": " << f.render_ms << ",\n";
  j << "  \"cpu_ms\": " << f.cpu_ms << ",\n";
  j << "  \"cores\": " << f.cores << ",\n";
  j << "  \"cpu_utilisation\": " << f.cpu_utilisation() << ",\n";
  j << "  \"rays_primary\": " << f.rays.primary << ",\n";
  j << "  \"rays_shadow\": " << f.rays.shadow << ",\n";
  j << "  \"rays_secondary\": " << f.rays.secondary << ",\n";
  j << "  \"boxes_tested\": " << f.traversal.boxes_tested << ",\n";
  j << "  \"triangles_tested\": " << f.traversal.triangles_tested << ",\n";
  j << "  \"spp\": " << s.spp << ",\n";
  j << "  \"light_samples\": " << s.light_samples << ",\n";
  j << "  \"bounces\": " << s.bounces << ",\n";
  j << "  \"offset\": " << json_quoted(tracer::offset_method_name(s.offset)) << ",\n";
  j << "  \"intersector\": " << json_quoted(tracer::intersector_name(s.intersector)) << ",\n";
  j << "  \"packets\": " << json_quoted(tracer::packet_mode_name(s.packets)) << ",\n";
  j << "  \"seed\": " << s.seed << ",\n";
  if (error) j << "  \"error_vs_reference\": " << image_error_json(*error) << ",\n";
  j << "  \"mrays_per_s\": " << f.mrays_per_second() << "\n";
  j << "}\n";
  return j.str();
}

void write_text_file(const std::string& path, const std::string& text, const char* what) {
  tracer::write_file_atomically(path, text, what);
}

std::string image_error_json(const tracer::ImageError& e) {
  std::ostringstream j;
  j.precision(8);
  j << "{\"rmse\": " << e.rmse << ", \"psnr_db\": ";
  if (std::isfinite(e.psnr_db))
    j << e.psnr_db;
  else
    j << "null";  // identical images: JSON has no infinity
  j << ", \"mean_absolute\": " << e.mean_absolute << ", \"max_absolute\": " << e.max_absolute
    << ", \"differing_pixels\": " << e.differing_pixels << ", \"pixels\": " << e.pixels
    << ", \"differing_share\": " << e.differing_share() << "}";
  return j.str();
}

}  // namespace tracelab
