#include "app/bench/scene_format_writers.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "tracer/base/error.h"

namespace tracelab {
namespace {

// The scene's corners as unwelded vertices: one per (position, normal) pair.
struct Unwelded {
  std::vector<glm::vec3> positions, normals;  // normals: zero where the corner has none
  std::vector<uint32_t> corners;              // 3 per triangle, in id order
};

Unwelded unweld(const tracer::Scene& scene) {
  Unwelded out;
  std::unordered_map<uint64_t, uint32_t> index;
  for (const tracer::TriangleIndices& tri : scene.triangles)
    for (int c = 0; c < 3; ++c) {
      const uint64_t key = uint64_t(tri.vertex[c]) << 32 | tri.normal[c];
      const auto [it, added] = index.emplace(key, uint32_t(out.positions.size()));
      if (added) {
        out.positions.push_back(scene.positions[tri.vertex[c]]);
        out.normals.push_back(tri.normal[c] == tracer::kNoNormal ? glm::vec3(0.0f)
                                                                 : scene.normals[tri.normal[c]]);
      }
      out.corners.push_back(it->second);
    }
  return out;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw tracer::OutputError(path + ": could not be written");
}

template <typename T>
void append(std::string& out, T value, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void write_ply(const tracer::Scene& scene, const std::string& path, PlyEncoding encoding) {
  const Unwelded mesh = unweld(scene);
  const bool normals = !scene.normals.empty();
  std::ostringstream header;
  header << "ply\nformat "
         << (encoding == PlyEncoding::ascii                  ? "ascii"
             : encoding == PlyEncoding::binary_little_endian ? "binary_little_endian"
                                                             : "binary_big_endian")
         << " 1.0\nelement vertex " << mesh.positions.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n"
         << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "")
         << "element face " << scene.triangle_count()
         << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string out = header.str();
  const bool big = encoding == PlyEncoding::binary_big_endian;
  char number[32];
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const float values[6] = {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z,
                             mesh.normals[v].x,   mesh.normals[v].y,   mesh.normals[v].z};
    for (int i = 0; i < (normals ? 6 : 3); ++i) {
      if (encoding == PlyEncoding::ascii) {
        out.append(number, size_t(std::snprintf(number, sizeof number, i ? " %.9g" : "%.9g",
                                                double(values[i]))));
      } else {
        append(out, values[i], big);
      }
    }
    if (encoding == PlyEncoding::ascii) out += '\n';
  }
  for (size_t t = 0; t < scene.triangle_count(); ++t) {
    if (encoding == PlyEncoding::ascii) {
      out.append(number,
                 size_t(std::snprintf(number, sizeof number, "3 %u %u %u\n", mesh.corners[3 * t],
                                      mesh.corners[3 * t + 1], mesh.corners[3 * t + 2])));
    } else {
      append(out, uint8_t(3));
      for (int c = 0; c < 3; ++c) append(out, int32_t(mesh.corners[3 * t + size_t(c)]), big);
    }
  }
  write_bytes(path, out);
}

void write_gltf(const tracer::Scene& scene, const std::string& path, bool binary) {
  const Unwelded mesh = unweld(scene);
  std::string blob;
  for (const glm::vec3& p : mesh.positions) append(blob, p);
  const size_t normals_at = blob.size();
  for (const glm::vec3& n : mesh.normals) append(blob, n);
  // One primitive per run of triangles of one material and one shading
  // (smooth: all three normals), so ids keep their order.
  std::ostringstream primitives, accessors, views, materials;
  const size_t count = mesh.positions.size();
  accessors << R"({"bufferView": 0, "componentType": 5126, "count": )" << count
            << R"(, "type": "VEC3"}, {"bufferView": 1, "componentType": 5126, "count": )" << count
            << R"(, "type": "VEC3"})";
  views << R"({"buffer": 0, "byteOffset": 0, "byteLength": )" << normals_at
        << R"(}, {"buffer": 0, "byteOffset": )" << normals_at << R"(, "byteLength": )"
        << blob.size() - normals_at << "}";
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const glm::vec3 d = scene.materials[m].diffuse;
    materials << (m ? ", " : "") << R"({"pbrMetallicRoughness": {"baseColorFactor": [)" << d.x
              << ", " << d.y << ", " << d.z << R"(, 1], "metallicFactor": 0}})";
  }
  size_t run_start = 0, primitive = 0;
  const auto smooth = [&](size_t t) { return scene.triangles[t].normal[0] != tracer::kNoNormal; };
  for (size_t t = 1; t <= scene.triangle_count(); ++t) {
    if (t < scene.triangle_count() &&
        scene.triangles[t].material == scene.triangles[run_start].material &&
        smooth(t) == smooth(run_start))
      continue;
    const size_t offset = blob.size();
    for (size_t i = 3 * run_start; i < 3 * t; ++i) append(blob, mesh.corners[i]);
    views << R"(, {"buffer": 0, "byteOffset": )" << offset << R"(, "byteLength": )"
          << blob.size() - offset << "}";
    accessors << R"(, {"bufferView": )" << primitive + 2 << R"(, "componentType": 5125, "count": )"
              << 3 * (t - run_start) << R"(, "type": "SCALAR"})";
    primitives << (primitive ? ", " : "") << R"({"attributes": {"POSITION": 0)"
               << (smooth(run_start) ? R"(, "NORMAL": 1)" : "") << R"(}, "indices": )"
               << primitive + 2 << R"(, "material": )" << scene.triangles[run_start].material
               << "}";
    ++primitive;
    run_start = t;
  }
  const std::string bin_name = std::filesystem::path(path).stem().string() + ".bin";
  const auto json = [&](bool external) {
    std::ostringstream text;
    text << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], )"
         << R"("nodes": [{"mesh": 0}], "meshes": [{"primitives": [)" << primitives.str()
         << R"(]}], "materials": [)" << materials.str() << R"(], "accessors": [)" << accessors.str()
         << R"(], "bufferViews": [)" << views.str() << R"(], "buffers": [{"byteLength": )"
         << blob.size() << (external ? R"(, "uri": ")" + bin_name + "\"" : std::string()) << "}]}";
    return text.str();
  };
  if (!binary) {
    write_bytes((std::filesystem::path(path).parent_path() / bin_name).string(), blob);
    write_bytes(path, json(true));
    return;
  }
  std::string text = json(false);
  text.append((4 - text.size() % 4) % 4, ' ');
  blob.append((4 - blob.size() % 4) % 4, '\0');
  std::string glb = "glTF";
  append(glb, uint32_t(2));
  append(glb, uint32_t(12 + 8 + text.size() + 8 + blob.size()));
  append(glb, uint32_t(text.size()));
  append(glb, uint32_t(0x4E4F534A));  // JSON
  glb += text;
  append(glb, uint32_t(blob.size()));
  append(glb, uint32_t(0x004E4942));  // BIN
  glb += blob;
  write_bytes(path, glb);
}

}  // namespace tracelab
