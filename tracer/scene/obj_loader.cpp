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
#include <type_traits>

#include "tracer/base/error.h"
#include "tracer/base/number_text.h"
#include "tracer/base/read_file.h"
#include "tracer/base/split_words.h"
#include "tracer/scene/polygon_triangulation.h"

namespace tracer {
namespace {

[[noreturn]] void fail(const std::string& path, size_t line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

// [+-] digits [. digits] [(e|E) [+-] digits], at least one digit before the
// exponent: the decimal numbers tinyobjloader reads as strtof does. It reads
// a hex float ("0x1p3") as 0, so those are no number here.
bool is_decimal(std::string_view w) {
  size_t i = 0, digits = 0;
  const auto skip_digits = [&] {
    size_t n = 0;
    while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i, ++n;
    return n;
  };
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  digits += skip_digits();
  if (i < w.size() && w[i] == '.') {
    ++i;
    digits += skip_digits();
  }
  if (digits == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    if (skip_digits() == 0) return false;
  }
  return i == w.size();
}

// A decimal number, or "inf" / "nan" and their spellings, which the callers
// refuse by name as not finite.
bool parse_float(std::string_view word, float& out) {
  const std::string text(word);
  char* end = nullptr;
  errno = 0;
  out = std::strtof(text.c_str(), &end);
  if (end != text.c_str() + text.size() || text.empty()) return false;
  return is_decimal(word) || !std::isfinite(out);
}

// An OBJ index: tinyobjloader keeps them in an int, so anything beyond is out
// of range (and -2^63 must not be negated).
bool parse_index(std::string_view word, long& out) {
  const std::string text(word);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || text.empty()) return false;
  if (errno == ERANGE || value > INT32_MAX || value < -INT32_MAX) {
    out = value < 0 ? -long(INT32_MAX) - 1 : long(INT32_MAX) + 1;  // out of range, reported so
    return true;
  }
  out = long(value);
  return true;
}

// What the line check learned, for checking tinyobjloader's result against it.
struct ObjLines {
  std::vector<size_t> vertex_line;  // the line of each `v`
  size_t normals = 0;
  size_t texcoords = 0;
  std::vector<size_t> face_line;     // the line of each `f`
  std::vector<size_t> face_corners;  // and its number of corners
};

// The file as both the check and tinyobjloader read it: no byte-order mark,
// every line ending (CRLF, LF, a lone CR) one '\n', and no comments: a word
// that starts with '#' ends the line ("f 1 2 3 # top" is a face; tinyobjloader
// would read '#' as a corner). A '#' inside a word ("usemtl red#2") is kept.
// A NUL byte is binary data.
std::string normalise_obj_text(const std::string& bytes, const std::string& path) {
  std::string_view in = bytes;
  if (in.substr(0, 3) == "\xEF\xBB\xBF") in.remove_prefix(3);
  std::string out;
  out.reserve(in.size() + 1);
  size_t line = 1;
  bool in_comment = false;
  for (size_t i = 0; i < in.size(); ++i) {
    const char c = in[i];
    if (c == '\0')
      fail(path, line, "binary data (a NUL byte): not a Wavefront OBJ or MTL text file");
    if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < in.size() && in[i + 1] == '\n') ++i;
      out += '\n';
      ++line;
      in_comment = false;
      continue;
    }
    if (c == '#' && (out.empty() || out.back() == '\n' || out.back() == ' ' || out.back() == '\t'))
      in_comment = true;
    if (!in_comment) out += c;
  }
  return out;
}

