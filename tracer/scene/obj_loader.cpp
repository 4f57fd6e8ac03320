#include "tracer/scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "tracer/base/error.h"

namespace tracer {
namespace {

[[noreturn]] void fail(const std::string& path, size_t line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

bool parse_float(std::string_view word, float& out) {
  const std::string text(word);
  char* end = nullptr;
  errno = 0;
  out = std::strtof(text.c_str(), &end);
  return end == text.c_str() + text.size() && !text.empty();
}

bool parse_int(std::string_view word, long& out) {
  const std::string text(word);
  char* end = nullptr;
  out = std::strtol(text.c_str(), &end, 10);
  return end == text.c_str() + text.size() && !text.empty();
}

// tinyobjloader skips what it cannot read, so a typo silently drops geometry
// and a bad index reads out of bounds. This pass checks every line first, so
// the error can name the file and the line.
void check_obj_lines(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open file");
  struct Count {
    long defined = 0;
    std::vector<std::pair<size_t, long>> forward_uses;  // (line, index) used before defined
  };
  Count positions, texcoords, normals;
  std::string line_text;
  size_t line = 0;
  while (std::getline(file, line_text)) {
    ++line;
    if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();  // CRLF files
    const std::string_view text = line_text;
    const std::string_view content = text.substr(0, text.find('#'));
    const std::vector<std::string_view> words = split_words(content);
    if (words.empty()) continue;
    const std::string_view key = words[0];
    if (key == "v" || key == "vn" || key == "vt") {
      const size_t min_numbers = key == "vt" ? 1 : 3;
      if (words.size() - 1 < min_numbers)
        fail(path, line,
             "malformed '" + std::string(key) + "' line: expected " + std::to_string(min_numbers) +
                 " numbers");
      const size_t checked = key == "vt" ? std::min<size_t>(words.size() - 1, 3) : 3;
      for (size_t i = 1; i <= checked; ++i) {
        float value = 0.0f;
        if (!parse_float(words[i], value))
          fail(path, line,
               "malformed '" + std::string(key) + "' line: '" + std::string(words[i]) +
                   "' is not a number");
        if (!std::isfinite(value))
          fail(path, line,
               "NaN or infinite value '" + std::string(words[i]) + "' in '" + std::string(key) +
                   "' line");
      }
      (key == "v" ? positions : key == "vn" ? normals : texcoords).defined++;
    } else if (key == "f") {
      if (words.size() < 4) fail(path, line, "malformed face: a face needs at least 3 vertices");
      for (size_t i = 1; i < words.size(); ++i) {
        const std::string_view corner = words[i];
        Count* kinds[3] = {&positions, &texcoords, &normals};
        size_t begin = 0;
        for (int part = 0; part < 3 && begin <= corner.size(); ++part) {
          size_t slash = corner.find('/', begin);
          if (slash == std::string_view::npos) slash = corner.size();
          const std::string_view number = corner.substr(begin, slash - begin);
          begin = slash + 1;
          if (number.empty()) {
            if (part == 0) fail(path, line, "malformed face vertex '" + std::string(corner) + "'");
            continue;  // v//vn: no texture coordinate
          }
          long index = 0;
          if (!parse_int(number, index) || index == 0)
            fail(path, line, "malformed face vertex '" + std::string(corner) + "'");
          Count& count = *kinds[part];
          if (index < 0) {
            if (-index > count.defined)
              fail(path, line,
                   "face index " + std::to_string(index) + " is out of range (" +
                       std::to_string(count.defined) + " defined so far)");
          } else if (index > count.defined) {
            count.forward_uses.emplace_back(line, index);
          }
          if (slash == corner.size()) break;
        }
      }
    }
  }
  for (const Count* count : {&positions, &texcoords, &normals})
    for (const auto& [use_line, index] : count->forward_uses)
      if (index > count->defined)
        fail(path, use_line,
             "face index " + std::to_string(index) + " is out of range (" +
                 std::to_string(count->defined) + " defined)");
}

Material convert_material(const tinyobj::material_t& m) {
  Material material;
  material.name = m.name;
  material.diffuse = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
  material.specular = {m.specular[0], m.specular[1], m.specular[2]};
  material.emission = {m.emission[0], m.emission[1], m.emission[2]};
  material.index_of_refraction = m.ior > 0.0f ? m.ior : 1.5f;
  switch (m.illum) {
    case 3:
    case 5:
      material.kind = MaterialKind::mirror;
      break;
    case 4:
    case 6:
    case 7:
      material.kind = MaterialKind::dielectric;
      break;
    default:
      material.kind = MaterialKind::diffuse;
      break;
  }
  return material;
}

std::string between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t start = text.find(open);
  if (start == std::string::npos) return {};
  const size_t begin = start + open.size();
  const size_t end = text.find(close, begin);
  return end == std::string::npos ? std::string() : text.substr(begin, end - begin);
}

// tinyobjloader's warnings, reworded as one line per problem. A missing MTL
// makes every `usemtl` unknown too: that is one problem, so one warning.
void report_warnings(const std::string& path, const std::string& warnings,
                     const WarningSink& warn) {
  std::set<std::string> seen;
  std::vector<std::string> lines;
  std::istringstream stream(warnings);
  for (std::string text; std::getline(stream, text);)
    if (!text.empty() && seen.insert(text).second) lines.push_back(text);
  bool missing_library = false;
  for (const std::string& text : lines) {
    const std::string library = between(text, "Material file [ ", " ]");
    if (library.empty()) continue;
    missing_library = true;
    warn(path + ": material library '" + library +
         "' not found; using the default grey diffuse material");
  }
  for (const std::string& text : lines) {
    if (text.find("Material file [") != std::string::npos ||
        text.find("Failed to load material file") != std::string::npos)
      continue;
    // tracelab reads neither dissolve nor transparency, so which wins is moot.
    if (text.find("Both `d` and `Tr`") != std::string::npos) continue;
    std::string material = between(text, "material [ '", "' ]");
    if (material.empty()) material = between(text, "material [ ", " ]");
    if (!material.empty()) {
      if (!missing_library)
        warn(path + ": unknown material '" + material +
             "'; using the default grey diffuse material");
      continue;
    }
    warn(path + ": " + text);
  }
}

}  // namespace

Scene load_obj(const std::string& path, const WarningSink& warn) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  check_obj_lines(path);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = std::filesystem::path(path).parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string message = reader.Error();
    while (!message.empty() && message.back() == '\n') message.pop_back();
    throw InputError(path + ": " + (message.empty() ? "cannot parse file" : message));
  }
  report_warnings(path, reader.Warning(), warn);

  Scene scene;
  scene.source = path;
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    scene.positions.emplace_back(attrib.vertices[i], attrib.vertices[i + 1],
                                 attrib.vertices[i + 2]);
  for (size_t i = 0; i + 2 < attrib.normals.size(); i += 3)
    scene.normals.emplace_back(attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]);

  // Only the materials the faces use, so the scene models no more than it needs.
  const std::vector<tinyobj::material_t>& file_materials = reader.GetMaterials();
  std::map<int, uint32_t> material_index;  // tinyobj id (-1: none) -> ours
  auto material_for = [&](int id) {
    auto it = material_index.find(id);
    if (it != material_index.end()) return it->second;
    const uint32_t index = uint32_t(scene.materials.size());
    if (id >= 0 && size_t(id) < file_materials.size()) {
      scene.materials.push_back(convert_material(file_materials[size_t(id)]));
    } else {
      scene.materials.push_back(default_material());
    }
    material_index.emplace(id, index);
    return index;
  };

  for (const tinyobj::shape_t& file_shape : reader.GetShapes()) {
    const tinyobj::mesh_t& mesh = file_shape.mesh;
    size_t corner = 0;
    for (size_t face = 0; face < mesh.num_face_vertices.size(); ++face) {
      const size_t corners = mesh.num_face_vertices[face];
      const int file_material = face < mesh.material_ids.size() ? mesh.material_ids[face] : -1;
      const uint32_t material = material_for(file_material);
      // A new shape whenever the group or its material changes, as the report's
      // "list of shapes, each with its material".
      if (scene.shapes.empty() || scene.shapes.back().material != material ||
          scene.shapes.back().name != file_shape.name || face == 0) {
        scene.shapes.push_back(Shape{file_shape.name, material, {}});
      }
      if (corners == 3) {
        TriangleIndices tri{};
        for (int c = 0; c < 3; ++c) {
          const tinyobj::index_t& index = mesh.indices[corner + size_t(c)];
          tri.vertex[c] = uint32_t(index.vertex_index);
          tri.normal[c] = index.normal_index >= 0 ? uint32_t(index.normal_index) : kNoNormal;
        }
        // Smooth shading needs all three normals; otherwise fall back to flat.
        if (tri.normal[0] == kNoNormal || tri.normal[1] == kNoNormal || tri.normal[2] == kNoNormal)
          tri.normal[0] = tri.normal[1] = tri.normal[2] = kNoNormal;
        tri.material = material;
        tri.shape = uint32_t(scene.shapes.size() - 1);
        scene.shapes.back().triangles.push_back(uint32_t(scene.triangles.size()));
        scene.triangles.push_back(tri);
      }
      corner += corners;
    }
  }
  if (scene.materials.empty()) scene.materials.push_back(default_material());
  std::erase_if(scene.shapes, [](const Shape& s) { return s.triangles.empty(); });
  for (uint32_t s = 0; s < scene.shapes.size(); ++s)
    for (uint32_t id : scene.shapes[s].triangles) scene.triangles[id].shape = s;
  scene.validate();
  return scene;
}

}  // namespace tracer