// tinyobjloader skips or misreads what it cannot parse, so a typo silently
// drops geometry and a bad index reads out of bounds. This pass reads the same
// normalised text the same way (comments already removed), so every error names the file and the
// line in tracelab's words.
ObjLines check_obj_lines(const std::string& text, const std::string& path) {
  struct Count {
    long defined = 0;
    std::vector<std::pair<size_t, long>> forward_uses;  // (line, index) used before defined
  };
  Count positions, texcoords, normals;
  ObjLines seen;
  size_t line = 0;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line_text(text.data() + begin, end - begin);
    begin = end + 1;
    ++line;
    const std::vector<std::string_view> words = split_words(line_text);
    if (words.empty()) continue;  // blank, or a comment normalise_obj_text() removed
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
        if (key == "v" && std::fabs(value) > kMaxCoordinate)
          fail(path, line,
               "coordinate " + std::string(words[i]) +
                   " is beyond +-1e12, past which float ray arithmetic overflows");
      }
      if (key == "v") {
        positions.defined++;
        seen.vertex_line.push_back(line);
      } else if (key == "vn") {
        normals.defined++;
      } else {
        texcoords.defined++;
      }
    } else if (key == "f" || key == "l" || key == "p") {
      const bool face = key == "f";
      if (face && words.size() < 4)
        fail(path, line, "malformed face: a face needs at least 3 vertices");
      if (words.size() < 2) fail(path, line, "malformed '" + std::string(key) + "' line");
      const std::string what = face ? "face" : "'" + std::string(key) + "' line";
      for (size_t i = 1; i < words.size(); ++i) {
        const std::string_view corner = words[i];
        Count* kinds[3] = {&positions, &texcoords, &normals};
        size_t start = 0;
        for (int part = 0; part < 3 && start <= corner.size(); ++part) {
          size_t slash = corner.find('/', start);
          if (slash == std::string_view::npos) slash = corner.size();
          const std::string_view number = corner.substr(start, slash - start);
          start = slash + 1;
          if (number.empty()) {
            if (part == 0)
              fail(path, line, "malformed " + what + " vertex '" + std::string(corner) + "'");
            continue;  // v//vn: no texture coordinate
          }
          long index = 0;
          if (!parse_index(number, index) || index == 0)
            fail(path, line, "malformed " + what + " vertex '" + std::string(corner) + "'");
          Count& count = *kinds[part];
          if (index < 0) {
            if (index < -count.defined)
              fail(path, line,
                   "index " + std::string(number) + " is out of range (" +
                       std::to_string(count.defined) + " defined so far)");
          } else if (index > count.defined) {
            count.forward_uses.emplace_back(line, index);
          }
          if (slash == corner.size()) break;
        }
      }
      if (face) {
        seen.face_line.push_back(line);
        seen.face_corners.push_back(words.size() - 1);
      }
    } else if (key == "vw") {
      // Skin weights: tinyobjloader stops at a negative joint; nothing here uses them.
      for (size_t i = 2; i < words.size(); i += 2) {
        float joint = 0.0f;
        if (!parse_float(words[i], joint) || !(joint >= 0.0f))
          fail(path, line, "malformed 'vw' line: joint '" + std::string(words[i]) + "'");
      }
    }
  }
  for (const Count* count : {&positions, &texcoords, &normals})
    for (const auto& [use_line, index] : count->forward_uses)
      if (index > count->defined)
        fail(path, use_line,
             "index " + std::to_string(index) + " is out of range (" +
                 std::to_string(count->defined) + " defined)");
  seen.normals = size_t(normals.defined);
  seen.texcoords = size_t(texcoords.defined);
  return seen;
}

// Where each material's statements stand in its MTL file, for warnings.
struct MtlSource {
  std::string path;
  std::map<std::string, std::map<std::string, size_t>> lines;  // material -> key -> line
};

// Also warns, with FILE:LINE, of a number tinyobjloader would read as 0
// ("nan", "inf", "1e99" for a float) in a statement tracelab uses.
void index_mtl_lines(const std::string& text, MtlSource& source, const WarningSink& warn) {
  std::string material;
  size_t line = 0, begin = 0;
  while (begin < text.size()) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::vector<std::string_view> words =
        split_words(std::string_view(text.data() + begin, end - begin));
    begin = end + 1;
    ++line;
    if (words.empty()) continue;  // blank, or a comment normalise_obj_text() removed
    if (words[0] == "newmtl") {
      material = words.size() > 1 ? std::string(words[1]) : std::string();
      continue;
    }
    source.lines[material].emplace(std::string(words[0]), line);
    const std::string_view key = words[0];
    if (key != "Kd" && key != "Ks" && key != "Ke" && key != "Ni" && key != "illum") continue;
    for (size_t i = 1; i < words.size(); ++i) {
      float value = 0.0f;
      if (!parse_float(words[i], value) || !std::isfinite(value))
        warn(source.path + ":" + std::to_string(line) + ": material '" + material +
             "': " + std::string(key) + " value '" + std::string(words[i]) +
             "' is not a finite number; read as 0");
    }
  }
}

// Reads MTL files for tinyobjloader as tracelab reads every file: only a
// regular file, size-limited, normalised like the OBJ. A library that cannot be
// read is a warning (as every mesh viewer tolerates a missing MTL).
class CheckedMaterialReader : public tinyobj::MaterialReader {
 public:
  CheckedMaterialReader(std::string folder, std::string obj_path, const WarningSink& warn)
      : folder_(std::move(folder)), obj_path_(std::move(obj_path)), warn_(warn) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warnings, std::string*) override {
    const std::string path = folder_.empty() ? name : folder_ + "/" + name;
    std::string text;
    try {
      text = normalise_obj_text(read_regular_file(path, "material library", kMaxMaterialFileBytes),
                                path);
    } catch (const InputError& e) {
      warn_(obj_path_ + ": material library '" + name + "' not read (" + e.what() +
            "); using the default grey diffuse material");
      missing_ = true;
      return false;
    }
    MtlSource& source = sources_.emplace_back();
    source.path = path;
    index_mtl_lines(text, source, warn_);
    const size_t first = materials->size();
    std::istringstream stream(text);
    tinyobj::LoadMtl(names, materials, &stream, warnings, nullptr);
    for (size_t m = first; m < materials->size(); ++m)
      source_of_[(*materials)[m].name] = sources_.size() - 1;
    return true;
  }

  bool missing() const { return missing_; }
  // The file and line of a material's statement, or just the file.
  std::string where(const std::string& material, const char* key) const {
    const auto it = source_of_.find(material);
    if (it == source_of_.end()) return obj_path_;
    const MtlSource& source = sources_[it->second];
    const auto lines = source.lines.find(material);
    if (lines != source.lines.end()) {
      const auto line = lines->second.find(key);
      if (line != lines->second.end()) return source.path + ":" + std::to_string(line->second);
    }
    return source.path;
  }

 private:
  std::string folder_, obj_path_;
  const WarningSink& warn_;
  bool missing_ = false;
  std::vector<MtlSource> sources_;
  std::map<std::string, size_t> source_of_;
};

// MTL values tracelab cannot shade physically are clamped to what it can,
// each with one warning naming FILE:LINE and the value: a NaN pixel is never
// the answer to a typo.
Material convert_material(const tinyobj::material_t& m, const CheckedMaterialReader& source,
                          const WarningSink& warn) {
  Material material;
  material.name = m.name;
  const auto colour = [&](const float* in, const char* key, float max_value) {
    glm::vec3 out;
    bool changed = false;
    for (int c = 0; c < 3; ++c) {
      out[c] = std::isnan(in[c]) ? 0.0f : std::clamp(in[c], 0.0f, max_value);
      changed = changed || !(out[c] == in[c]);
    }
    if (changed)
      warn(source.where(m.name, key) + ": material '" + m.name + "': " + key + " " +
           number_text(in[0]) + " " + number_text(in[1]) + " " + number_text(in[2]) +
           " is outside 0 to " + number_text(max_value) + "; clamped to " + number_text(out[0]) +
           " " + number_text(out[1]) + " " + number_text(out[2]));
    return out;
  };
  material.diffuse = colour(m.diffuse, "Kd", 1.0f);
  material.specular = colour(m.specular, "Ks", 1.0f);
  material.emission = colour(m.emission, "Ke", kMaxEmission);
  // MTL's range for Ni is 0.001 to 10; tinyobjloader's default (no Ni) is 1.
  if (m.ior >= kMinIndexOfRefraction && m.ior <= kMaxIndexOfRefraction) {
    material.index_of_refraction = m.ior;
  } else {
    material.index_of_refraction = 1.5f;
    warn(source.where(m.name, "Ni") + ": material '" + m.name + "': Ni " + number_text(m.ior) +
         " is outside MTL's 0.001 to 10; using 1.5");
  }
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
      if (m.illum < 0 || m.illum > 10)
        warn(source.where(m.name, "illum") + ": material '" + m.name + "': illum " +
             std::to_string(m.illum) + " is not an MTL illumination model (0 to 10); diffuse");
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

// tinyobjloader's warnings, reworded as one line per problem. A library that
// was not read makes every `usemtl` unknown too: that is one problem (warned
// by CheckedMaterialReader), so one warning.
void report_warnings(const std::string& path, const std::string& warnings, bool missing_library,
                     const WarningSink& warn) {
  std::set<std::string> seen;
  std::vector<std::string> lines;
  std::istringstream stream(warnings);
  for (std::string text; std::getline(stream, text);)
    if (!text.empty() && seen.insert(text).second) lines.push_back(text);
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
  return parse_obj(read_regular_file(path, "scene", kMaxSceneFileBytes), path, warn);
}

Scene parse_obj(const std::string& bytes, const std::string& path, const WarningSink& warn) {
  const std::string text = normalise_obj_text(bytes, path);
  const ObjLines lines = check_obj_lines(text, path);

  // Both the check above and tinyobjloader read `text`; faces come back as
  // polygons and are split below, in bounded time.
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> file_materials;
  std::string warnings, errors;
  CheckedMaterialReader materials_reader(std::filesystem::path(path).parent_path().string(), path,
                                         warn);
  std::istringstream stream(text);
  if (!tinyobj::LoadObj(&attrib, &shapes, &file_materials, &warnings, &errors, &stream,
                        &materials_reader, /*triangulate=*/false)) {
    std::string message = errors;
    while (!message.empty() && message.back() == '\n') message.pop_back();
    throw InputError(path + ": unreadable OBJ (" + message + ")");
  }
  report_warnings(path, warnings, materials_reader.missing(), warn);

  // What tinyobjloader returned must be what the check read: a difference
  // would be a line the two split differently, and silently lost geometry.
  if (attrib.vertices.size() != 3 * lines.vertex_line.size() ||
      attrib.normals.size() != 3 * lines.normals)
    throw InputError(path + ": tinyobjloader read " + std::to_string(attrib.vertices.size() / 3) +
                     " vertices and " + std::to_string(attrib.normals.size() / 3) +
                     " normals where tracelab's check read " +
                     std::to_string(lines.vertex_line.size()) + " and " +
                     std::to_string(lines.normals));
  size_t faces = 0;
  for (const tinyobj::shape_t& shape : shapes) faces += shape.mesh.num_face_vertices.size();
  if (faces != lines.face_line.size())
    throw InputError(path + ": tinyobjloader read " + std::to_string(faces) +
                     " faces where tracelab's check read " +
                     std::to_string(lines.face_line.size()));
  for (size_t i = 0; i < attrib.vertices.size(); ++i)
    if (!std::isfinite(attrib.vertices[i]) || std::fabs(attrib.vertices[i]) > kMaxCoordinate)
      fail(path, lines.vertex_line[i / 3], "vertex coordinate out of range after parsing");

  Scene scene;
  scene.source = path;
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    scene.positions.emplace_back(attrib.vertices[i], attrib.vertices[i + 1],
                                 attrib.vertices[i + 2]);
  for (size_t i = 0; i + 2 < attrib.normals.size(); i += 3)
    scene.normals.emplace_back(attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]);

  // Only the materials the faces use, so the scene models no more than it needs.
  std::map<int, uint32_t> material_index;  // tinyobj id (-1: none) -> ours
  auto material_for = [&](int id) {
    auto it = material_index.find(id);
    if (it != material_index.end()) return it->second;
    const uint32_t index = uint32_t(scene.materials.size());
    if (id >= 0 && size_t(id) < file_materials.size()) {
      scene.materials.push_back(
          convert_material(file_materials[size_t(id)], materials_reader, warn));
    } else {
      scene.materials.push_back(default_material());
    }
    material_index.emplace(id, index);
    return index;
  };

  size_t face_number = 0;  // in file order, for FILE:LINE
  for (const tinyobj::shape_t& file_shape : shapes) {
    const tinyobj::mesh_t& mesh = file_shape.mesh;
    size_t corner = 0;
    for (size_t face = 0; face < mesh.num_face_vertices.size(); ++face) {
      // Debian's tinyobjloader keeps a face's corner count in an unsigned
      // char: a face of 300 corners came back as one of 44, and every face
      // after it read the wrong indices. Its index list is whole, so the
      // count is the check's, and what tinyobjloader kept must agree with it.
      const size_t corners = lines.face_corners[face_number];
      using StoredCount = std::decay_t<decltype(mesh.num_face_vertices[face])>;
      if (mesh.num_face_vertices[face] != StoredCount(corners) ||
          corner + corners > mesh.indices.size())
        fail(path, lines.face_line[face_number],
             "tinyobjloader read this face's " + std::to_string(corners) + " corners differently");
      const int file_material = face < mesh.material_ids.size() ? mesh.material_ids[face] : -1;
      const uint32_t material = material_for(file_material);
      // A new shape whenever the group or its material changes, as the report's
      // "list of shapes, each with its material".
      if (scene.shapes.empty() || scene.shapes.back().material != material ||
          scene.shapes.back().name != file_shape.name || face == 0) {
        scene.shapes.push_back(Shape{file_shape.name, material, {}});
      }
      std::vector<glm::vec3> positions(corners);
      for (size_t c = 0; c < corners; ++c)
        positions[c] = scene.positions[size_t(mesh.indices[corner + c].vertex_index)];
      const auto triangles = triangulate_polygon(positions);
      if (!triangles)
        fail(path, lines.face_line[face_number],
             "a concave face of " + std::to_string(corners) +
                 " vertices; tracelab splits concave faces of at most " +
                 std::to_string(kMaxEarClippedCorners));
      for (const std::array<size_t, 3>& t : *triangles) {
        TriangleIndices tri{};
        for (int c = 0; c < 3; ++c) {
          const tinyobj::index_t& index = mesh.indices[corner + t[size_t(c)]];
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
      ++face_number;
      corner += corners;
    }
  }
  if (scene.triangles.empty()) throw InputError("no triangles in " + path);
  const glm::vec3 extent = scene.bounds().extent();
  const float size = std::max({extent.x, extent.y, extent.z});
  if (!(size >= kMinSceneExtent))
    throw InputError(path + ": the scene is " + number_text(size) +
                     " across; float ray arithmetic needs at least 1e-12 (scale it up)");
  if (scene.materials.empty()) scene.materials.push_back(default_material());
  std::erase_if(scene.shapes, [](const Shape& s) { return s.triangles.empty(); });
  for (uint32_t s = 0; s < scene.shapes.size(); ++s)
    for (uint32_t id : scene.shapes[s].triangles) scene.triangles[id].shape = s;
  scene.validate();
  return scene;
}

}  // namespace tracer
